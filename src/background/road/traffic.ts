import {
  AdditiveBlending,
  BoxGeometry,
  Color,
  InstancedMesh,
  Matrix4,
  MeshBasicMaterial,
  PlaneGeometry,
  Quaternion,
  ShaderMaterial,
  UniformsLib,
  UniformsUtils,
  Vector2,
  Vector3,
  type BufferGeometry,
  type Material,
  type Object3D,
  type Texture,
  type Vector4,
} from 'three';
import { CAR_COLOURS, CAR_DRIFT, CARS, LIGHT_COUNT, NIGHT_TAIL_LAMP, SPRAY, TAIL_LAMP, type Car } from './layout';
import { withNoise } from './shaders';
import sprayVertex from './spray.vert?raw';
import sprayFragment from './spray.frag?raw';
import { CAR_PARTS, carBody } from './props';
import { createGlowTexture } from './textures';

// Per-frame scratch (no allocation in place()).
const scratchMatrix = new Matrix4();
const scratchPosition = new Vector3();
const scratchScale = new Vector3();
const scratchQuaternion = new Quaternion();
const scratchTint = new Color();

/**
 * The fraction of an object's colour that three's FogExp2 leaves at view depth `depth` m:
 * exp(−(density · depth)²) (three's fog_fragment mixes in the fog by 1 − this).
 */
export function fogTransmittance(density: number, depth: number): number {
  return Math.exp(-((density * depth) ** 2));
}

/** Where `car` is after `travel` m: it keeps our speed but drifts slowly in its lane. Writes (x, 0, z) into `out`. */
export function carPosition(car: Car, travel: number, out: Vector3): Vector3 {
  return out.set(
    car.x + CAR_DRIFT.across * Math.sin(travel / 41 + car.phase),
    0,
    car.z + CAR_DRIFT.along * Math.sin(travel / 97 + car.phase * 1.7),
  );
}

/** Our lane: the right one, centred at 1.8 m, 3.6 m wide (layout.ts: the driver sits at EYE_X, left of its centre). */
const LANE_CENTRE = 1.8;
const LANE_HALF_WIDTH = 1.8;
/** From a car's centre to the back of its rear bumper, m (carBody()). */
const CAR_REAR = CAR_PARTS.bumper.z + CAR_PARTS.bumper.length / 2;
/**
 * A car's frontal area at scaleY 1, m² (carBody()): the body and the cabin (trapezoids seen
 * end-on), and the two wheels' height below the body, scaled by the car's scaleY.
 */
const CAR_FRONTAL_AREA = (() => {
  const { body, cabin, wheel } = CAR_PARTS;
  const trapezoid = (bottom: number, top: number, height: number) => ((bottom + top) / 2) * height;
  return trapezoid(body.width, body.topWidth, body.height) + trapezoid(cabin.width, cabin.topWidth, cabin.height) + 2 * wheel.width * (body.y - body.height / 2);
})();

const scratchAhead = new Vector3();

/**
 * The nearest car ahead in our lane after `travel` m: writes its distance (m, from the eye at z = 0
 * to its rear) and frontal area (m²) into out[0], out[1]; false (out untouched) when none is
 * ahead. The road scene's traffic as the simulation's spray source (Backdrop.feedScene()).
 * Allocates nothing.
 */
export function nearestCarAhead(travel: number, out: Float64Array): boolean {
  let best = Infinity;
  for (let i = 0; i < CARS.length; i++) {
    const car = CARS[i];
    carPosition(car, travel, scratchAhead);
    if (Math.abs(scratchAhead.x - LANE_CENTRE) >= LANE_HALF_WIDTH) continue;
    const distance = -(scratchAhead.z + CAR_REAR);
    if (distance > 0 && distance < best) {
      best = distance;
      out[0] = distance;
      out[1] = CAR_FRONTAL_AREA * car.scaleY;
    }
  }
  return best < Infinity;
}

/**
 * The peak opacity of a car's spray at `speed` m/s on a road wet from `rainRate` mm/h: the water
 * thrown off a tyre grows with the speed and with the film on the road (its depth saturating with
 * the rain rate, SPRAY.filmRate); none on a dry road or from a car standing still.
 */
export function sprayDensity(speed: number, rainRate: number): number {
  if (!(speed > 0) || !(rainRate > 0)) return 0;
  const film = 1 - Math.exp(-rainRate / SPRAY.filmRate);
  return SPRAY.peak * Math.min(1, (speed / SPRAY.fullSpeed) ** 2) * film;
}

/**
 * The cars ahead (CARS) with their tail lights on: bodies, lamps, the lamps' halos and the spray
 * behind the wheels, one instanced mesh each; owns their geometries, materials and textures.
 * The halos are unfogged (additive, over the fog): they fade with the scene's own fog density.
 */
export class Traffic {
  readonly bodies: InstancedMesh;
  readonly lamps: InstancedMesh;
  readonly halos: InstancedMesh;
  readonly spray: InstancedMesh;
  private readonly sprayMaterial: ShaderMaterial;
  private readonly resources: Array<BufferGeometry | Material | Texture> = [];

  /**
   * `lit` is the roadside's per-vertex Lambert material (road/flat.vert); `carLamps` receives, per
   * car, x of its left and right tail lamp, their z and 1 / streak length (ground.frag). At
   * `night` the lamps and halos shine far above 1 (NIGHT_TAIL_LAMP) and the spray, unlit by the
   * sky, glows only faintly red in the lamps.
   */
  constructor(lit: ShaderMaterial, private readonly carLamps: Vector4[], night = false) {
    // their own copy of the material: three compiles an instanced variant of a material, and a
    // material drawn both instanced and not would switch program (and rebuild its parameters,
    // an allocation-heavy lookup) twice every frame
    this.bodies = new InstancedMesh(this.own(carBody()), this.own(lit.clone()), CARS.length);
    CARS.forEach((_, i) => this.bodies.setColorAt(i, new Color(CAR_COLOURS[i % 3])));
    const [lampR, lampG, lampB] = NIGHT_TAIL_LAMP.radiance;
    const lampMaterial = this.own(new MeshBasicMaterial({ color: night ? new Color(lampR, lampG, lampB) : new Color(1, 0.04, 0.02) }));
    this.lamps = new InstancedMesh(this.own(new BoxGeometry(0.34, 0.13, 0.05)), lampMaterial, LIGHT_COUNT);
    const glow = this.own(createGlowTexture());
    const haloMaterial = this.own(
      new MeshBasicMaterial({
        map: glow,
        color: new Color(1, 0.07, 0.03).multiplyScalar(night ? NIGHT_TAIL_LAMP.halo : 1),
        transparent: true,
        blending: AdditiveBlending,
        depthWrite: false,
        fog: false,
      }),
    );
    this.halos = new InstancedMesh(this.own(new PlaneGeometry(1.7, 1.3)), haloMaterial, LIGHT_COUNT);
    // road spray thrown up behind each car, lit grey by the overcast sky (at night: by the tail lamps)
    this.sprayMaterial = this.own(
      new ShaderMaterial({
        uniforms: UniformsUtils.merge([
          UniformsLib.fog,
          {
            uTime: { value: 0 },
            uDensity: { value: 0 },
            uColour: { value: night ? new Color(0.004, 0.004, 0.005) : new Color('#9aa0a6').multiplyScalar(0.95) },
            uLampColour: { value: night ? new Color(...NIGHT_TAIL_LAMP.radiance).multiplyScalar(SPRAY.nightGlow) : new Color(0, 0, 0) },
            uLamp: { value: new Vector2(TAIL_LAMP.halfSpacing, TAIL_LAMP.height) },
          },
        ]),
        vertexShader: sprayVertex,
        fragmentShader: withNoise(sprayFragment),
        transparent: true,
        depthWrite: false,
        fog: true,
      }),
    );
    // a sheet's plane stands on the road (y from 0 to its height), centred across
    const sheet = this.own(new PlaneGeometry(1, 1).translate(0, 0.5, 0));
    this.spray = new InstancedMesh(sheet, this.sprayMaterial, CARS.length * SPRAY.sheets.length);
    CARS.forEach((_, car) =>
      SPRAY.sheets.forEach(({ weight }, k) =>
        this.spray.setColorAt(car * SPRAY.sheets.length + k, new Color(weight, (car * 3 + k) / 7, k / (SPRAY.sheets.length - 1))),
      ),
    );
    for (const mesh of this.meshes) mesh.frustumCulled = false;
    this.halos.renderOrder = 2;
    this.spray.renderOrder = 1;
  }

  get meshes(): readonly Object3D[] {
    return [this.bodies, this.lamps, this.halos, this.spray];
  }

  /**
   * Places the cars after `travel` m, for an eye at z = `eyeZ` looking along −z through fog of
   * `fogDensity` (1/m): the halos shrink and fade as the fog hides their lamps.
   */
  place(travel: number, fogDensity: number, eyeZ: number): void {
    scratchQuaternion.identity();
    for (let i = 0; i < CARS.length; i++) {
      const car = CARS[i];
      carPosition(car, travel, scratchPosition);
      const x = scratchPosition.x;
      const z = scratchPosition.z;
      scratchScale.set(1, car.scaleY, 1);
      this.bodies.setMatrixAt(i, scratchMatrix.compose(scratchPosition, scratchQuaternion, scratchScale));
      // spray: sheets behind the rear wheels, wider and taller the further behind
      for (let k = 0; k < SPRAY.sheets.length; k++) {
        const sheet = SPRAY.sheets[k];
        scratchScale.set(sheet.width, sheet.height * car.scaleY, 1);
        this.spray.setMatrixAt(i * SPRAY.sheets.length + k, scratchMatrix.compose(scratchPosition.set(x, 0, z + CAR_REAR + sheet.behind), scratchQuaternion, scratchScale));
      }
      scratchScale.set(1, 1, 1);
      const lampY = TAIL_LAMP.height * car.scaleY;
      const lampZ = z + TAIL_LAMP.behind;
      const haloZ = lampZ + 0.1;
      const haze = fogTransmittance(fogDensity, eyeZ - haloZ);
      this.carLamps[i].set(x - TAIL_LAMP.halfSpacing, x + TAIL_LAMP.halfSpacing, lampZ, 1 / (0.22 * Math.max(eyeZ - lampZ, 1)));
      for (let side = 0; side < 2; side++) {
        const lamp = i * 2 + side;
        const lampX = x + (side === 0 ? -TAIL_LAMP.halfSpacing : TAIL_LAMP.halfSpacing);
        this.lamps.setMatrixAt(lamp, scratchMatrix.compose(scratchPosition.set(lampX, lampY, lampZ), scratchQuaternion, scratchScale));
        // halos face the camera (it never turns)
        scratchScale.setScalar(0.6 + 0.4 * haze);
        this.halos.setMatrixAt(lamp, scratchMatrix.compose(scratchPosition.set(lampX, lampY, haloZ), scratchQuaternion, scratchScale));
        this.halos.setColorAt(lamp, scratchTint.setScalar(haze));
        scratchScale.set(1, 1, 1);
      }
    }
    this.bodies.instanceMatrix.needsUpdate = true;
    this.lamps.instanceMatrix.needsUpdate = true;
    this.halos.instanceMatrix.needsUpdate = true;
    if (this.halos.instanceColor !== null) this.halos.instanceColor.needsUpdate = true;
    this.spray.instanceMatrix.needsUpdate = true;
  }

  /**
   * The spray at `time` s (its churn) for cars at `speed` m/s on a road wet from `rainRate` mm/h
   * (sprayDensity()).
   */
  setWeather(time: number, speed: number, rainRate: number): void {
    this.sprayMaterial.uniforms.uTime.value = time % 1000;
    const density = sprayDensity(speed, rainRate);
    this.sprayMaterial.uniforms.uDensity.value = density;
    this.spray.visible = density > 0; // a dry road or a standing car: nothing to draw
  }

  dispose(): void {
    for (const mesh of [this.bodies, this.lamps, this.halos, this.spray]) {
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
