/**
 * What the stages of one step hand each other (docs/hot-path.md H5): each field is written by one
 * stage and read by the stages after it, never through another stage's public slots.
 */
import { perDrop } from './pool';

/** Running sums over drops (H4: a sum in a loop lives in a slot, not in a local). */
export const RADIUS_SUM = 0;
export const VOLUME_ON_GLASS = 1;

export class StepFrame {
  /** Step length, s (the `timeStep` parameter). */
  dt = 1 / 240;
  /** Simulated time at the start of the step, s. */
  time = 0;
  /** Largest drop radius, m: the integration sets it, merges and impacts raise it. */
  largestRadius = 0;
  /** Longest distance an integrated drop covered in this step, m. */
  maxSweep = 0;
  /** Every drop that moved this step was integrated (none rode the blade), so maxSweep bounds them all. */
  sweepFromIntegration = false;
  /** 1 for a drop that merged away or left the glass this step: the clean-up removes it. */
  readonly dead: Uint8Array;
  /** [RADIUS_SUM] the integration's sum of radii, m (the grid's cell size); [VOLUME_ON_GLASS] the clean-up's, m³. */
  readonly sums = new Float64Array(2);
  /** Neighbour tests the merge stage made, and rain impacts drawn one by one, since the start: the work update() counts. */
  pairTests = 0;
  impactsDrawn = 0;

  constructor(capacity: number) {
    this.dead = perDrop(Uint8Array, capacity);
  }

  /** Starts a step at `time` over `count` drops: nothing has merged away or left yet. */
  begin(time: number, count: number): void {
    this.time = time;
    this.dead.fill(0, 0, count);
  }
}
