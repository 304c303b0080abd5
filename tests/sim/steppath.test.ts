import { describe, expect, it } from 'vitest';
import { ImpactSampler, Random, createSimulation, microliters } from '../../src/sim';

const quiet = { onWarning: () => {} };

describe('the step runs the tested functions', () => {
  it('the impact count per step is Poisson: mean and variance equal the configured mean (5 σ)', () => {
    const rng = new Random(11);
    const sampler = new ImpactSampler();
    for (const mean of [0.7, 3, 29.5, 80]) {
      sampler.configure(1, 0.1, 6, 10, 0.8, mean);
      const n = 40_000;
      let sum = 0;
      let sum2 = 0;
      let bad = 0;
      for (let k = 0; k < n; k++) {
        const c = sampler.count(rng);
        if (!Number.isInteger(c) || c < 0) bad++;
        sum += c;
        sum2 += c * c;
      }
      expect(bad).toBe(0);
      const m = sum / n;
      const variance = sum2 / n - m * m;
      // standard error of the mean √(λ/n); of the variance ≈ λ √(2/n) (+ the λ/n excess kurtosis term)
      expect(Math.abs(m - mean)).toBeLessThan(5 * Math.sqrt(mean / n));
      expect(Math.abs(variance - mean)).toBeLessThan(5 * Math.sqrt((2 * mean * mean + mean) / n));
    }
    sampler.configure(1, 0.1, 6, 10, 0.8, 0);
    expect(sampler.count(rng)).toBe(0);
  });

  it('set() is setParams() with a batch of one: same checks, same message, nothing changes when refused', () => {
    const warnings: string[] = [];
    const sim = createSimulation({}, { onWarning: (m) => warnings.push(m) });
    const before = { ...sim.params };
    const single = sim.set('recedingAngle', 120); // above θ_a = 105°: breaks a cross rule
    expect(single.ok).toBe(false);
    expect(warnings.at(-1)).toBe('recedingAngle (120°) must not exceed advancingAngle (105°); keeping 90');
    const batch = sim.setParams({ recedingAngle: 120 });
    expect(batch.recedingAngle).toEqual(single);
    expect(warnings.at(-1)).toBe(warnings.at(-2));
    // a larger batch names each value it keeps
    sim.setParams({ recedingAngle: 120, tilt: 20 });
    expect(warnings.at(-1)).toBe('recedingAngle (120°) must not exceed advancingAngle (105°); keeping recedingAngle = 90, tilt = 45');
    expect(sim.params).toEqual(before);
    // a name that is an Object.prototype key is an unknown parameter, not a prototype change
    expect(sim.set('__proto__' as string, { tilt: 3 }).ok).toBe(false);
    expect(sim.set('toString' as string, 1).ok).toBe(false);
    expect(sim.params).toEqual(before);
    expect(sim.set('tilt', 30)).toEqual({ ok: true });
    expect(sim.params.tilt).toBe(30);
  });

  it('a stage that throws is reported by name; the clean-up still runs, so the pool and the budget stay consistent', () => {
    const warnings: string[] = [];
    const sim = createSimulation({ wiperMode: 'high', rainRate: 30, carSpeed: 50, seed: 4 }, { onWarning: (m) => warnings.push(m) });
    for (let k = 0; k < 40; k++) sim.addDrop({ u: -0.4 + 0.02 * k, v: 0.2, volume: microliters(4) });
    for (let k = 0; k < 30; k++) sim.step();
    // a merge stage that fails half-way: it merges one pair (as merge() does: 1 empties into 0 and
    // is marked dead), then throws
    const target = sim as unknown as { stages: { merge: { run: () => void } }; frame: { dead: Uint8Array } };
    target.stages.merge.run = () => {
      const volume = sim.pool.volume;
      volume[0] += volume[1];
      volume[1] = 0;
      target.frame.dead[1] = 1;
      throw new Error('merge exploded');
    };
    const time = sim.time;
    const countBefore = sim.pool.count;
    sim.step();
    expect(warnings.at(-1)).toMatch(/^step 30 failed in merge \(merge exploded\); the stages before it applied, the stages after merge were skipped this step, the clean-up ran$/);
    expect(sim.time).toBeCloseTo(time + 1 / 240, 12);
    expect(sim.steps).toBe(31);
    // the drop merged away before the throw is gone, not left as a zero-volume ghost
    expect(sim.pool.count).toBe(countBefore - 1);
    for (let i = 0; i < sim.pool.count; i++) expect(sim.pool.volume[i]).toBeGreaterThan(0);
    const b = sim.budget;
    const inflow = b.addedVolume + b.rainedVolume;
    expect(Math.abs(inflow - (b.onGlassVolume + b.removedVolume)) / inflow).toBeLessThan(1e-12);
  });
});
