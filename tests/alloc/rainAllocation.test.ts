/**
 * V8-tier check (npm run test:alloc): the rain stage boxes no float per impact once V8 has
 * optimised it (docs/hot-path.md H2: its constants come from its config array, never from the
 * parameters object, whose generic loads box).
 */
import { describe, expect, it } from 'vitest';
import { createSimulation } from '../../src/sim';
import { allocatedBytes } from '../bench/isolate';

describe('the rain stage', () => {
  it('allocates nothing per impact once optimised (30 mm/h: about 40 impacts a step)', { timeout: 60_000 }, async () => {
    const sim = createSimulation({ carSpeed: 50, crosswind: 10, rainRate: 30, seed: 4, glassWidth: 0.6, glassHeight: 0.4 }, { capacity: 4000, onWarning: () => {} });
    const before = sim.budget.mistCount + sim.budget.rainedCount;
    for (let k = 0; k < 4000; k++) sim.step();
    const impactsPerStep = (sim.budget.mistCount + sim.budget.rainedCount - before) / 4000;
    const steps = 200;
    // the least over up to eight runs: one from before the background compiler has finished does not count
    const perStep = (await allocatedBytes(sim, steps, 8)) / steps;
    expect(impactsPerStep).toBeGreaterThan(20);
    // one boxed float per impact would be ≥ 16 B × impactsPerStep
    expect(perStep).toBeLessThan(4 * impactsPerStep);
  });
});
