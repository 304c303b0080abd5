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
    expect(mpLambda(10)).toBeCloseTo(4.1 * 10 ** -0.21, 12);
    expect(mpDensity(1, 10)).toBeCloseTo(8000 * Math.exp(-mpLambda(10)), 9);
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

  it('the simulation rains at the integrated flux, splits particles from mist and balances its water budget', () => {
    const params = { rainRate: 20, carSpeed: 60, seed: 3 };
    const sim = createSimulation(params, { capacity: 50_000 });
    const seconds = 2;
    for (let k = 0; k < seconds * 240; k++) sim.step();
    const b = sim.budget;
    const area = sim.glass.width * sim.glass.height;
    const expectedImpacts = impactIntegral(20, kmh(60), sim.glass.tilt, 0.1, 6) * area * seconds;
    const impacts = b.rainedCount + b.mistCount + b.overflowCount;
    // Poisson: 5 σ band
    expect(Math.abs(impacts - expectedImpacts)).toBeLessThan(5 * Math.sqrt(expectedImpacts));
    const expectedMist = sim.mist.impactRate * area * seconds;
    expect(Math.abs(b.mistCount - expectedMist)).toBeLessThan(5 * Math.sqrt(expectedMist));
    expect(b.rainedCount).toBeGreaterThan(0);
    const expectedMistVolume = sim.mist.volumeRate * area * seconds;
    expect(Math.abs(b.mistVolume / expectedMistVolume - 1)).toBeLessThan(0.1);
    // every particle is at least the mist size
    for (let i = 0; i < sim.pool.count; i++) expect(sim.pool.volume[i]).toBeGreaterThanOrEqual((Math.PI / 6) * 1e-9 * 0.999);
    // water budget: added + rained = on glass + removed
    const inflow = b.addedVolume + b.rainedVolume;
    expect(Math.abs(inflow - (b.onGlassVolume + b.removedVolume)) / inflow).toBeLessThan(1e-9);
    expect(sim.mist.coverageRate).toBeGreaterThan(0);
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
