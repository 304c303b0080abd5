/**
 * Hydrophilic glass wets: a coarse field of how wet the glass is, that moving drops write, that
 * lowers the retention of drops on it and pulls them onto it, and that dries exponentially.
 *
 * Writing. A drop receding over glass whose receding angle is small does not dewet cleanly: it
 * leaves a thin film (Landau–Levich–Derjaguin deposition behind a receding line; de Gennes,
 * Brochard-Wyart & Quéré, Capillarity and Wetting Phenomena, 2004, §5), on untreated glass
 * (θ_r 5–20°), not on repellent coatings (θ_r ≥ 70°). So a moving drop sets the wetness of the
 * cells under its contact circle to 1 when θ_r is below `wetRecedingLimit` (30° default: between
 * the two families of PHYSICS.md's presets), and writes nothing otherwise.
 *
 * Drying. w(t) = exp(−(t − t_w)/τ) after the last wetting at t_w, τ the drying time: a film of
 * thickness h evaporating at E (m/s) lasts h/E; a micrometre film at E ≈ 3e-8 m/s (humid air in
 * rain, little ventilation) gives about 30 s, the default (drainage of such a thin film is slower
 * still). The field stores t_w per cell, so it decays exactly with no per-step cost.
 *
 * Effect. On a pre-wetted path the hysteresis nearly vanishes: the retention is scaled by
 * 1 − w (1 − f_wet), f_wet = `wetRetention` (0.2 default). And the wetness is a wettability gradient:
 * with cos θ_eff = cos θ_s + w (1 − cos θ_s) the contact line feels γ (1 − cos θ_s) ∮ w n̂ dl
 * (= γ π R_c² (1 − cos θ_s) ∇w for a linear field, as in contactField.ts) towards the wet path;
 * that pull, and the lower retention on the path, make later drops follow it: rivulets.
 *
 * Approximations: the film's own water is not counted (it is micrometres thick: < 0.1 % of the
 * drop's volume per centimetre of path), the wetness is binary when written, and cells are
 * `WETNESS_CELL` wide at most (coarser on very large glass).
 */

/** Cell size, m (2 mm: narrower than a drop's contact circle). */
export const WETNESS_CELL = 0.002;
/** Most cells (the cell grows beyond WETNESS_CELL on glass larger than about 2 m²). */
export const WETNESS_MAX_CELLS = 512 * 1024;

export class WetnessField {
  /** Columns and rows of the grid. */
  cols = 1;
  rows = 1;
  /** Time each cell was last wetted, s (−∞: never). Renderers read it with `wetnessAt`. */
  readonly wetTime = new Float64Array(WETNESS_MAX_CELLS);
  /** [cell m, 1/cell 1/m, u0 m, τ s, f_wet, on 0|1, now s]. */
  private readonly config = new Float64Array(7);
  /** Output of sample(): [0] w at the centre, [1] ∂w/∂u, [2] ∂w/∂v (1/m). */
  readonly result = new Float64Array(3);

  constructor() {
    this.wetTime.fill(-Infinity);
  }

  get enabled(): boolean {
    return this.config[5] === 1;
  }

  /** Drying time τ, s. */
  get dryingTime(): number {
    return this.config[3];
  }

  /** Cell size, m. */
  get cell(): number {
    return this.config[0];
  }

  /** Sets the grid over a W × H glass (m), τ (s) and f_wet; clears the field when the grid changes. */
  configure(on: boolean, width: number, height: number, dryingTime: number, wetRetention: number): void {
    const c = this.config;
    let cell = WETNESS_CELL;
    while (Math.ceil(width / cell) * Math.ceil(height / cell) > WETNESS_MAX_CELLS) cell *= 1.25;
    const cols = Math.ceil(width / cell);
    const rows = Math.ceil(height / cell);
    if (cols !== this.cols || rows !== this.rows || c[0] !== cell) this.clear();
    this.cols = cols;
    this.rows = rows;
    c[0] = cell;
    c[1] = 1 / cell;
    c[2] = -0.5 * width;
    c[3] = dryingTime;
    c[4] = wetRetention;
    c[5] = on ? 1 : 0;
  }

  clear(): void {
    this.wetTime.fill(-Infinity);
  }

  /** Sets the current time (s): reads and writes happen at it. */
  setTime(t: number): void {
    this.config[6] = t;
  }

  /** Wets every cell whose centre lies within `radius` (m) of (u, v). */
  wet(u: number, v: number, radius: number): void {
    const c = this.config;
    const inv = c[1];
    const x = (u - c[2]) * inv - 0.5;
    const y = v * inv - 0.5;
    const r = radius * inv;
    let x0 = Math.ceil(x - r);
    let x1 = Math.floor(x + r);
    let y0 = Math.ceil(y - r);
    let y1 = Math.floor(y + r);
    if (x0 < 0) x0 = 0;
    if (y0 < 0) y0 = 0;
    if (x1 > this.cols - 1) x1 = this.cols - 1;
    if (y1 > this.rows - 1) y1 = this.rows - 1;
    const r2 = r * r;
    const now = c[6];
    for (let j = y0; j <= y1; j++) {
      const dy = j - y;
      for (let i = x0; i <= x1; i++) {
        const dx = i - x;
        if (dx * dx + dy * dy <= r2) this.wetTime[j * this.cols + i] = now;
      }
    }
  }

  /** Wetness of cell (i, j) now, in [0, 1] (0 off the grid). */
  cellWetness(i: number, j: number): number {
    if (i < 0 || j < 0 || i >= this.cols || j >= this.rows) return 0;
    return Math.exp((this.wetTime[j * this.cols + i] - this.config[6]) / this.config[3]);
  }

  /** Wetness at (u, v) now: that of the cell it is in. */
  wetnessAt(u: number, v: number): number {
    const c = this.config;
    return this.cellWetness(Math.floor((u - c[2]) * c[1]), Math.floor(v * c[1]));
  }

  /** The retention factor 1 − w (1 − f_wet) for a wetness w. */
  retentionFactor(w: number): number {
    return 1 - w * (1 - this.config[4]);
  }

  /**
   * The wetness a drop at (u, v) with contact radius R (m) feels, into `result`: [0] the mean of w
   * over its contact line, [1], [2] the line integral ∮ w n̂ dl / (π R²) (1/m; equal to ∇w for a
   * linear field), so the pull is γ (1 − cos θ_s) π R² × that. Eight points round the line.
   */
  sample(u: number, v: number, radius: number): void {
    const c = this.config;
    const out = this.result;
    out[0] = 0;
    out[1] = 0;
    out[2] = 0;
    for (let k = 0; k < 8; k++) {
      const w = this.cellWetness(Math.floor((u + radius * RING_COS[k] - c[2]) * c[1]), Math.floor((v + radius * RING_SIN[k]) * c[1]));
      out[0] += w;
      out[1] += w * RING_COS[k];
      out[2] += w * RING_SIN[k];
    }
    out[0] *= 0.125;
    // ∮ w n̂ dl ≈ Σ w_k n̂_k (2πR / 8); divided by πR²: Σ w_k n̂_k / (4R)
    const scale = 0.25 / radius;
    out[1] *= scale;
    out[2] *= scale;
  }
}

const RING_COS = new Float64Array(8);
const RING_SIN = new Float64Array(8);
for (let k = 0; k < 8; k++) {
  RING_COS[k] = Math.cos((k * Math.PI) / 4);
  RING_SIN[k] = Math.sin((k * Math.PI) / 4);
}
