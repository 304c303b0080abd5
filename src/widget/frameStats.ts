/** The loop's own figures: frames drawn, frames per second, CPU time per frame (numbers only: the loop must not allocate). */
import type { WaterBudget } from '../sim';

/** A snapshot of the loop. */
export interface PlayerStats {
  /** Frames per second over the last half second. */
  fps: number;
  /** Drops on the glass (the glass in force). */
  drops: number;
  /** Drops on the untreated half while the split view is on, else 0. */
  twinDrops: number;
  /** CPU ms per frame in the simulation (smoothed). */
  simMs: number;
  /** CPU ms per frame issuing the rendering (smoothed). */
  renderMs: number;
  /** Frames drawn since the player was created. */
  frames: number;
  /** Simulated seconds. */
  time: number;
  /** The water budget of the glass in force (a copy). */
  budget: WaterBudget;
  /** The water budget of the untreated half (a copy). */
  twinBudget: WaterBudget;
}

/** Frames per second are counted over windows of this many ms. */
const FPS_WINDOW_MS = 500;
/** Weight of the newest frame in the smoothed CPU times. */
const SMOOTHING = 0.1;

export class FrameStats {
  frames = 0;
  fps = 0;
  simMs = 0;
  renderMs = 0;
  private windowFrames = 0;
  private windowStart = -1;

  /** An animation frame began at `time` (ms, requestAnimationFrame's clock). */
  tick(time: number): void {
    if (this.windowStart < 0) this.windowStart = time;
    this.windowFrames++;
    if (time - this.windowStart >= FPS_WINDOW_MS) {
      this.fps = (1000 * this.windowFrames) / (time - this.windowStart);
      this.windowFrames = 0;
      this.windowStart = time;
    }
  }

  simulated(ms: number): void {
    this.simMs += SMOOTHING * (ms - this.simMs);
  }

  /** A frame was drawn in `ms`. */
  drawn(ms: number): void {
    this.renderMs += SMOOTHING * (ms - this.renderMs);
    this.frames++;
  }
}
