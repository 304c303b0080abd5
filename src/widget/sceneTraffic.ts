/**
 * The road scene's traffic as the simulation's spray source (spray.ts): while the road scene with
 * its cars is the background, the nearest car ahead in our lane sets `trafficDistance` (from the
 * driver's eye to its rear bumper, m) and `trafficVehicleArea` (its frontal area, m²) on every glass,
 * each frame the scene moves. A trafficDistance the user sets (> 0) wins: the scene only writes
 * while the value is 0 (the default, no traffic) or the one it wrote last, and hands a 0 back when
 * the scene goes (another background, or the road without traffic). Allocates nothing per frame.
 */
import { Vector3 } from 'three';
import { RoadSceneSource, type BackgroundSource } from '../background';
import { CARS, EYE_X } from '../background/road/layout';
import { carPosition } from '../background/road/traffic';
import { PARAM_SPECS, type Simulation } from '../sim';

/** Our lane: the right one, centred at 1.8 m, 3.6 m wide (road/layout.ts: the driver sits at EYE_X, left of its centre). */
const LANE_CENTRE = 1.8;
const LANE_HALF_WIDTH = 1.8;
/** From a car's centre to its rear bumper, m (road/props.ts carBody: 4.4 m long, bumper 0.05 m further). */
const CAR_REAR = 2.25;
/**
 * A car's frontal area at scaleY 1, m² (road/props.ts carBody: body 1.8 × 0.75 m, cabin 1.55 ×
 * 0.55 m, the wheels' 2 × 0.3 × 0.245 m below the body), scaled by the car's scaleY.
 */
const CAR_FRONTAL_AREA = 1.8 * 0.75 + 1.55 * 0.55 + 2 * 0.3 * 0.245;

const scratch = new Vector3();

/**
 * The nearest car ahead in our lane after `travel` m: writes its distance (m, from the eye at z = 0
 * to its rear) and frontal area (m²) into out[0], out[1]; false (out untouched) when none is ahead.
 */
export function nearestCarAhead(travel: number, out: Float64Array): boolean {
  let best = Infinity;
  for (let i = 0; i < CARS.length; i++) {
    const car = CARS[i];
    carPosition(car, travel, scratch);
    if (Math.abs(scratch.x - LANE_CENTRE) >= LANE_HALF_WIDTH) continue;
    const distance = -(scratch.z + CAR_REAR);
    if (distance > 0 && distance < best) {
      best = distance;
      out[0] = distance;
      out[1] = CAR_FRONTAL_AREA * car.scaleY;
    }
  }
  return best < Infinity;
}

/** Feeds a background's traffic to the glasses; one per player. */
export class SceneTraffic {
  private readonly found = new Float64Array(2);
  /** The distance the scene wrote last (0: none). */
  private last = 0;
  /** 1 while the scene holds a glass's traffic (from its first car until it hands the traffic back). */
  private readonly owned = new Uint8Array(2);
  /** Each glass's trafficVehicleArea before the scene took it over, given back with the distance 0. */
  private readonly userArea = new Float64Array(2).fill(PARAM_SPECS.trafficVehicleArea.default);

  /** Once a frame, after the background moved: the glasses (the twin only while split) follow its nearest car ahead. */
  feed(source: BackgroundSource | null | undefined, sim: Simulation, twin: Simulation | null): void {
    const road = source instanceof RoadSceneSource && source.showsTraffic ? source : null;
    const ahead = road !== null && Number.isFinite(road.travel) && nearestCarAhead(road.travel, this.found);
    this.apply(sim, 0, ahead);
    if (twin !== null) this.apply(twin, 1, ahead);
    this.last = ahead ? this.found[0] : 0;
  }

  private apply(sim: Simulation, k: number, ahead: boolean): void {
    const current = sim.params.trafficDistance;
    if (current !== 0 && current !== this.last) return; // the user's vehicle: theirs until they set 0
    if (ahead) {
      if (this.owned[k] === 0) this.userArea[k] = sim.params.trafficVehicleArea;
      this.owned[k] = 1;
      sim.setTraffic(this.found[0], this.found[1]);
    } else if (this.owned[k] === 1) {
      sim.setTraffic(0, this.userArea[k]); // the scene's car is gone: no traffic, the user's area back
      this.owned[k] = 0;
    }
  }
}
