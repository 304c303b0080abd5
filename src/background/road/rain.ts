import {
  Color,
  Float32BufferAttribute,
  InstancedBufferAttribute,
  InstancedBufferGeometry,
  Mesh,
  ShaderMaterial,
  Vector2,
  type PerspectiveCamera,
} from 'three';
import { MP_N0, mpLambda } from '../../sim/formulas/rain';
import { EYE_HEIGHT, FALLING_RAIN } from './layout';
import rainVertex from './rain.vert?raw';
import rainFragment from './rain.frag?raw';

/** Drops per m³ larger than `dMin` mm at `rainRate` mm/h (Marshall–Palmer: N0 / Λ · e^(−Λ dMin)). */
export function dropsLargerThan(dMin: number, rainRate: number): number {
  if (!(rainRate > 0)) return 0;
  const lambda = mpLambda(rainRate);
  return (MP_N0 / lambda) * Math.exp(-lambda * dMin);
}

/**
 * The rain falling between the eye and the scene (road/rain.vert): for each of FALLING_RAIN's
 * boxes of air, a fixed set of streaks, one instanced quad each, drawn over everything nearer than
 * the box's drops. A streak stands for one or more of the drops in its box (Marshall–Palmer, over
 * `minDiameter`); where a box holds more than `perStreak` drops a streak, the rest (fine, far and
 * many) are the veil that the scene's fog already is.
 */
export class FallingRain {
  readonly meshes: Mesh[] = [];
  private readonly geometries: InstancedBufferGeometry[] = [];
  private readonly materials: ShaderMaterial[] = [];
  private tanHalf = new Vector2(1, 1);

  constructor(night: boolean, horizon: Color, seed = 1) {
    let state = (seed * 2654435761) >>> 0 || 1;
    const random = () => {
      // xorshift32: the same streaks for the same seed
      state ^= state << 13;
      state ^= state >>> 17;
      state ^= state << 5;
      return (state >>> 0) / 4294967296;
    };
    for (const box of FALLING_RAIN.boxes) {
      const geometry = new InstancedBufferGeometry();
      geometry.setAttribute('position', new Float32BufferAttribute([0, -1, 0, 1, -1, 0, 1, 1, 0, 0, 1, 0], 3));
      geometry.setAttribute('corner', new Float32BufferAttribute([0, -1, 1, -1, 1, 1, 0, 1], 2));
      geometry.setIndex([0, 1, 2, 0, 2, 3]);
      const seeds = new Float32Array(box.streaks * 4);
      for (let i = 0; i < seeds.length; i++) seeds[i] = random();
      geometry.setAttribute('seed', new InstancedBufferAttribute(seeds, 4));
      geometry.instanceCount = box.streaks;
      const material = new ShaderMaterial({
        uniforms: {
          uResolution: { value: new Vector2(1, 1) },
          uTanHalf: { value: new Vector2(1, 1) },
          uBox: { value: new Vector2(box.near, box.far) },
          uTime: { value: 0 },
          uSpeed: { value: 0 },
          uWind: { value: 0 },
          uExposure: { value: FALLING_RAIN.exposure },
          uLambda: { value: 4 },
          uPerStreak: { value: 1 },
          uShown: { value: 0 },
          uEyeHeight: { value: EYE_HEIGHT },
          uRadiance: { value: horizon.clone().multiplyScalar(night ? 1 : FALLING_RAIN.skyFraction) },
          uHeadlight: { value: night ? new Color(...FALLING_RAIN.headlight) : new Color(0, 0, 0) },
        },
        vertexShader: rainVertex,
        fragmentShader: rainFragment,
        transparent: true,
        depthWrite: false,
        fog: false,
      });
      const mesh = new Mesh(geometry, material);
      mesh.frustumCulled = false;
      mesh.renderOrder = 10;
      mesh.visible = false;
      this.geometries.push(geometry);
      this.materials.push(material);
      this.meshes.push(mesh);
    }
  }

  /** Fits the streaks to `camera` (they stand at its position) and a `width` × `height` px target. */
  fit(camera: PerspectiveCamera, width: number, height: number): void {
    const tanUp = Math.tan(((camera.fov / 2) * Math.PI) / 180);
    this.tanHalf.set(tanUp * camera.aspect, tanUp);
    for (const material of this.materials) {
      material.uniforms.uResolution.value.set(width, height);
      material.uniforms.uTanHalf.value.copy(this.tanHalf);
    }
    for (const mesh of this.meshes) mesh.position.copy(camera.position);
  }

  /** The rain at `time` s: `rainRate` mm/h, the car at `speed` m/s, `wind` m/s across (+ to the right). */
  update(time: number, rainRate: number, speed: number, wind: number): void {
    const rate = Number.isFinite(rainRate) && rainRate > 0 ? rainRate : 0;
    const perVolume = dropsLargerThan(FALLING_RAIN.minDiameter, rate);
    // a loop, not forEach: this runs every frame, and a closure would be allocated each time
    for (let i = 0; i < FALLING_RAIN.boxes.length; i++) {
      const box = FALLING_RAIN.boxes[i];
      // the box as rain.vert lays it out: the view's cross-section at its far end, down to the road
      const halfX = this.tanHalf.x * box.far * 1.05;
      const top = this.tanHalf.y * box.far * 1.05;
      const drops = perVolume * 2 * halfX * (top + EYE_HEIGHT) * (box.far - box.near);
      const perStreak = Math.min(Math.max(drops / box.streaks, 1), FALLING_RAIN.perStreak);
      const u = this.materials[i].uniforms;
      u.uTime.value = time % 3600;
      u.uSpeed.value = Number.isFinite(speed) ? Math.max(speed, 0) : 0;
      u.uWind.value = Number.isFinite(wind) ? wind : 0;
      u.uLambda.value = rate > 0 ? mpLambda(rate) : 4;
      u.uPerStreak.value = perStreak;
      u.uShown.value = Math.min(drops / perStreak / box.streaks, 1);
      this.meshes[i].visible = drops > 0;
    }
  }

  dispose(): void {
    for (const geometry of this.geometries) geometry.dispose();
    for (const material of this.materials) material.dispose();
    for (const mesh of this.meshes) mesh.removeFromParent();
  }
}
