import {
  AdditiveBlending,
  BoxGeometry,
  Color,
  InstancedMesh,
  Matrix4,
  MeshBasicMaterial,
  PlaneGeometry,
  Quaternion,
  Vector3,
  type BufferGeometry,
  type Material,
  type Object3D,
  type Texture,
} from 'three';
import { LAMP_PERIOD, ONCOMING, STREET_LAMP, VISIBLE_DISTANCE } from './layout';
import { createGlowTexture } from './textures';
import { fogTransmittance } from './traffic';

// Per-frame scratch (no allocation in place()).
const scratchMatrix = new Matrix4();
const scratchPosition = new Vector3();
const scratchScale = new Vector3(1, 1, 1);
const identity = new Quaternion();
const scratchTint = new Color();

/** Street lamps along the road at once: from one period behind the eye to past the fog. */
const LAMP_COUNT = Math.ceil(VISIBLE_DISTANCE / LAMP_PERIOD) + 2;
const HEADLIGHT_COUNT = 2 * ONCOMING.count;

/**
 * What shines at night (RoadLighting 'night'), each an instanced mesh of emitters with values far
 * above 1 and their unfogged additive halos: the heads of the median's street lamps (scrolling
 * with their posts) and the headlights of oncoming cars on the far carriageway, which pass at
 * twice our speed. Owns its geometries, materials and texture.
 */
export class NightLights {
  readonly lampHeads: InstancedMesh;
  readonly lampHalos: InstancedMesh;
  readonly headlights: InstancedMesh;
  readonly headlightHalos: InstancedMesh;
  private readonly all: readonly InstancedMesh[];
  private readonly resources: Array<BufferGeometry | Material | Texture> = [];

  constructor() {
    const glow = this.own(createGlowTexture());
    const halo = (radiance: number, tint: readonly number[]): MeshBasicMaterial =>
      this.own(
        new MeshBasicMaterial({
          map: glow,
          color: new Color(tint[0], tint[1], tint[2]).multiplyScalar(radiance / Math.max(tint[0], tint[1], tint[2])),
          transparent: true,
          blending: AdditiveBlending,
          depthWrite: false,
          fog: false,
        }),
      );
    const [lr, lg, lb] = STREET_LAMP.radiance;
    // the lamp's lens under the head, fogged like any object (its light fades in the rain haze)
    this.lampHeads = new InstancedMesh(this.own(new BoxGeometry(0.7, 0.14, 0.36)), this.own(new MeshBasicMaterial({ color: new Color(lr, lg, lb) })), LAMP_COUNT);
    this.lampHalos = new InstancedMesh(this.own(new PlaneGeometry(4.5, 4.5)), halo(1.5, STREET_LAMP.radiance), LAMP_COUNT);
    const [hr, hg, hb] = ONCOMING.radiance;
    this.headlights = new InstancedMesh(this.own(new PlaneGeometry(0.26, 0.12)), this.own(new MeshBasicMaterial({ color: new Color(hr, hg, hb) })), HEADLIGHT_COUNT);
    this.headlightHalos = new InstancedMesh(this.own(new PlaneGeometry(2.4, 1.6)), halo(ONCOMING.halo, ONCOMING.radiance), HEADLIGHT_COUNT);
    this.all = [this.lampHeads, this.lampHalos, this.headlights, this.headlightHalos];
    for (const mesh of this.all) mesh.frustumCulled = false;
    this.lampHalos.renderOrder = 2;
    this.headlightHalos.renderOrder = 2;
  }

  get meshes(): readonly Object3D[] {
    return this.all;
  }

  /**
   * Places the lights after `travel` m, for an eye at z = `eyeZ` looking along −z through fog of
   * `fogDensity` (1/m): the halos shrink and fade as the fog hides their lamps.
   */
  place(travel: number, fogDensity: number, eyeZ: number): void {
    // the lamp posts' row (roadScene addRow): one at z = period · (1 − k) + travel mod period
    const offset = travel % LAMP_PERIOD;
    for (let k = 0; k < LAMP_COUNT; k++) {
      const z = LAMP_PERIOD * (1 - k) + offset;
      const x = STREET_LAMP.x + STREET_LAMP.headX;
      scratchScale.set(1, 1, 1);
      this.lampHeads.setMatrixAt(k, scratchMatrix.compose(scratchPosition.set(x, STREET_LAMP.headHeight, z), identity, scratchScale));
      const haze = fogTransmittance(fogDensity, eyeZ - z);
      scratchScale.setScalar(0.5 + 0.5 * haze);
      this.lampHalos.setMatrixAt(k, scratchMatrix.compose(scratchPosition.set(x, STREET_LAMP.headHeight - 0.1, z + 0.2), identity, scratchScale));
      this.lampHalos.setColorAt(k, scratchTint.setScalar(z > eyeZ - 1 ? 0 : haze));
    }
    // oncoming cars: evenly spaced along a loop of `period` m that moves towards us at 2 × speed
    const spacing = ONCOMING.period / ONCOMING.count;
    for (let c = 0; c < ONCOMING.count; c++) {
      const along = (c * spacing + 0.37 * spacing * (c % 2) + 2 * travel) % ONCOMING.period;
      const z = -ONCOMING.period - 8 + along;
      const lane = ONCOMING.lanes[c % ONCOMING.lanes.length];
      const haze = fogTransmittance(fogDensity, eyeZ - z);
      for (let side = 0; side < 2; side++) {
        const light = 2 * c + side;
        const x = lane + (side === 0 ? -ONCOMING.halfSpacing : ONCOMING.halfSpacing);
        scratchScale.set(1, 1, 1);
        this.headlights.setMatrixAt(light, scratchMatrix.compose(scratchPosition.set(x, ONCOMING.height, z), identity, scratchScale));
        scratchScale.setScalar(0.6 + 0.4 * haze);
        this.headlightHalos.setMatrixAt(light, scratchMatrix.compose(scratchPosition.set(x, ONCOMING.height, z + 0.1), identity, scratchScale));
        this.headlightHalos.setColorAt(light, scratchTint.setScalar(haze));
      }
    }
    for (let i = 0; i < this.all.length; i++) {
      const mesh = this.all[i];
      mesh.instanceMatrix.needsUpdate = true;
      if (mesh.instanceColor !== null) mesh.instanceColor.needsUpdate = true;
    }
  }

  dispose(): void {
    for (const mesh of this.all) {
      mesh.removeFromParent();
      mesh.dispose();
    }
    for (const resource of this.resources) resource.dispose();
    this.resources.length = 0;
  }

  private own<T extends BufferGeometry | Material | Texture>(resource: T): T {
    this.resources.push(resource);
    return resource;
  }
}
