/**
 * The settle of a fresh glass: before anything of it is shown, it is rained on for the `settle`
 * option's simulated seconds without being drawn. The trail map forgets its past within a few
 * seconds (rain refills it, drops clear it), so only the last SETTLE_TRAIL seconds run its passes
 * (the running product's own, every SETTLE_FRAME); before them the simulation alone steps,
 * sampling how fast its moving drops clear the mist over the SETTLE_TRAIL seconds before, and the
 * trail map starts from the steady density that gives (TrailMap.prime).
 */
import type { Messages } from './messages';
import { MAX_STEPS_PER_CALL } from './playerOptions';
/** Simulated seconds between trail-map passes while settling (the drops' paths are drawn as straight capsules this long). */
const SETTLE_FRAME = 1 / 10;
/** Simulated seconds at the end of settling that run the trail map's passes (several of its memory times in the default scene). */
const SETTLE_TRAIL = 6;
/** Simulated seconds between the trail map's refill passes while settling (full-map passes; the drops' paths still every SETTLE_FRAME). */
const SETTLE_REFILL = 0.5;

/** What a settle steps: both glasses of the split view (SplitTwin). */
export interface SettleGlasses {
  step(count: number): void;
}

/** What a settle runs the trail-map passes of, without drawing: both glasses' renderers (SplitViews). */
export interface SettleViews {
  sampleSweep(): void;
  primeTrail(): void;
  updateTrail(dt: number, refillInterval?: number): void;
}

/** Whether a player's glass has settled, and the settle under way. */
export class Settling {
  /** Fixed steps of settling left; -1 while a settle is due but not yet begun; 0 once settled. */
  private steps: number;
  /** Wall-clock time (performance.now(), ms) the settle under way began. */
  private began = 0;

  /** A glass that settles `seconds` before it is first shown (none for 0). */
  constructor(
    seconds: number,
    private readonly messages: Messages,
  ) {
    this.steps = seconds > 0 ? -1 : 0;
  }

  /** True once the glass has settled (or needs none). */
  get done(): boolean {
    return this.steps === 0;
  }

  /** A fresh (or emptied) glass: it settles `seconds` again before it is shown. */
  restart(seconds: number): void {
    this.steps = seconds > 0 ? -1 : 0;
  }

  /** The glass is taken as it is (stepped by the caller): settled. */
  finish(): void {
    this.steps = 0;
  }

  /**
   * The `settle` option is now `seconds`: 0 ends a settle under way (the glass is shown as it is);
   * a settle not yet begun, or a glass settled but `fresh` (never stepped nor drawn), settles for
   * the new value.
   */
  retime(seconds: number, fresh: boolean): void {
    if (seconds === 0) this.steps = 0;
    else if (this.steps === -1 || (this.steps === 0 && fresh)) this.steps = -1;
  }

  /**
   * Settles for `seconds` of `dt` fixed steps, through `views`' trail-map passes. Stops after
   * `budgetMs` of wall-clock time (the loop goes on in the next animation frame); once the settle
   * has taken `startupMs` of wall-clock time since it began (0: no limit; not counted when
   * `budgetMs` is Infinity), the glass is shown as it is, its trail map at the steady density of
   * the drops so far rather than fresh mist. Returns true once settled.
   */
  run(glasses: SettleGlasses, views: SettleViews, dt: number, seconds: number, budgetMs: number, startupMs: number): boolean {
    if (this.steps === 0) return true;
    const perFrame = Math.max(1, Math.round(SETTLE_FRAME / dt));
    const trailSteps = Math.round(SETTLE_TRAIL / dt);
    const t0 = performance.now();
    if (this.steps < 0) {
      this.steps = Math.min(MAX_STEPS_PER_CALL, Math.max(1, Math.round(seconds / dt)));
      this.began = t0;
    }
    this.messages.beginRun();
    try {
      while (this.steps > 0) {
        const rainOnly = this.steps > trailSteps;
        const n = Math.min(perFrame, rainOnly ? this.steps - trailSteps : this.steps);
        glasses.step(n);
        this.steps -= n;
        if (rainOnly) {
          if (this.steps <= 2 * trailSteps) views.sampleSweep();
          if (this.steps === trailSteps) views.primeTrail();
        } else {
          views.updateTrail(n * dt, SETTLE_REFILL);
        }
        if (performance.now() - t0 >= budgetMs) break;
      }
    } finally {
      this.messages.endRun();
    }
    if (this.steps > 0 && budgetMs !== Infinity && startupMs > 0 && performance.now() - this.began >= startupMs) {
      // out of start-up time (a slow machine)
      if (this.steps > trailSteps) {
        views.sampleSweep();
        views.primeTrail();
      }
      this.steps = 0;
    }
    return this.steps === 0;
  }
}
