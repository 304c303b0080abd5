/**
 * The wiper: a blade on an arm turning about a pivot in the glass's (u, v) plane. One cycle is an
 * out stroke from the park angle through the sweep angle and the return stroke, with a smooth
 * (cosine) angle profile that stops at both ends. Modes: off (finishes the stroke under way, then
 * parks), intermittent (one cycle, then a pause), low and high (continuous). The moving blade
 * carries the drops it meets (carry()).
 *
 * Angles in radians, measured from +u towards +v about the pivot.
 */
import type { WiperMode } from '../params';
import type { DropPool } from '../state/pool';

/** Cycle period of each running mode, s (low ≈ 45, high ≈ 65 cycles per minute). */
export const WIPER_CYCLE_SECONDS: Readonly<Record<Exclude<WiperMode, 'off'>, number>> = {
  intermittent: 60 / 45,
  low: 60 / 45,
  high: 60 / 65,
};

export class Wiper {
  /** Running mode (configure() sets it). */
  mode: WiperMode = 'off';
  pivotU = 0;
  pivotV = 0;
  innerRadius = 0;
  outerRadius = 0;
  /** Parked blade angle from +u, rad. */
  parkAngle = 0;
  sweep = 0;
  interval = 0;
  /** Strokes completed (a cycle is two). */
  strokes = 0;
  /** Seconds per step(), s. */
  stepSeconds = 1 / 240;
  /** Drops the blade carried in the last carry() (a merge may have absorbed some since). */
  carried = 0;
  /** Distance the blade's tip covered in the last carry() while it carried drops, m (0 when it carried none). */
  carrySweep = 0;

  /** Current blade angle, rad. */
  angle = 0;
  /** Blade angle before the last step, rad. */
  previousAngle = 0;
  /** Angular velocity over the last step, rad/s (sign = direction). */
  angularVelocity = 0;
  /** Smallest and largest angle swept since the last consumeSweep() (NaN when none). */
  sweptFrom = NaN;
  sweptTo = NaN;
  /** Position in the cycle, [0, 1); 0 is parked. */
  private phase = 0;
  /** Seconds left of the intermittent pause. */
  private pauseLeft = 0;

  /** True while the blade moves. */
  get active(): boolean {
    return this.angularVelocity !== 0;
  }

  /** Does carry() have work: the blade moved in the last step, or it holds drops to shed? */
  get pushing(): boolean {
    return this.angle !== this.previousAngle || this.carried > 0;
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
    this.carried = 0;
    this.carrySweep = 0;
    this.consumeSweep();
  }

  /** Forgets the swept interval (the renderer calls this after clearing the mist under it). */
  consumeSweep(): void {
    this.sweptFrom = NaN;
    this.sweptTo = NaN;
  }

  /** Advances the blade by dt seconds. */
  advance(dt: number): void {
    const saved = this.stepSeconds;
    this.stepSeconds = dt;
    this.step();
    this.stepSeconds = saved;
  }

  /** Advances the blade by one step of `stepSeconds`. */
  step(): void {
    const dt = this.stepSeconds;
    const previous = this.angle;
    this.previousAngle = previous;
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
    // low, intermittent, and 'off' finishing its stroke run at the low rate
    const period = this.mode === 'high' ? WIPER_CYCLE_SECONDS.high : WIPER_CYCLE_SECONDS.low;
    const before = this.phase;
    this.phase = before + dt / period;
    if (before < 0.5 && this.phase >= 0.5) this.strokes++;
    if (this.phase >= 1) {
      this.strokes++;
      this.phase = 0; // park at the end of the cycle; a running mode starts the next one next step
      if (this.mode === 'intermittent') this.pauseLeft = this.interval;
    }
    // the blade angle at the cycle phase φ: park + sweep (1 − cos 2πφ)/2, stopping smoothly at both ends
    this.angle = this.parkAngle + this.sweep * 0.5 * (1 - Math.cos(2 * Math.PI * this.phase));
    this.angularVelocity = (this.angle - previous) / dt;
    // the swept interval grows to hold both ends of the step (a NaN bound, none yet, is replaced)
    const lo = Math.min(this.angle, previous);
    const hi = Math.max(this.angle, previous);
    if (!(this.sweptFrom <= lo)) this.sweptFrom = lo;
    if (!(this.sweptTo >= hi)) this.sweptTo = hi;
  }

  /**
   * The blade pushes the drops it meets: each one the moving blade swept over in the last step is
   * carried just ahead of it at its speed; at a reversal or stop, and when it slips off the blade's
   * ends, a drop is left behind (released, at rest). Call after step().
   */
  carry(pool: DropPool): void {
    const n = pool.count;
    const { posU, posV, velU, velV, radius, pinned, wiped, settled } = pool;
    const sweep = this.angle - this.previousAngle;
    if (sweep === 0) {
      // parked or at a reversal: the blade sheds what it carried
      if (this.carried > 0) for (let i = 0; i < n; i++) if (wiped[i] === 1) release(pool, i);
      this.carried = 0;
      this.carrySweep = 0;
      return;
    }
    let carriedNow = 0;
    const dir = sweep > 0 ? 1 : -1;
    const omega = sweep / this.stepSeconds;
    const pu = this.pivotU;
    const pv = this.pivotV;
    const rIn = this.innerRadius;
    const rOut = this.outerRadius;
    const from = this.previousAngle;
    const to = this.angle;
    const span = Math.abs(sweep);
    for (let i = 0; i < n; i++) {
      const du = posU[i] - pu;
      const dv = posV[i] - pv;
      const r = Math.sqrt(du * du + dv * dv);
      const rad = radius[i];
      const wasCarried = wiped[i] === 1;
      if (r < rIn - rad || r > rOut + rad || r === 0) {
        if (wasCarried) release(pool, i);
        continue;
      }
      // angle of the drop relative to where the blade was, wrapped to (−π, π], in the sweep's sense
      let rel = Math.atan2(dv, du) - from;
      rel -= 2 * Math.PI * Math.round(rel / (2 * Math.PI));
      rel *= dir;
      const margin = rad / r;
      if (rel < -margin || rel > span + margin) {
        if (wasCarried) release(pool, i);
        continue;
      }
      const a = to + dir * margin * 1.05;
      const ca = Math.cos(a);
      const sa = Math.sin(a);
      posU[i] = pu + r * ca;
      posV[i] = pv + r * sa;
      velU[i] = -omega * r * sa;
      velV[i] = omega * r * ca;
      pinned[i] = 0;
      wiped[i] = 1;
      settled[i] = 0;
      carriedNow++;
    }
    this.carried = carriedNow;
    this.carrySweep = carriedNow > 0 ? span * rOut : 0;
  }
}

/** Leaves drop i behind at rest where the blade dropped it. */
function release(pool: DropPool, i: number): void {
  pool.wiped[i] = 0;
  pool.settled[i] = 0;
  pool.velU[i] = 0;
  pool.velV[i] = 0;
  pool.pinned[i] = 1;
}
