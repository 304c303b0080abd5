/**
 * The road scene's traffic as the simulation's spray source (spray.ts): while the road scene with
 * its cars is the background, the nearest car ahead in our lane (its distance from the driver's eye
 * to its rear bumper, m, and its frontal area, m²) is the glasses' scene traffic, each frame
 * (Simulation.setSceneTraffic(): it sprays while the user's `trafficDistance` is 0; a distance the
 * user sets wins, and the parameters, the panel and a shared link keep what the user set). Another
 * background, or the road without traffic: none. Allocates nothing per frame.
 */
import { Vector3 } from 'three';
import { RoadSceneSource, type BackgroundSource } from '../background';
import { CARS, EYE_X } from '../background/road/layout';
import { carPosition } from '../background/road/traffic';
import type { Simulation } from '../sim';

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

/** Feeds a background's traffic to the glasses (Simulation.setSceneTraffic()); one per player. */
export class SceneTraffic {
  private readonly found = new Float64Array(2);

  /** Once a frame, after the background moved: the glasses (the twin only while split) get its nearest car ahead, or none. */
  feed(source: BackgroundSource | null | undefined, sim: Simulation, twin: Simulation | null): void {
    const road = source instanceof RoadSceneSource && source.showsTraffic ? source : null;
    const ahead = road !== null && Number.isFinite(road.travel) && nearestCarAhead(road.travel, this.found);
    const distance = ahead ? this.found[0] : 0;
    sim.setSceneTraffic(distance, this.found[1]);
    if (twin !== null) twin.setSceneTraffic(distance, this.found[1]);
  }
}
