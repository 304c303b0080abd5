/**
 * The rain stage allocates nothing per step once V8 has optimised it. It used to box a float for
 * every impact it drew: deposit() read the mist diameter from the parameters object, which many
 * hidden classes pass through, so the load was a generic one that returns a new heap number
 * (about 1 kB per step at 10 mm/h over 10k drops, 2.5 kB at 30 mm/h). The step reads its
 * parameters from typed slots now. Allocation is the young generation's growth over runs of steps
 * with no collection in them (tests/bench/isolate.ts), after enough steps that V8 has optimised
 * the code that runs once a step (about 1,500 in Node 20; before that its baseline code boxes).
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
