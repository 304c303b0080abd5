import { describe, expect, it } from 'vitest';
import {
  GUNN_KINZER_D, GUNN_KINZER_V, Random, createSimulation, impactIntegral, mpDensity, mpInverseCdf, mpLambda,
  mpMeanDiameter, normalClosingSpeed, sampleImpactDiameter, terminalVelocity, terminalVelocityAtlas, DEG, kmh,
} from '../../src/sim';

/** Pearson χ² of observed counts against expected counts. */
function chiSquare(observed: number[], expected: number[]): number {
  return observed.reduce((s, o, i) => s + (o - expected[i]) ** 2 / expected[i], 0);
}
// χ² critical values at p = 0.001
const CHI2_999: Record<number, number> = { 19: 43.82, 29: 58.3 };

describe('Marshall–Palmer raindrop sizes', () => {
  it('Λ = 4.1 R^−0.21 and N(D) = 8000 e^(−ΛD)', () => {
    expect(mpLambda(1)).toBeCloseTo(4.1, 12);
    expect(mpLambda(10)).toBeCloseTo(2.52804, 5); // 4.1 · 10^−0.21 = 4.1 · 0.616595
    // N(1 mm) at 10 mm/h = 8000 · e^−2.52804 = 8000 · 0.0798153 = 638.52 m⁻³ mm⁻¹
    expect(mpDensity(1, 10)).toBeCloseTo(638.52, 1);
  });

  it('the inverse-CDF sampler matches the analytic truncated distribution (χ², 20 bins, p > 0.001) and its mean', () => {
    const lambda = mpLambda(10);
    const dMin = 0.1;
    const dMax = 6;
    const rng = new Random(7);
    const bins = 20;
    const width = (dMax - dMin) / bins;
    const observed = new Array(bins).fill(0);
    const samples = 200_000;
    let sum = 0;
    let lo = Infinity;
    let hi = -Infinity;
    for (let k = 0; k < samples; k++) {
      const d = mpInverseCdf(rng.nextOpen(), lambda, dMin, dMax);
      lo = Math.min(lo, d);
      hi = Math.max(hi, d);
      sum += d;
      observed[Math.min(bins - 1, Math.floor((d - dMin) / width))]++;
    }
    expect(lo).toBeGreaterThanOrEqual(dMin);
    expect(hi).toBeLessThanOrEqual(dMax);
    const total = Math.exp(-lambda * dMin) - Math.exp(-lambda * dMax);
    const expected = observed.map((_, b) => {
      const a = dMin + b * width;
      return (samples * (Math.exp(-lambda * a) - Math.exp(-lambda * (a + width)))) / total;
    });
    // merge the sparse tail bins (expected < 5) into the last kept bin
    while (expected.length > 2 && expected[expected.length - 1] < 5) {
      expected[expected.length - 2] += expected.pop()!;
      observed[observed.length - 2] += observed.pop()!;
    }
    const dof = expected.length - 1;
    const chi2 = chiSquare(observed, expected);
    expect(chi2).toBeLessThan(dof <= 19 ? CHI2_999[19] : CHI2_999[29]);
    const mean = sum / samples;
    const analytic = mpMeanDiameter(lambda, dMin, dMax);
    expect(Math.abs(mean / analytic - 1)).toBeLessThan(0.005);
    // untruncated MP mean is 1/Λ + Dmin for an exponential shifted to Dmin
    expect(analytic).toBeCloseTo(1 / lambda + dMin, 2);
  });
});

describe('terminal speed and impact flux', () => {
  it('Gunn & Kinzer data are reproduced exactly; Atlas fit agrees within 2 % for 0.5–5.8 mm', () => {
    GUNN_KINZER_D.forEach((d, i) => expect(terminalVelocity(d)).toBeCloseTo(GUNN_KINZER_V[i], 12));
    // PHYSICS.md: within 2 % of the data for 0.5–5.8 mm (worst at 0.5 mm: 9.65 − 10.3 e^−0.3 = 2.0196
    // vs 2.06, −2.0 %); between the data points the table is interpolated linearly, hence 3 % there
    GUNN_KINZER_D.forEach((d, i) => {
      if (d >= 0.5) expect(Math.abs(terminalVelocityAtlas(d) / GUNN_KINZER_V[i] - 1)).toBeLessThan(0.02);
    });
    for (let d = 0.5; d <= 5.8; d += 0.05) {
      expect(Math.abs(terminalVelocityAtlas(d) / terminalVelocity(d) - 1)).toBeLessThan(0.03);
    }
    expect(terminalVelocityAtlas(0.05)).toBe(0);
    expect(terminalVelocity(8)).toBe(9.17);
  });

  it('impact sizes follow N(D) v_n(D): big drops are over-represented at speed (χ², p > 0.001)', () => {
    const lambda = mpLambda(10);
    const u = kmh(100);
    const tilt = 45 * DEG;
    const rng = new Random(11);
    const bins = 20;
    const dMin = 0.1;
    const dMax = 4;
    const width = (dMax - dMin) / bins;
    const observed = new Array(bins).fill(0);
    const samples = 100_000;
    for (let k = 0; k < samples; k++) {
      observed[Math.min(bins - 1, Math.floor((sampleImpactDiameter(rng, lambda, dMin, dMax, u, tilt) - dMin) / width))]++;
    }
    const total = impactIntegral(10, u, tilt, dMin, dMax);
    const expected = observed.map((_, b) => (samples * impactIntegral(10, u, tilt, dMin + b * width, dMin + (b + 1) * width, undefined, 40)) / total);
    while (expected[expected.length - 1] < 5) {
      expected[expected.length - 2] += expected.pop()!;
      observed[observed.length - 2] += observed.pop()!;
    }
    expect(chiSquare(observed, expected)).toBeLessThan(CHI2_999[19]);
    // v_n = U sin α + v_t cos α
    expect(normalClosingSpeed(2, u, tilt)).toBeCloseTo(u * Math.SQRT1_2 + 6.49 * Math.SQRT1_2, 12);
  });

  it('impact flux ∫ N(D) v_n(D) dD in m⁻² s⁻¹, against numbers worked out independently', () => {
    // The car-speed part is analytic: U sin α ∫ N dD = U sin α (N0/Λ)(e^−ΛDmin − e^−ΛDmax);
    // 10 mm/h, 0.1–6 mm: (8000/2.52804)(e^−0.252804 − e^−15.1682) = 3164.51 · 0.776612 = 2457.62 m⁻³;
    // at 100 km/h (27.7778 m/s) and 45°: 2457.62 · 27.7778 · 0.707107 = 48272.3 m⁻² s⁻¹.
    const tilt = 45 * DEG;
    const carPart = impactIntegral(10, kmh(100), tilt, 0.1, 6) - impactIntegral(10, 0, tilt, 0.1, 6);
    expect(Math.abs(carPart / 48272.3 - 1)).toBeLessThan(1e-5);
    // The falling part, ∫ N v_t dD over the piecewise-linear Gunn–Kinzer table, integrated apart
    // (trapezoid rule, 2·10⁶ intervals): 4714.44 m⁻² s⁻¹ at 10 mm/h, × cos 45° = 3333.61.
    expect(Math.abs(impactIntegral(10, 0, tilt, 0.1, 6) / 3333.61 - 1)).toBeLessThan(1e-4);
    // 500 mm/h: Λ = 1.11173, ∫ N dD = 6429.72 m⁻³, ∫ N v_t dD = 21742.75 m⁻² s⁻¹;
    // at 100 km/h: 6429.72 · 19.6419 + 21742.75 · 0.707107 = 141666 m⁻² s⁻¹
    expect(Math.abs(impactIntegral(500, kmh(100), tilt, 0.1, 6) / 141666 - 1)).toBeLessThan(1e-4);
    // 30° (sin ≠ cos, so a swapped projection shows): 2457.62 · 27.7778 · 0.5 + 4714.44 · 0.866025
    // = 34133.6 + 4082.82 = 38216.4 m⁻² s⁻¹
    expect(Math.abs(impactIntegral(10, kmh(100), 30 * DEG, 0.1, 6) / 38216.4 - 1)).toBeLessThan(1e-4);
    // vertical glass, parked car: rain falls past it
    expect(impactIntegral(10, 0, 90 * DEG, 0.1, 6)).toBeLessThan(1e-12);
  });

  it('the simulation rains at the integrated flux, splits particles from mist and balances its water budget', () => {
    const params = { rainRate: 20, carSpeed: 60, seed: 3 };
    const sim = createSimulation(params, { capacity: 50_000 });
    const seconds = 2;
    for (let k = 0; k < seconds * 240; k++) sim.step();
    const b = sim.budget;
    const area = sim.glass.width * sim.glass.height;
    // 20 mm/h, 60 km/h, 45°, integrated apart as above: 39105.4 m⁻² s⁻¹ over 0.1–6 mm, of which
    // 32751.4 below the 1 mm mist size, carrying 2.71695e-6 m³ m⁻² s⁻¹ of water. The glass bent with
    // R_c = 5 m catches the mean of cos(u/R_c) of it: (2 · 5 / 1) sin(1 / (2 · 5)) = 0.998334.
    const bend = 0.998334;
    expect(Math.abs(sim.mist.impactRate / (32751.4 * bend) - 1)).toBeLessThan(1e-4);
    expect(Math.abs(sim.mist.volumeRate / (2.71695e-6 * bend) - 1)).toBeLessThan(1e-4);
    const expectedImpacts = 39105.4 * bend * area * seconds;
    const impacts = b.rainedCount + b.mistCount + b.overflowCount;
    // Poisson: 5 σ band
    expect(Math.abs(impacts - expectedImpacts)).toBeLessThan(5 * Math.sqrt(expectedImpacts));
    const expectedMist = 32751.4 * bend * area * seconds;
    expect(Math.abs(b.mistCount - expectedMist)).toBeLessThan(5 * Math.sqrt(expectedMist));
    expect(b.rainedCount).toBeGreaterThan(0);
    const expectedMistVolume = 2.71695e-6 * bend * area * seconds;
    expect(Math.abs(b.mistVolume / expectedMistVolume - 1)).toBeLessThan(0.1);
    // every particle is at least the mist size
    for (let i = 0; i < sim.pool.count; i++) expect(sim.pool.volume[i]).toBeGreaterThanOrEqual((Math.PI / 6) * 1e-9 * 0.999);
    // water budget: added + rained = on glass + removed
    const inflow = b.addedVolume + b.rainedVolume;
    expect(Math.abs(inflow - (b.onGlassVolume + b.removedVolume)) / inflow).toBeLessThan(1e-9);
    expect(sim.mist.coverageRate).toBeGreaterThan(0);
  });

  it('the simulation’s sampler (ImpactSampler, as sampleImpactDiameter) lands sizes distributed as N(D) v_n(D) (χ², p > 0.001)', () => {
    // parked car, 45°: v_n = v_t(D) cos α, so the acceptance by v_n(D)/v_n(Dmax) shapes the sizes strongly.
    // Expected shares come from PHYSICS.md alone (Gunn–Kinzer table typed here, trapezoid rule).
    const gkD = [0, 0.2, 0.5, 1.0, 1.4, 2.0, 3.0, 4.0, 5.0, 5.8];
    const gkV = [0, 0.72, 2.06, 4.03, 5.17, 6.49, 8.06, 8.83, 9.09, 9.17];
    const vt = (d: number): number => {
      if (d >= 5.8) return 9.17;
      let i = 1;
      while (d > gkD[i]) i++;
      return gkV[i - 1] + ((d - gkD[i - 1]) / (gkD[i] - gkD[i - 1])) * (gkV[i] - gkV[i - 1]);
    };
    const lambda = 4.1 * 10 ** -0.21;
    const flux = (a: number, b: number): number => {
      const n = 2000;
      const h = (b - a) / n;
      let sum = 0;
      for (let i = 0; i <= n; i++) sum += (i === 0 || i === n ? 0.5 : 1) * Math.exp(-lambda * (a + i * h)) * vt(a + i * h);
      return sum * h;
    };
    const edges = [0.1, 0.3, 0.5, 0.7, 0.9, 1.1, 1.4, 1.8, 2.4, 6];
    const sim = createSimulation({ rainRate: 10, carSpeed: 0, seed: 12, mistDiameter: 0, curvatureRadius: 0 }, { capacity: 30_000 });
    const observed = new Array(edges.length - 1).fill(0);
    let lastId = 0;
    for (let k = 0; k < 5 * 240; k++) {
      sim.step();
      const p = sim.pool;
      let newest = lastId;
      for (let i = 0; i < p.count; i++) {
        if (p.id[i] <= lastId) continue;
        const d = Math.cbrt((6 * p.volume[i]) / Math.PI) * 1e3; // mm
        let bin = 0;
        while (bin < observed.length - 1 && d >= edges[bin + 1]) bin++;
        observed[bin]++;
        newest = Math.max(newest, p.id[i]);
      }
      lastId = newest;
    }
    const total = observed.reduce((a, b) => a + b, 0);
    expect(total).toBeGreaterThan(5000);
    const all = flux(0.1, 6);
    const expected = observed.map((_, b) => (total * flux(edges[b], edges[b + 1])) / all);
    expect(chiSquare(observed, expected)).toBeLessThan(26.12); // 8 degrees of freedom, p = 0.001
  });

  it('a tightly bent glass catches 2/π of the rain, most of it in the middle (density ∝ cos(u/R_c))', () => {
    // R_c = W/π: the normal at u leans by φ = u/R_c up to ±90°, the closing speed falls as cos φ;
    // mean over the glass (2R_c/W) sin(W/2R_c) = (2/π) sin(π/2) = 0.636620; the middle half
    // |u| < W/4 gets sin(W/4R_c) / sin(W/2R_c) = sin(π/4) = 0.707107 of the impacts (0.5 if uniform).
    const params = { rainRate: 20, carSpeed: 60, seed: 8, mistDiameter: 0, curvatureRadius: 1 / Math.PI };
    const sim = createSimulation(params, { capacity: 20_000 });
    const seconds = 0.5;
    let lastId = 0;
    let middle = 0;
    let landed = 0;
    for (let k = 0; k < seconds * 240; k++) {
      sim.step();
      const p = sim.pool;
      let newest = lastId;
      for (let i = 0; i < p.count; i++) {
        if (p.id[i] <= lastId) continue; // rained this step: not yet moved or merged
        landed++;
        if (Math.abs(p.posU[i]) < 0.25) middle++;
        newest = Math.max(newest, p.id[i]);
      }
      lastId = newest;
    }
    const b = sim.budget;
    expect(b.mistCount).toBe(0);
    expect(landed).toBe(b.rainedCount);
    const expected = 39105.4 * 0.63662 * 0.5 * seconds;
    expect(Math.abs(b.rainedCount + b.overflowCount - expected)).toBeLessThan(5 * Math.sqrt(expected));
    const share = middle / landed;
    expect(Math.abs(share - 0.707107)).toBeLessThan(5 * Math.sqrt((0.707107 * 0.292893) / landed));
  });

  it('mist split edges: a mist size of 0 makes every impact a particle, one above Dmax makes none', () => {
    const all = createSimulation({ rainRate: 20, carSpeed: 60, mistDiameter: 0 }, { capacity: 20_000 });
    const none = createSimulation({ rainRate: 20, carSpeed: 60, mistDiameter: 10 }, { capacity: 20_000 });
    for (let k = 0; k < 60; k++) {
      all.step();
      none.step();
    }
    expect(all.budget.mistCount).toBe(0);
    expect(all.mist.impactRate).toBe(0);
    expect(all.budget.rainedCount).toBeGreaterThan(100);
    expect(none.budget.rainedCount).toBe(0);
    expect(none.budget.mistCount).toBeGreaterThan(100);
    // with no particles the mist layer takes the whole flux: 39105.4 · 0.998334 m⁻² s⁻¹
    expect(Math.abs(none.mist.impactRate / (39105.4 * 0.998334) - 1)).toBeLessThan(1e-4);
  });

  it('500 mm/h, the heaviest rain allowed: the impact count follows the flux and nothing goes non-finite', () => {
    const sim = createSimulation({ rainRate: 500, carSpeed: 100, seed: 6 }, { capacity: 60_000 });
    const seconds = 0.25;
    for (let k = 0; k < seconds * 240; k++) sim.step();
    const b = sim.budget;
    // 141666 m⁻² s⁻¹ (above) · 0.998334 · 0.5 m² · 0.25 s
    const expected = 141666 * 0.998334 * 0.5 * seconds;
    expect(Math.abs(b.rainedCount + b.mistCount + b.overflowCount - expected)).toBeLessThan(5 * Math.sqrt(expected));
    const p = sim.pool;
    for (let i = 0; i < p.count; i++) expect(Number.isFinite(p.posU[i] + p.posV[i] + p.velU[i] + p.velV[i] + p.radius[i])).toBe(true);
    const inflow = b.addedVolume + b.rainedVolume;
    expect(Math.abs(inflow - (b.onGlassVolume + b.removedVolume)) / inflow).toBeLessThan(1e-9);
  });

  it('no rain, no impacts; a parked car in rain is hit only by falling drops', () => {
    const dry = createSimulation({ rainRate: 0 });
    for (let k = 0; k < 240; k++) dry.step();
    expect(dry.budget.rainedCount + dry.budget.mistCount).toBe(0);
    const parked = impactIntegral(10, 0, 45 * DEG, 0.1, 6);
    const driving = impactIntegral(10, kmh(100), 45 * DEG, 0.1, 6);
    expect(parked).toBeGreaterThan(0);
    expect(driving / parked).toBeGreaterThan(3);
  });
});
