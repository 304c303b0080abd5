/**
 * The wiper: a blade on an arm turning about a pivot in the glass's (u, v) plane. One cycle is an
 * out stroke from the park angle through the sweep angle and the return stroke, with a smooth
 * (cosine) angle profile that stops at both ends. Modes: off (finishes the stroke under way, then
 * parks), intermittent (one cycle, then a pause), low and high (continuous).
 *
 * Angles in radians, measured from +u towards +v about the pivot.
 */
import type { WiperMode } from './params';

/** Cycle period of each running mode, s (low ≈ 45, high ≈ 65 cycles per minute). */
export const WIPER_CYCLE_SECONDS: Readonly<Record<Exclude<WiperMode, 'off'>, number>> = {
  intermittent: 60 / 45,
  low: 60 / 45,
  high: 60 / 65,
};

export class Wiper {
  mode: WiperMode = 'off';
  pivotU = 0;
  pivotV = 0;
  innerRadius = 0;
  outerRadius = 0;
  parkAngle = 0;
  sweep = 0;
  interval = 0;

  /** Current blade angle, rad. */
  angle = 0;
  /** Blade angle before the last step, rad. */
  previousAngle = 0;
  /** Angular velocity over the last step, rad/s (sign = direction). */
  angularVelocity = 0;
  /** Smallest and largest angle swept since the last consumeSweep() (NaN when none). */
  sweptFrom = NaN;
  sweptTo = NaN;
  /** Strokes completed (a cycle is two). */
  strokes = 0;

  /** Phase within the cycle in [0, 1): [0, ½) out, [½, 1) back; 0 = parked. */
  private phase = 0;
  private pauseLeft = 0;

  /** True while the blade moves. */
  get active(): boolean {
    return this.angularVelocity !== 0;
  }

  configure(mode: WiperMode, pivotU: number, pivotV: number, inner: number, length: number, park: number, sweep: number, interval: number): void {
    this.mode = mode;
    this.pivotU = pivotU;
    this.pivotV = pivotV;
    this.innerRadius = inner;
    this.outerRadius = inner + length;
    this.parkAngle = park;
    this.sweep = sweep;
    this.interval = interval;
    if (this.phase === 0) this.angle = this.previousAngle = park;
  }

  reset(): void {
    this.phase = 0;
    this.pauseLeft = 0;
    this.angle = this.previousAngle = this.parkAngle;
    this.angularVelocity = 0;
    this.strokes = 0;
    this.consumeSweep();
  }

  /** Forgets the swept interval (the renderer calls this after clearing the mist under it). */
  consumeSweep(): void {
    this.sweptFrom = NaN;
    this.sweptTo = NaN;
  }

  /** Blade angle at a cycle phase: park + sweep (1 − cos 2πφ)/2, stopping smoothly at both ends. */
  angleAt(phase: number): number {
    return this.parkAngle + this.sweep * 0.5 * (1 - Math.cos(2 * Math.PI * phase));
  }

  /** Seconds per step(), s. */
  stepSeconds = 1 / 240;

  /** Advances the blade by dt seconds. */
  advance(dt: number): void {
    const saved = this.stepSeconds;
    this.stepSeconds = dt;
    this.step();
    this.stepSeconds = saved;
  }

  /** Advances the blade by one step of `stepSeconds` (no float argument: nothing is boxed). */
  step(): void {
    const dt = this.stepSeconds;
    this.previousAngle = this.angle;
    if (this.phase === 0) {
      // Parked: start a cycle when the mode asks for one.
      if (this.mode === 'off') {
        this.angularVelocity = 0;
        this.angle = this.parkAngle;
        return;
      }
      if (this.mode === 'intermittent' && this.pauseLeft > 0) {
        this.pauseLeft -= dt;
        this.angularVelocity = 0;
        return;
      }
    }
    const period = this.mode === 'off' ? WIPER_CYCLE_SECONDS.low : WIPER_CYCLE_SECONDS[this.mode];
    const before = this.phase;
    let next = before + dt / period;
    if (before < 0.5 && next >= 0.5) this.strokes++;
    if (next >= 1) {
      this.strokes++;
      next = 0; // park at the end of the cycle; a running mode starts the next one next step
      if (this.mode === 'intermittent') this.pauseLeft = this.interval;
    }
    this.phase = next;
    this.angle = this.angleAt(next);
    this.angularVelocity = (this.angle - this.previousAngle) / dt;
    const lo = Math.min(this.angle, this.previousAngle);
    const hi = Math.max(this.angle, this.previousAngle);
    this.sweptFrom = Number.isNaN(this.sweptFrom) ? lo : Math.min(this.sweptFrom, lo);
    this.sweptTo = Number.isNaN(this.sweptTo) ? hi : Math.max(this.sweptTo, hi);
  }
}
