/**
 * The air over a windshield: an analytic, kinematic flow model instead of one free-stream speed.
 *
 * Along the slope. The hood and the glass meet at the cowl in a concave corner of interior angle
 * β = π − α (α the tilt from horizontal). Potential flow into a corner of angle β has the complex
 * potential w ∝ z^(π/β), so the speed along a wall grows with the distance r from the corner as
 * r^(π/β − 1) (e.g. Batchelor, An Introduction to Fluid Dynamics, 1967): the air stagnates at the
 * cowl. At the top the flow accelerates round the roof's leading edge. Both in one profile:
 *     s(v) = A · (v/H)^m,   m = π/(π − α) − 1   (1/3 at the paper's 45°),
 * A = `roofSpeedup`, the speed at the top edge over the free stream (CFD and on-road measurements
 * put the air over the upper windshield at about 1.1–1.3 U: Hucho, Aerodynamics of Road Vehicles,
 * 1998, ch. 4). The free-stream speed is met at v* = H A^(−1/m) (58 % of the way up for A = 1.2).
 *
 * Across. The air spills sideways towards the A-pillars: the flow fans out symmetrically,
 *     V_u = V_v · S · (2u/W),  S = `pillarSpill`,
 * so at the side edges the flow leans by atan S from straight up (17° for S = 0.3).
 *
 * Composition: V(u, v) = (crosswind + V_v S 2u/W, U · airflowFactor · s(v)). The crosswind is
 * added uniformly (it is the car's side-slip, not modified by the glass).
 *
 * What is approximate: the model is kinematic (not solved, not divergence-free on the surface),
 * ignores the cowl's recirculation bubble and the wipers' wake, and the profile does not depend on
 * the curvature of the glass. The defaults are plausible values, not fitted to one car.
 */

/** Samples of s(v) over [0, H] (linear interpolation: the hot loop does no pow()). */
export const AIRFLOW_SAMPLES = 256;

const scratchU = new Float64Array(1);
const scratchV = new Float64Array(1);

export class AirflowModel {
  /** s(v) at v = H k / AIRFLOW_SAMPLES, k = 0 … AIRFLOW_SAMPLES (s in units of the free stream). */
  private readonly profile = new Float64Array(AIRFLOW_SAMPLES + 1);
  /** [U·airflowFactor m/s, crosswind m/s, S, 2/W 1/m, samples/H 1/m, H m, on 0|1, m, A]. */
  private readonly config = new Float64Array(9);
  /** Output of airAt(): [0] air velocity across, [1] up the slope, m/s. */
  readonly result = new Float64Array(2);

  /** Whether the profile is in use (otherwise airAt() gives the uniform paper model). */
  get enabled(): boolean {
    return this.config[6] === 1;
  }

  /** Exponent m of the corner flow for the configured tilt. */
  get exponent(): number {
    return this.config[7];
  }

  /** Height v* (m) where the speed along the slope equals the free stream. */
  get freeStreamHeight(): number {
    const c = this.config;
    return c[7] > 0 ? c[5] * Math.pow(c[8], -1 / c[7]) : NaN;
  }

  /**
   * Sets the model up: `on` false gives the uniform flow (U·airflowFactor up, crosswind across);
   * speeds in m/s, tilt in rad, glass size in m. Allocates nothing.
   */
  configure(on: boolean, speedUp: number, crosswind: number, tilt: number, width: number, height: number, roofSpeedup: number, pillarSpill: number): void {
    const c = this.config;
    const m = Math.PI / (Math.PI - Math.min(Math.max(tilt, 0), 0.5 * Math.PI)) - 1;
    c[0] = speedUp;
    c[1] = crosswind;
    c[2] = pillarSpill;
    c[3] = 2 / width;
    c[4] = AIRFLOW_SAMPLES / height;
    c[5] = height;
    c[6] = on ? 1 : 0;
    c[7] = m;
    c[8] = roofSpeedup;
    for (let k = 0; k <= AIRFLOW_SAMPLES; k++) this.profile[k] = roofSpeedup * Math.pow(k / AIRFLOW_SAMPLES, m);
  }

  /** Speed along the slope over the free stream, s(v), at height v (m): the exact formula. */
  speedFactor(v: number): number {
    const c = this.config;
    if (c[6] !== 1) return 1;
    const x = Math.min(Math.max(v / c[5], 0), 1);
    return c[8] * Math.pow(x, c[7]);
  }

  /** The local air velocity over the glass at (u, v) (m) into `result` (m/s). */
  airAt(u: number, v: number): void {
    scratchU[0] = u;
    scratchV[0] = v;
    this.airFor(scratchU, scratchV, 0);
  }

  /** airAt() for the drop at (posU[i], posV[i]): arrays and an index, so no float crosses the call. */
  airFor(posU: Float64Array, posV: Float64Array, i: number): void {
    const c = this.config;
    const u = posU[i];
    const v = posV[i];
    const out = this.result;
    if (c[6] !== 1) {
      out[0] = c[1];
      out[1] = c[0];
      return;
    }
    // Math.min/max, not a branch assigning an integer: a float variable merged with a small integer can be boxed
    const x = Math.min(Math.max(v * c[4], 0), AIRFLOW_SAMPLES);
    const k = Math.min(x | 0, AIRFLOW_SAMPLES - 1);
    const p = this.profile;
    const along = c[0] * (p[k] + (x - k) * (p[k + 1] - p[k]));
    out[1] = along;
    out[0] = c[1] + along * c[2] * u * c[3];
  }
}
