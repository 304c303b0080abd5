/**
 * Heterogeneous glass: a deterministic, seeded field of advancing and receding contact angles over
 * the windshield. Real coatings are not uniform (wear, contamination, uneven application), and
 * contact-angle hysteresis itself comes from such defects (Joanny & de Gennes 1984); on a patchy
 * glass drops of one size depin at different places and their paths wander.
 *
 * Model. θ_a(x) = θ_a + σ ξ_a(x), θ_r(x) = θ_r + σ ξ_r(x), with ξ_a, ξ_r independent zero-mean,
 * unit-variance Gaussian random fields of covariance exp(−r² / 2ℓ²) (ℓ the correlation length),
 * clamped to 0 ≤ θ_r(x) ≤ θ_a(x) ≤ 180°. A drop reads the field at its contact line: the advancing
 * angle at its front point and the receding angle at its rear point (centre ± R_c along its motion
 * or, at rest, along the force that drives it), so the retention is
 *     F_ret = k γ 2R_c (cos θ_r(rear) − cos θ_a(front)),
 * and the wettability gradient pulls it towards more wettable glass (Brochard 1989; Chaudhury &
 * Whitesides 1992): F_grad = γ ∮ cos θ_s n̂ dl = γ π R_c² ∇cos θ_s for a circular contact line over a
 * locally linear field, θ_s = (θ_a + θ_r)/2 the static angle. That lateral pull is what makes
 * sliding drops meander.
 *
 * The field is a periodic tile of FIELD_NODES² lattice nodes spaced ℓ/4 (a tile spans 64ℓ, 32 cm at
 * the default 5 mm), made by blurring seeded white noise with a periodic Gaussian kernel of standard
 * deviation ℓ/√2 (white noise blurred by a Gaussian of std s has covariance ∝ exp(−r²/4s²)), then
 * normalised to exactly zero mean and unit variance over the tile. Bilinear interpolation between
 * nodes; the gradient is the central difference at the nodes, interpolated alike. The noise depends
 * on the seed only; amplitude, angles and ℓ only rescale it, so changing them is cheap.
 *
 * Approximations: the contact line is read at two points, not integrated around its perimeter
 * (drops much wider than ℓ average the field out in reality and here do not); the gradient force
 * assumes the field is linear across the drop.
 */
import { Random } from '../random';

/** Lattice nodes per side of the periodic tile (a power of two: indices wrap with a mask). */
export const FIELD_NODES = 256;
/** Lattice spacing in correlation lengths. */
export const FIELD_SPACING = 0.25;

const N = FIELD_NODES;
const MASK = N - 1;
const scratchU = new Float64Array(1);
const scratchV = new Float64Array(1);
const EMPTY = new Float64Array(0);

export class ContactField {
  /**
   * Baked cos θ_a(x), cos θ_r(x) and ∇cos θ_s (per m) at the nodes. The six tiles (3 MB) are
   * allocated by the first configure(), so a simulation that never switches the field on
   * (`contactAngleSpread` 0, the paper) never holds them; configure() runs in setParams, never in a step.
   */
  private cosA = EMPTY;
  private cosR = EMPTY;
  private gradU = EMPTY;
  private gradV = EMPTY;
  private noiseA = EMPTY;
  private noiseR = EMPTY;
  /**
   * Output of contactAt(): [0] cos θ_r(rear) − cos θ_a(front) (≥ 0), [1] ∂cos θ_s/∂u and
   * [2] ∂cos θ_s/∂v at the centre, 1/m. A typed array: floats stored here are never boxed.
   */
  readonly result = new Float64Array(3);
  /** [σ rad, ℓ m, 1/spacing 1/m, θ_a rad, θ_r rad, seed, lineSlope 1/m] as configured. */
  private readonly config = new Float64Array([NaN, NaN, NaN, NaN, NaN, NaN, 0]);

  /** Unit Gaussian fields ξ_a, ξ_r on the tile (zero mean, unit variance exactly); empty until first configured. */
  get xiA(): Float64Array {
    return this.noiseA;
  }
  get xiR(): Float64Array {
    return this.noiseR;
  }

  /** True when the amplitude is above 0 (otherwise the simulation does not read the field). */
  get enabled(): boolean {
    return this.config[0] > 0;
  }

  /** Correlation length ℓ, m. */
  get correlationLength(): number {
    return this.config[1];
  }

  /** Amplitude σ (standard deviation of each angle), rad. */
  get amplitude(): number {
    return this.config[0];
  }

  /**
   * How fast hysteresisFor()'s cos θ_r(rear) − cos θ_a(front) can change as its two points move,
   * 1/m: √2 times the steepest edge of either bilinear tile, for each tile. Turning the direction of
   * a drop of contact radius R_c moves each point by at most 2R_c, so the factor changes by at
   * most 2R_c times this.
   */
  get lineSlope(): number {
    return this.config[6];
  }

  /** Turns the field off (amplitude 0) without discarding its noise. */
  disable(): void {
    this.config[0] = 0;
  }

  /**
   * Sets the field up: seed, amplitude σ (rad), correlation length ℓ (m) and the glass's mean
   * angles (rad). Regenerates the noise only when the seed changes; rebakes the angles when
   * anything else does. Allocates its tiles on the first call only.
   */
  configure(seed: number, amplitude: number, correlationLength: number, advancing: number, receding: number): void {
    const c = this.config;
    if (this.cosA.length === 0) {
      this.noiseA = new Float64Array(N * N);
      this.noiseR = new Float64Array(N * N);
      this.cosA = new Float64Array(N * N);
      this.cosR = new Float64Array(N * N);
      this.gradU = new Float64Array(N * N);
      this.gradV = new Float64Array(N * N);
    }
    if (c[5] !== seed) {
      generate(seed, this.noiseA, this.noiseR);
      c[5] = seed;
      c[0] = NaN; // force a rebake
    }
    if (c[0] === amplitude && c[1] === correlationLength && c[3] === advancing && c[4] === receding) return;
    c[0] = amplitude;
    c[1] = correlationLength;
    c[2] = 1 / (FIELD_SPACING * correlationLength);
    c[3] = advancing;
    c[4] = receding;
    const { noiseA: xiA, noiseR: xiR, cosA, cosR, gradU, gradV } = this;
    // cos θ_s at the nodes into gradU first, then central differences over 2 spacings
    for (let k = 0; k < N * N; k++) {
      let a = advancing + amplitude * xiA[k];
      if (a > Math.PI) a = Math.PI;
      if (a < 0) a = 0;
      let r = receding + amplitude * xiR[k];
      if (r > a) r = a;
      if (r < 0) r = 0;
      cosA[k] = Math.cos(a);
      cosR[k] = Math.cos(r);
      gradU[k] = Math.cos(0.5 * (a + r));
    }
    let steepA = 0;
    let steepR = 0;
    for (let y = 0; y < N; y++) {
      for (let x = 0; x < N; x++) {
        const k = y * N + x;
        const right = y * N + ((x + 1) & MASK);
        const up = ((y + 1) & MASK) * N + x;
        steepA = Math.max(steepA, Math.abs(cosA[right] - cosA[k]), Math.abs(cosA[up] - cosA[k]));
        steepR = Math.max(steepR, Math.abs(cosR[right] - cosR[k]), Math.abs(cosR[up] - cosR[k]));
      }
    }
    c[6] = Math.SQRT2 * (steepA + steepR) * c[2];
    const half = 0.5 * c[2];
    for (let y = 0; y < N; y++) {
      for (let x = 0; x < N; x++) {
        gradV[y * N + x] = half * (gradU[((y + 1) & MASK) * N + x] - gradU[((y - 1) & MASK) * N + x]);
      }
    }
    // gradU still holds cos θ_s: difference each row in place, keeping the left neighbour's old value
    for (let y = 0; y < N; y++) {
      const row = y * N;
      const first = gradU[row];
      let previous = gradU[row + MASK];
      for (let x = 0; x < N; x++) {
        const here = gradU[row + x];
        const next = x === MASK ? first : gradU[row + x + 1];
        gradU[row + x] = half * (next - previous);
        previous = here;
      }
    }
  }

  /**
   * Inputs of hysteresisFor(): [0] dirU, [1] dirV (the unit direction of motion or drive), [2] the
   * contact radius R_c (m). Typed-array slots, so no float crosses the call.
   */
  readonly input = new Float64Array(3);

  /**
   * Reads the field for a drop at (u, v) (m) whose contact line reaches `reach` (m, its contact
   * radius) along the unit direction (dirU, dirV): the advancing angle at the front point, the
   * receding angle at the rear point, the gradient at the centre. Writes `result`.
   */
  contactAt(u: number, v: number, dirU: number, dirV: number, reach: number): void {
    scratchU[0] = u;
    scratchV[0] = v;
    this.input[0] = dirU;
    this.input[1] = dirV;
    this.input[2] = reach;
    this.hysteresisFor(scratchU, scratchV, 0);
    this.gradientFor(scratchU, scratchV, 0);
  }

  /** result[0] = cos θ_r(rear) − cos θ_a(front) (≥ 0) for the drop at (posU[i], posV[i]) and `input`. */
  hysteresisFor(posU: Float64Array, posV: Float64Array, i: number): void {
    const inv = this.config[2];
    const d = this.input;
    const reachU = d[2] * d[0];
    const reachV = d[2] * d[1];
    // front point: cos θ_a
    let x = (posU[i] + reachU) * inv;
    let y = (posV[i] + reachV) * inv;
    let fx = Math.floor(x);
    let fy = Math.floor(y);
    let c0 = fx & MASK;
    let tx = x - fx;
    let ty = y - fy;
    let c1 = (c0 + 1) & MASK;
    let j0 = (fy & MASK) * N;
    let j1 = ((fy + 1) & MASK) * N;
    let a = this.cosA;
    const front = (1 - ty) * (a[j0 + c0] + tx * (a[j0 + c1] - a[j0 + c0])) + ty * (a[j1 + c0] + tx * (a[j1 + c1] - a[j1 + c0]));
    // rear point: cos θ_r
    x = (posU[i] - reachU) * inv;
    y = (posV[i] - reachV) * inv;
    fx = Math.floor(x);
    fy = Math.floor(y);
    c0 = fx & MASK;
    tx = x - fx;
    ty = y - fy;
    c1 = (c0 + 1) & MASK;
    j0 = (fy & MASK) * N;
    j1 = ((fy + 1) & MASK) * N;
    a = this.cosR;
    const out = this.result;
    out[0] = (1 - ty) * (a[j0 + c0] + tx * (a[j0 + c1] - a[j0 + c0])) + ty * (a[j1 + c0] + tx * (a[j1 + c1] - a[j1 + c0])) - front;
    if (!(out[0] > 0)) out[0] = 0;
  }

  /** result[1], result[2] = ∇cos θ_s (1/m) at (posU[i], posV[i]). */
  gradientFor(posU: Float64Array, posV: Float64Array, i: number): void {
    const inv = this.config[2];
    const x = posU[i] * inv;
    const y = posV[i] * inv;
    const fx = Math.floor(x);
    const fy = Math.floor(y);
    const c0 = fx & MASK;
    const tx = x - fx;
    const ty = y - fy;
    const c1 = (c0 + 1) & MASK;
    const j0 = (fy & MASK) * N;
    const j1 = ((fy + 1) & MASK) * N;
    const out = this.result;
    let a = this.gradU;
    out[1] = (1 - ty) * (a[j0 + c0] + tx * (a[j0 + c1] - a[j0 + c0])) + ty * (a[j1 + c0] + tx * (a[j1 + c1] - a[j1 + c0]));
    a = this.gradV;
    out[2] = (1 - ty) * (a[j0 + c0] + tx * (a[j0 + c1] - a[j0 + c0])) + ty * (a[j1 + c0] + tx * (a[j1 + c1] - a[j1 + c0]));
  }

  /** The angles θ_a(x), θ_r(x) (rad) at (u, v), bilinearly interpolated: for tests and plots. */
  anglesAt(u: number, v: number): { advancing: number; receding: number } {
    const inv = this.config[2];
    const x = u * inv;
    const y = v * inv;
    const fx = Math.floor(x);
    const fy = Math.floor(y);
    const i = fx & MASK;
    const j = fy & MASK;
    const tx = x - fx;
    const ty = y - fy;
    const i1 = (i + 1) & MASK;
    const j0 = j * N;
    const j1 = ((j + 1) & MASK) * N;
    const lerp = (a: Float64Array): number => (1 - ty) * (a[j0 + i] + tx * (a[j0 + i1] - a[j0 + i])) + ty * (a[j1 + i] + tx * (a[j1 + i1] - a[j1 + i]));
    return { advancing: Math.acos(lerp(this.cosA)), receding: Math.acos(lerp(this.cosR)) };
  }
}

/** Blur taps either side: 4.3 standard deviations of the kernel (ℓ/√2 = 2√2 nodes). */
const TAPS = 12;

/** Fills ξ_a and ξ_r: seeded white noise, periodic Gaussian blur, normalised to mean 0 and variance 1. */
function generate(seed: number, xiA: Float64Array, xiR: Float64Array): void {
  const rng = new Random((seed ^ 0x5bd1e995) >>> 0);
  const s = Math.SQRT2 / FIELD_SPACING / 2; // kernel std in nodes: (ℓ/√2) / (ℓ/4) = 2√2
  const kernel = new Float64Array(2 * TAPS + 1);
  for (let t = -TAPS; t <= TAPS; t++) kernel[t + TAPS] = Math.exp((-0.5 * t * t) / (s * s));
  const tmp = new Float64Array(N * N);
  for (const xi of [xiA, xiR]) {
    for (let k = 0; k < N * N; k++) {
      // Box–Muller
      xi[k] = Math.sqrt(-2 * Math.log(rng.nextOpen())) * Math.cos(2 * Math.PI * rng.next());
    }
    for (let y = 0; y < N; y++) {
      for (let x = 0; x < N; x++) {
        let sum = 0;
        for (let t = -TAPS; t <= TAPS; t++) sum += kernel[t + TAPS] * xi[y * N + ((x + t) & MASK)];
        tmp[y * N + x] = sum;
      }
    }
    for (let y = 0; y < N; y++) {
      for (let x = 0; x < N; x++) {
        let sum = 0;
        for (let t = -TAPS; t <= TAPS; t++) sum += kernel[t + TAPS] * tmp[((y + t) & MASK) * N + x];
        xi[y * N + x] = sum;
      }
    }
    let mean = 0;
    for (let k = 0; k < N * N; k++) mean += xi[k];
    mean /= N * N;
    let variance = 0;
    for (let k = 0; k < N * N; k++) variance += (xi[k] - mean) ** 2;
    const scale = 1 / Math.sqrt(variance / (N * N));
    for (let k = 0; k < N * N; k++) xi[k] = (xi[k] - mean) * scale;
  }
}
