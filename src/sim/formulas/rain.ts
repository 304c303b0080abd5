/**
 * Rain (paper §3.8): Marshall–Palmer drop sizes, Gunn–Kinzer terminal speeds and the impact flux
 * through the tilted glass of a moving car (docs/physics.md). Diameters in mm (as in the MP law), speeds
 * in m/s, rates in SI.
 */
import type { Random } from '../random';

/** N0 of Marshall–Palmer, m⁻³ mm⁻¹. */
export const MP_N0 = 8000;

/** Λ(R) = 4.1 R^−0.21 (mm⁻¹) for a rain rate R in mm/h. */
export function mpLambda(rainRate: number): number {
  return 4.1 * Math.pow(rainRate, -0.21);
}

/** Marshall–Palmer number density N(D) = N0 e^(−Λ D), m⁻³ mm⁻¹. */
export function mpDensity(diameter: number, rainRate: number): number {
  return MP_N0 * Math.exp(-mpLambda(rainRate) * diameter);
}

/** Inverse-CDF sample of D on [Dmin, Dmax] from u ∈ (0, 1) (docs/physics.md), mm. */
export function mpInverseCdf(u: number, lambda: number, dMin: number, dMax: number): number {
  const eMin = Math.exp(-lambda * dMin);
  const eMax = Math.exp(-lambda * dMax);
  return -Math.log(eMin - u * (eMin - eMax)) / lambda;
}

/** Mean diameter of the truncated MP population on [Dmin, Dmax], mm (analytic). */
export function mpMeanDiameter(lambda: number, dMin: number, dMax: number): number {
  const f = (d: number): number => (-Math.exp(-lambda * d) * (d + 1 / lambda)) / lambda; // ∫ D e^(−ΛD) dD
  const num = f(dMax) - f(dMin);
  const den = (Math.exp(-lambda * dMin) - Math.exp(-lambda * dMax)) / lambda;
  return num / den;
}

/** Gunn & Kinzer (1949) terminal speeds: diameters (mm) and speeds (m/s). */
export const GUNN_KINZER_D = [0, 0.2, 0.5, 1.0, 1.4, 2.0, 3.0, 4.0, 5.0, 5.8] as const;
export const GUNN_KINZER_V = [0, 0.72, 2.06, 4.03, 5.17, 6.49, 8.06, 8.83, 9.09, 9.17] as const;

/**
 * Terminal fall speed (m/s) of a raindrop of diameter D (mm): piecewise-linear through the
 * Gunn–Kinzer data (through 0 at D = 0), constant beyond 5.8 mm.
 */
export function terminalVelocity(diameter: number): number {
  if (!(diameter > 0)) return 0;
  const d = GUNN_KINZER_D;
  const v = GUNN_KINZER_V;
  if (diameter >= d[d.length - 1]) return v[v.length - 1];
  let i = 1;
  while (diameter > d[i]) i++;
  const f = (diameter - d[i - 1]) / (d[i] - d[i - 1]);
  return v[i - 1] + f * (v[i] - v[i - 1]);
}

/** Atlas (1973) fit v_t = 9.65 − 10.3 e^(−0.6 D), clamped at 0 (m/s, D mm). */
export function terminalVelocityAtlas(diameter: number): number {
  return Math.max(0, 9.65 - 10.3 * Math.exp(-0.6 * diameter));
}

/**
 * Normal closing speed between a raindrop and the glass in the car's frame (m/s):
 * v_n = U sin α + v_t(D) cos α (U car speed m/s, α tilt rad).
 */
export function normalClosingSpeed(diameter: number, carSpeed: number, tilt: number): number {
  return carSpeed * Math.sin(tilt) + terminalVelocity(diameter) * Math.cos(tilt);
}

/**
 * ∫_{d0}^{d1} N(D) v_n(D) w(D) dD by Simpson's rule (n even), with a weight w(D); the impact
 * rate per unit glass area (m⁻² s⁻¹) for w = 1.
 */
export function impactIntegral(
  rainRate: number,
  carSpeed: number,
  tilt: number,
  d0: number,
  d1: number,
  weight: (d: number) => number = () => 1,
  n = 400,
): number {
  if (!(rainRate > 0) || !(d1 > d0)) return 0;
  const h = (d1 - d0) / n;
  let sum = 0;
  for (let i = 0; i <= n; i++) {
    const d = d0 + i * h;
    const f = mpDensity(d, rainRate) * normalClosingSpeed(d, carSpeed, tilt) * weight(d);
    sum += f * (i === 0 || i === n ? 1 : i % 2 === 1 ? 4 : 2);
  }
  return (sum * h) / 3;
}

/**
 * Impact diameters (mm): Marshall–Palmer draws by the inverse CDF on [Dmin, Dmax], accepted with
 * probability v_n(D)/v_n(Dmax), so sizes follow N(D) v_n(D). v_n is tabulated at 1024 even steps
 * over [Dmin, Dmax] when configured (piecewise-linear like the Gunn–Kinzer data it comes from).
 * count() draws how many impacts a step gets and fill() their diameters into an array, taking no
 * float argument and returning none: the rain stage calls them every step (docs/hot-path.md H3).
 */
export class ImpactSampler {
  private lambda = 1;
  private dMin = 0.1;
  private dMax = 6;
  private carSpeed = 0;
  private tilt = 0;
  private eMin = 1;
  private eSpan = 0.5;
  private vnScale = 1;
  /** Mean impacts per draw of count(). */
  private mean = 0;
  private expMinusMean = 1;
  /** v_n at the table's points, m/s. */
  private readonly vn = new Float64Array(1025);
  /** count()'s and fill()'s uniforms (Random.nextInto(): they run once a step, inlined into a large stage or not at all). */
  private readonly draws = new Float64Array(2);

  constructor() {
    this.configure(1, 0.1, 6, 0, 0);
  }

  /**
   * The rain and glass the draws are for: Λ (mm⁻¹), the diameter range (mm), car speed (m/s), tilt
   * (rad), and the mean number of impacts count() draws (a step's, ≥ 0).
   */
  configure(lambda: number, dMin: number, dMax: number, carSpeed: number, tilt: number, meanCount = 0): void {
    this.mean = meanCount > 0 ? meanCount : 0;
    this.expMinusMean = Math.exp(-this.mean);
    if (lambda === this.lambda && dMin === this.dMin && dMax === this.dMax && carSpeed === this.carSpeed && tilt === this.tilt) return;
    this.lambda = lambda;
    this.dMin = dMin;
    this.dMax = dMax;
    this.carSpeed = carSpeed;
    this.tilt = tilt;
    this.eMin = Math.exp(-lambda * dMin);
    this.eSpan = this.eMin - Math.exp(-lambda * dMax);
    const last = this.vn.length - 1;
    this.vnScale = last / (dMax - dMin);
    for (let k = 0; k <= last; k++) this.vn[k] = normalClosingSpeed(dMin + ((dMax - dMin) * k) / last, carSpeed, tilt);
  }

  /**
   * A Poisson-distributed number of impacts of the configured mean: below a mean of 30 by
   * inversion of the cumulative distribution (one uniform), above by the normal approximation
   * (rounded, at least 0).
   */
  count(rng: Random): number {
    const mean = this.mean;
    if (!(mean > 0)) return 0;
    const u = this.draws;
    if (mean < 30) {
      rng.nextInto(u, 0);
      const x = u[0];
      let n = 0;
      let p = this.expMinusMean; // P(N = n)
      let cdf = p;
      while (x >= cdf && n < 1000) {
        n++;
        p *= mean / n;
        cdf += p;
      }
      return n;
    }
    rng.nextOpenInto(u, 0);
    rng.nextInto(u, 1);
    const gauss = Math.sqrt(-2 * Math.log(u[0])) * Math.cos(2 * Math.PI * u[1]);
    return Math.max(0, Math.round(mean + Math.sqrt(mean) * gauss));
  }

  /**
   * Writes `count` impact diameters (mm) into out[0 … count−1]; NaN for a draw whose 1000 tries
   * were all rejected (v_n ≡ 0: parked with no fall).
   */
  fill(rng: Random, out: Float64Array, count: number): void {
    const vn = this.vn;
    const last = vn.length - 1;
    const vMax = vn[last];
    const lambda = this.lambda;
    const dMin = this.dMin;
    const eMin = this.eMin;
    const eSpan = this.eSpan;
    const scale = this.vnScale;
    const u = this.draws;
    for (let k = 0; k < count; k++) {
      out[k] = NaN;
      for (let tries = 0; tries < 1000 && vMax > 0; tries++) {
        // mpInverseCdf(u) with u uniform in (0, 1)
        rng.nextOpenInto(u, 0);
        const d = -Math.log(eMin - u[0] * eSpan) / lambda;
        let x = (d - dMin) * scale;
        if (x < 0) x = 0;
        else if (x > last) x = last;
        const j = Math.min(x | 0, last - 1);
        rng.nextInto(u, 1);
        if (u[1] * vMax < vn[j] + (x - j) * (vn[j + 1] - vn[j])) {
          out[k] = d;
          break;
        }
      }
    }
  }
}

const oneSampler = new ImpactSampler();
const oneImpact = new Float64Array(1);

/**
 * Samples one impact diameter (mm) with an ImpactSampler: sizes follow N(D) v_n(D). Returns NaN
 * if 1000 draws are all rejected (v_n ≡ 0: parked with no fall).
 */
export function sampleImpactDiameter(
  rng: Random,
  lambda: number,
  dMin: number,
  dMax: number,
  carSpeed: number,
  tilt: number,
): number {
  oneSampler.configure(lambda, dMin, dMax, carSpeed, tilt);
  oneSampler.fill(rng, oneImpact, 1);
  return oneImpact[0];
}
