/**
 * update()'s step length over the work budget (SimulationOptions.overBudget 'coarsen'): a frame
 * whose steps would pass the budget takes steps twice as long instead of dropping time, down to
 * COARSEST_STEP, and goes back to the parameter's step once the finer steps fit with room to
 * spare for CALM_FRAMES frames in a row. The choice reads only the frame's time and the work of
 * the previous frame's steps, so it is as deterministic as the frame times given to update().
 */

/** Longest step update() coarsens to, s: at 1/120 s the shipped scenes keep their drop counts and pearls (docs/physics.md#work-budget). */
export const COARSEST_STEP = 1 / 120;
/** Frames in a row whose finer steps would fit in REFINE_SHARE of the budget before update() refines. */
export const CALM_FRAMES = 60;
/** Share of the budget the finer steps must fit in to refine (hysteresis against flicking). */
export const REFINE_SHARE = 0.5;

export class StepPacer {
  /** The step update() takes, as a multiple of the timeStep parameter (1, 2, 4, …). */
  multiple = 1;
  private calm = 0;

  constructor(readonly enabled: boolean) {}

  /** Back to the parameter's step (reset(), a new timeStep). */
  reset(): void {
    this.multiple = 1;
    this.calm = 0;
  }

  /**
   * The multiple for a frame that has `seconds` to step at base step `base` (s), each step
   * costing about `workPerStep` drop updates, under a budget of `budget` per frame.
   */
  choose(seconds: number, base: number, workPerStep: number, budget: number): number {
    if (!this.enabled) return 1;
    let most = 1;
    while (base * most * 2 <= COARSEST_STEP * (1 + 1e-9)) most *= 2;
    let m = Math.min(this.multiple, most);
    if (cost(seconds, base * m, workPerStep) > budget) {
      while (m < most && cost(seconds, base * m, workPerStep) > budget) m *= 2;
      this.calm = 0;
    } else if (m > 1 && cost(seconds, base * (m / 2), workPerStep) <= REFINE_SHARE * budget) {
      if (++this.calm >= CALM_FRAMES) {
        m /= 2;
        this.calm = 0;
      }
    } else {
      this.calm = 0;
    }
    this.multiple = m;
    return m;
  }
}

/** Drop updates of stepping `seconds` in steps of `step` s at `workPerStep` each. */
function cost(seconds: number, step: number, workPerStep: number): number {
  return Math.floor(seconds / step) * workPerStep;
}
