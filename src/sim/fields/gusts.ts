/**
 * Gusts: a deterministic, seeded fluctuation of the air over the glass in time and space.
 *
 * Model (random-wave synthesis, Kraichnan 1970 in its simplest form). Each of the two components
 * across and up the glass is a sum of GUST_MODES travelling waves,
 *     δ(x, t) = σ √(2/M) Σ_m cos(k_m · x − ω_m t + φ_m),   σ = I · |V∞|,
 * with I the turbulence intensity, V∞ the free stream over the glass (car speed up, crosswind
 * across). Wavenumbers |k_m| are the M stratified quantiles (m + ½)/M of the Rayleigh distribution
 * of a 2-D Gaussian spectrum with standard deviation 1/L per axis (L the length scale), in seeded
 * random directions; phases are seeded and uniform. The pattern is carried by the mean flow V∞
 * (Taylor's frozen turbulence, δ(x, t) ≈ f(x − V∞ t): a gust seen at one point is seen downstream
 * a moment later) and each eddy evolves meanwhile at its turnover rate |k_m| σ (random sweeping,
 * Kraichnan 1964), so ω_m = k_m · V∞ ± |k_m| σ with the sign of k_m · V∞: a gust of size L crosses a
 * point in about L/|V∞| and lives about L/σ. Every wave averages to 0 and its square to ½ over time,
 * so at any point the long-time mean is 0 and the variance σ² (over a time long against L/σ for the
 * waves across the flow, which only their turnover changes at a point); each component is bounded
 * by σ √(2M) (`bound`).
 *
 * On-road turbulence: intensities of 2–10 % and integral length scales of 1–10 m (Wordley &
 * Saunders, SAE Int. J. Passeng. Cars 2008, "On-road turbulence"); traffic ahead raises both.
 *
 * The field is evaluated once per step on a coarse lattice over the glass (nodes spaced at most
 * L/4, the glass's size / GUST_MAX_NODES at least), and each drop interpolates bilinearly. The
 * angle sum cos(a + b) = cos a cos b − sin a sin b splits each wave into a part across (fixed
 * between reconfigurations) and a part up the slope and in time (per step, per lattice row), so a
 * step costs M × rows trigonometric calls, not M × nodes.
 *
 * Approximations: the spectrum is Gaussian (not von Kármán), the waves do not interact, the
 * fluctuation is added to the local mean flow with the free stream's σ (not scaled to the local
 * speed near the cowl) and it ignores the boundary layer's own turbulence.
 */
import { Random } from '../random';

/** Waves per component. */
export const GUST_MODES = 8;
/** Most lattice nodes per side of the glass. */
export const GUST_MAX_NODES = 33;

const M = GUST_MODES;
const NMAX = GUST_MAX_NODES;

const scratchU = new Float64Array(1);
const scratchV = new Float64Array(1);

export class GustField {
  /** Per wave and component (u: 0 … M−1, v: M … 2M−1): k across, k up (1/m), ω (1/s), phase (rad). */
  private readonly kU = new Float64Array(2 * M);
  private readonly kV = new Float64Array(2 * M);
  private readonly omega = new Float64Array(2 * M);
  private readonly phase = new Float64Array(2 * M);
  /** cos and sin of k_u · u at each lattice column, per wave: [wave * NMAX + column]. */
  private readonly colCos = new Float64Array(2 * M * NMAX);
  private readonly colSin = new Float64Array(2 * M * NMAX);
  /** The fluctuation at the lattice nodes, m/s: [row * NMAX + column]. */
  private readonly nodeU = new Float64Array(NMAX * NMAX);
  private readonly nodeV = new Float64Array(NMAX * NMAX);
  /**
   * [σ m/s, amplitude per wave m/s, u0 m, 1/du 1/m, 1/dv 1/m, columns, rows, seed, L m, |V∞| m/s,
   *  time of the lattice s, fastest change of the fluctuation |dδ/dt| m/s²].
   */
  private readonly config = new Float64Array(12);
  /** Output of gustAt(): [0] fluctuation across, [1] up the slope, m/s. */
  readonly result = new Float64Array(2);

  constructor() {
    this.config[7] = NaN;
  }

  /** Whether the gusts are on (σ > 0). */
  get enabled(): boolean {
    return this.config[0] > 0;
  }

  /** Standard deviation σ of each component, m/s. */
  get sigma(): number {
    return this.config[0];
  }

  /** Largest |δ| of each component, σ √(2M), m/s. */
  get bound(): number {
    return this.config[1] * M;
  }

  /**
   * Fastest change of the fluctuation vector at a point, m/s²: each component's derivative is at
   * most its amplitude times Σ ω_m over its waves, and the lattice's bilinear weights do not add
   * to that. Over τ seconds the gust at a drop at rest changes by at most rate · τ.
   */
  get rate(): number {
    return this.config[11];
  }

  /**
   * Sets the field up for intensity I (σ/|V∞|), length scale L (m), free stream (m/s across and up)
   * and the glass (width, height in m). Allocates nothing.
   */
  configure(seed: number, intensity: number, lengthScale: number, freeU: number, freeV: number, width: number, height: number): void {
    const c = this.config;
    const speed = Math.sqrt(freeU * freeU + freeV * freeV);
    c[0] = intensity * speed;
    c[1] = c[0] * Math.sqrt(2 / M);
    c[8] = lengthScale;
    c[9] = speed;
    c[10] = NaN;
    const cols = Math.min(NMAX, Math.max(2, Math.ceil((4 * width) / lengthScale) + 1));
    const rows = Math.min(NMAX, Math.max(2, Math.ceil((4 * height) / lengthScale) + 1));
    c[2] = -0.5 * width;
    c[3] = (cols - 1) / width;
    c[4] = (rows - 1) / height;
    c[5] = cols;
    c[6] = rows;
    c[7] = seed;
    const rng = new Random((seed ^ 0x2545f491) >>> 0);
    for (let w = 0; w < 2 * M; w++) {
      // stratified Rayleigh quantile of |k| (std 1/L per axis), seeded direction and phase
      const q = ((w % M) + 0.5) / M;
      const k = Math.sqrt(-2 * Math.log(1 - q)) / lengthScale;
      const dir = 2 * Math.PI * rng.next();
      this.kU[w] = k * Math.cos(dir);
      this.kV[w] = k * Math.sin(dir);
      // frozen turbulence carried by the mean flow, δ = f(x − V t), each eddy evolving meanwhile at
      // its turnover rate |k| σ: ω = k · V ± |k| σ, the sign that of k · V
      const advected = this.kU[w] * freeU + this.kV[w] * freeV;
      this.omega[w] = advected + (advected < 0 ? -1 : 1) * k * c[0];
      this.phase[w] = 2 * Math.PI * rng.next();
      for (let col = 0; col < cols; col++) {
        const u = c[2] + col / c[3];
        this.colCos[w * NMAX + col] = Math.cos(this.kU[w] * u);
        this.colSin[w * NMAX + col] = Math.sin(this.kU[w] * u);
      }
    }
    let rateU = 0;
    let rateV = 0;
    for (let m = 0; m < M; m++) {
      rateU += Math.abs(this.omega[m]);
      rateV += Math.abs(this.omega[M + m]);
    }
    c[11] = c[1] * Math.sqrt(rateU * rateU + rateV * rateV);
  }

  /** The time (s) advance() evaluates at, set by the caller (a slot: no float crosses the call). */
  readonly now = new Float64Array(1);

  /** Evaluates the lattice at time t (s) (tests and plots; the simulation sets `now` and calls step()). */
  advance(t: number): void {
    this.now[0] = t;
    this.step();
  }

  /** Evaluates the lattice at `now[0]`; once per simulation step, before gustFor(). */
  step(): void {
    const c = this.config;
    const t = this.now[0];
    if (c[10] === t) return;
    c[10] = t;
    const amp = c[1];
    const cols = c[5];
    const rows = c[6];
    const { nodeU, nodeV, colCos, colSin, kV, omega, phase } = this;
    nodeU.fill(0);
    nodeV.fill(0);
    for (let row = 0; row < rows; row++) {
      const v = row / c[4];
      for (let w = 0; w < 2 * M; w++) {
        const b = kV[w] * v - omega[w] * t + phase[w];
        const cb = amp * Math.cos(b);
        const sb = amp * Math.sin(b);
        const target = w < M ? nodeU : nodeV;
        const base = w * NMAX;
        for (let col = 0; col < cols; col++) target[row * NMAX + col] += colCos[base + col] * cb - colSin[base + col] * sb;
      }
    }
  }

  /** The fluctuation at (u, v) (m) at the time of the last advance(), into `result` (m/s). */
  gustAt(u: number, v: number): void {
    scratchU[0] = u;
    scratchV[0] = v;
    this.gustFor(scratchU, scratchV, 0);
  }

  /** gustAt() for the drop at (posU[i], posV[i]). */
  gustFor(posU: Float64Array, posV: Float64Array, drop: number): void {
    const c = this.config;
    const xMax = c[5] - 1;
    const yMax = c[6] - 1;
    // Math.min/max, not branches assigning integers: a float variable merged with a small integer can be boxed
    const x = Math.min(Math.max((posU[drop] - c[2]) * c[3], 0), xMax);
    const y = Math.min(Math.max(posV[drop] * c[4], 0), yMax);
    const i = Math.min(x | 0, xMax - 1);
    const j = Math.min(y | 0, yMax - 1);
    const tx = x - i;
    const ty = y - j;
    const k = j * NMAX + i;
    const a = this.nodeU;
    const b = this.nodeV;
    const out = this.result;
    out[0] = (1 - ty) * (a[k] + tx * (a[k + 1] - a[k])) + ty * (a[k + NMAX] + tx * (a[k + NMAX + 1] - a[k + NMAX]));
    out[1] = (1 - ty) * (b[k] + tx * (b[k + 1] - b[k])) + ty * (b[k + NMAX] + tx * (b[k + NMAX + 1] - b[k + NMAX]));
  }

  /** The exact sum of waves of one component (0 across, 1 up) at (u, v, t): for tests and plots. */
  exact(component: 0 | 1, u: number, v: number, t: number): number {
    let sum = 0;
    for (let m = 0; m < M; m++) {
      const w = component * M + m;
      sum += Math.cos(this.kU[w] * u + this.kV[w] * v - this.omega[w] * t + this.phase[w]);
    }
    return this.config[1] * sum;
  }
}
