/**
 * Rain (paper §3.8): Marshall–Palmer drop sizes, Gunn–Kinzer terminal speeds and the impact flux
 * through the tilted glass of a moving car (PHYSICS.md). Diameters in mm (as in the MP law), speeds
 * in m/s, rates in SI.
 */
import type { Random } from './random';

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

/** Inverse-CDF sample of D on [Dmin, Dmax] from u ∈ (0, 1) (PHYSICS.md), mm. */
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
 * Samples one impact diameter (mm): an MP draw accepted with probability v_n(D)/v_n(Dmax), so sizes
 * follow N(D) v_n(D). Returns NaN if 1000 draws are all rejected (v_n ≡ 0: parked with no fall).
 */
export function sampleImpactDiameter(
  rng: Random,
  lambda: number,
  dMin: number,
  dMax: number,
  carSpeed: number,
  tilt: number,
): number {
  const vMax = normalClosingSpeed(dMax, carSpeed, tilt);
  if (!(vMax > 0)) return NaN;
  for (let tries = 0; tries < 1000; tries++) {
    const d = mpInverseCdf(rng.nextOpen(), lambda, dMin, dMax);
    if (rng.next() * vMax < normalClosingSpeed(d, carSpeed, tilt)) return d;
  }
  return NaN;
}
