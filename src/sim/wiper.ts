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

// Slots of Wiper.state: the per-step floats live in a Float64Array because V8 can box (allocate)
// a float stored into an object field, never one stored into a typed array.
export const WIPER_ANGLE = 0;
export const WIPER_PREVIOUS_ANGLE = 1;
const ANGLE = WIPER_ANGLE;
const PREVIOUS = WIPER_PREVIOUS_ANGLE;
const VELOCITY = 2;
const SWEPT_FROM = 3;
const SWEPT_TO = 4;
const PHASE = 5;
const PAUSE = 6;
const STEP = 7;
const PERIOD = 8;

export class Wiper {
  mode: WiperMode = 'off';
  pivotU = 0;
  pivotV = 0;
  innerRadius = 0;
  outerRadius = 0;
  parkAngle = 0;
  sweep = 0;
  interval = 0;
  /** Strokes completed (a cycle is two). */
  strokes = 0;

  /**
   * [angle, previousAngle, angularVelocity, sweptFrom, sweptTo, phase, pauseLeft, stepSeconds,
   * cycle period].
   * The simulation's per-step path reads it directly (WIPER_ANGLE, WIPER_PREVIOUS_ANGLE): a getter
   * returning a float that the compiler does not inline returns it boxed; read-only outside.
   */
  readonly state = new Float64Array([0, 0, 0, NaN, NaN, 0, 0, 1 / 240, WIPER_CYCLE_SECONDS.low]);

  /** Current blade angle, rad. */
  get angle(): number {
    return this.state[ANGLE];
  }
  /** Blade angle before the last step, rad. */
  get previousAngle(): number {
    return this.state[PREVIOUS];
  }
  /** Angular velocity over the last step, rad/s (sign = direction). */
  get angularVelocity(): number {
    return this.state[VELOCITY];
  }
  /** Smallest and largest angle swept since the last consumeSweep() (NaN when none). */
  get sweptFrom(): number {
    return this.state[SWEPT_FROM];
  }
  get sweptTo(): number {
    return this.state[SWEPT_TO];
  }
  /** Seconds per step(), s. */
  get stepSeconds(): number {
    return this.state[STEP];
  }
  set stepSeconds(seconds: number) {
    this.state[STEP] = seconds;
  }

  /** True while the blade moves. */
  get active(): boolean {
    return this.state[VELOCITY] !== 0;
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
    if (this.state[PHASE] === 0) this.state[ANGLE] = this.state[PREVIOUS] = park;
  }

  reset(): void {
    const st = this.state;
    st[PHASE] = 0;
    st[PAUSE] = 0;
    st[ANGLE] = st[PREVIOUS] = this.parkAngle;
    st[VELOCITY] = 0;
    this.strokes = 0;
    this.consumeSweep();
  }

  /** Forgets the swept interval (the renderer calls this after clearing the mist under it). */
  consumeSweep(): void {
    this.state[SWEPT_FROM] = NaN;
    this.state[SWEPT_TO] = NaN;
  }

  /** Advances the blade by dt seconds. */
  advance(dt: number): void {
    const saved = this.state[STEP];
    this.state[STEP] = dt;
    this.step();
    this.state[STEP] = saved;
  }

  /** Advances the blade by one step of `stepSeconds` (no float argument or field: nothing is boxed). */
  step(): void {
    const st = this.state;
    const dt = st[STEP];
    const previous = st[ANGLE];
    st[PREVIOUS] = previous;
    if (st[PHASE] === 0) {
      // Parked: start a cycle when the mode asks for one.
      if (this.mode === 'off') {
        st[VELOCITY] = 0;
        st[ANGLE] = this.parkAngle;
        return;
      }
      if (this.mode === 'intermittent' && st[PAUSE] > 0) {
        st[PAUSE] -= dt;
        st[VELOCITY] = 0;
        return;
      }
    }
    // Every float of the step stays in a slot of `st`: a float local that two branches assign, or
    // a float passed to or returned from a call the compiler does not inline, can be boxed (an
    // allocation per step in some of V8's tiers).
    if (this.mode === 'high') st[PERIOD] = WIPER_CYCLE_SECONDS.high;
    else st[PERIOD] = WIPER_CYCLE_SECONDS.low; // low, intermittent, and 'off' finishing its stroke
    const before = st[PHASE];
    st[PHASE] = before + dt / st[PERIOD];
    if (before < 0.5 && st[PHASE] >= 0.5) this.strokes++;
    if (st[PHASE] >= 1) {
      this.strokes++;
      st[PHASE] = 0; // park at the end of the cycle; a running mode starts the next one next step
      if (this.mode === 'intermittent') st[PAUSE] = this.interval;
    }
    // the blade angle at the cycle phase φ: park + sweep (1 − cos 2πφ)/2, stopping smoothly at both ends
    st[ANGLE] = this.parkAngle + this.sweep * 0.5 * (1 - Math.cos(2 * Math.PI * st[PHASE]));
    st[VELOCITY] = (st[ANGLE] - previous) / dt;
    // the swept interval grows to hold both ends of the step (a NaN bound, none yet, is replaced)
    if (!(st[SWEPT_FROM] <= st[ANGLE])) st[SWEPT_FROM] = st[ANGLE];
    if (!(st[SWEPT_FROM] <= previous)) st[SWEPT_FROM] = previous;
    if (!(st[SWEPT_TO] >= st[ANGLE])) st[SWEPT_TO] = st[ANGLE];
    if (!(st[SWEPT_TO] >= previous)) st[SWEPT_TO] = previous;
  }
}
