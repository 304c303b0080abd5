import { BufferGeometry, Color, Float32BufferAttribute, Mesh, ShaderMaterial, Vector2, type PerspectiveCamera, type Object3D } from 'three';
import { MP_N0, mpLambda } from '../../sim/formulas/rain';
import { FALLING_RAIN } from './layout';
import { withNoise } from './shaders';
import rainVertex from './rain.vert?raw';
import rainFragment from './rain.frag?raw';

/** Drops per m³ larger than `dMin` mm at `rainRate` mm/h (Marshall–Palmer: N0 / Λ · e^(−Λ dMin)). */
export function dropsLargerThan(dMin: number, rainRate: number): number {
  if (!(rainRate > 0)) return 0;
  const lambda = mpLambda(rainRate);
  return (MP_N0 / lambda) * Math.exp(-lambda * dMin);
}

/**
 * The rain falling between the eye and the scene (road/rain.frag): FALLING_RAIN's layers, each a
 * full-screen triangle at its plane's depth, drawn far to near over everything else. A streak in a
 * layer stands for the drops of its slab of air; where a cell would hold more than `perStreak`
 * drops, the rest (fine, far and many) are the veil that the scene's fog already is.
 */
export class FallingRain {
  readonly meshes: Mesh[] = [];
  private readonly geometry = new BufferGeometry();
  private readonly materials: ShaderMaterial[] = [];

  constructor(night: boolean, horizon: Color) {
    this.geometry.setAttribute('position', new Float32BufferAttribute([-1, 3, 0, -1, -1, 0, 3, -1, 0], 3));
    FALLING_RAIN.layers.forEach((layer, i) => {
      const material = new ShaderMaterial({
        uniforms: {
          uDepthNdc: { value: 0 },
          uResolution: { value: new Vector2(1, 1) },
          uTanHalf: { value: new Vector2(1, 1) },
          uDistance: { value: layer.distance },
          uHeading: { value: 0 },
          uCell: { value: new Vector2(FALLING_RAIN.cell[0] * layer.distance, FALLING_RAIN.cell[1] * layer.distance) },
          uTime: { value: 0 },
          uSpeed: { value: 0 },
          uWind: { value: 0 },
          uExposure: { value: FALLING_RAIN.exposure },
          uLambda: { value: 4 },
          uShown: { value: 0 },
          uPerStreak: { value: 1 },
          uSeed: { value: 3 + i * 7 },
          uRadiance: { value: horizon.clone().multiplyScalar(night ? 1 : FALLING_RAIN.skyFraction) },
          uHeadlight: { value: night ? new Color(...FALLING_RAIN.headlight) : new Color(0, 0, 0) },
        },
        vertexShader: rainVertex,
        fragmentShader: withNoise(rainFragment),
        transparent: true,
        depthWrite: false,
        fog: false,
      });
      const mesh = new Mesh(this.geometry, material);
      mesh.frustumCulled = false;
      mesh.renderOrder = 10 + FALLING_RAIN.layers.length - i; // far layers first
      mesh.visible = false;
      this.materials.push(material);
      this.meshes.push(mesh);
    });
  }

  get objects(): readonly Object3D[] {
    return this.meshes;
  }

  /** Fits the layers to `camera` (its projection, pitch and aspect) and a `width` × `height` px target. */
  fit(camera: PerspectiveCamera, width: number, height: number, pitch: number): void {
    const tanUp = Math.tan(((camera.fov / 2) * Math.PI) / 180);
    const p = camera.projectionMatrix.elements;
    for (const material of this.materials) {
      const distance = material.uniforms.uDistance.value as number;
      material.uniforms.uDepthNdc.value = (-p[10] * distance + p[14]) / distance;
      material.uniforms.uResolution.value.set(width, height);
      material.uniforms.uTanHalf.value.set(tanUp * camera.aspect, tanUp);
      material.uniforms.uHeading.value = Math.tan(-pitch) * distance;
    }
  }

  /** The rain at `time` s: `rainRate` mm/h, the car at `speed` m/s, `wind` m/s across (+ to the right). */
  update(time: number, rainRate: number, speed: number, wind: number): void {
    const rate = Number.isFinite(rainRate) && rainRate > 0 ? rainRate : 0;
    const visible = dropsLargerThan(FALLING_RAIN.minDiameter, rate);
    FALLING_RAIN.layers.forEach((layer, i) => {
      const material = this.materials[i];
      const cell = material.uniforms.uCell.value as Vector2;
      const perCell = visible * layer.thickness * cell.x * cell.y;
      const shown = 1 - Math.exp(-perCell);
      const u = material.uniforms;
      u.uTime.value = time % 600;
      u.uSpeed.value = Number.isFinite(speed) ? Math.max(speed, 0) : 0;
      u.uWind.value = Number.isFinite(wind) ? wind : 0;
      u.uLambda.value = rate > 0 ? mpLambda(rate) : 4;
      u.uShown.value = shown;
      u.uPerStreak.value = shown > 0 ? Math.min(perCell / shown, FALLING_RAIN.perStreak) : 0;
      this.meshes[i].visible = shown > 1e-4;
    });
  }

  dispose(): void {
    this.geometry.dispose();
    for (const material of this.materials) material.dispose();
    for (const mesh of this.meshes) mesh.removeFromParent();
  }
}
