// The split view's untreated twin is made when first asked for (issue 27, item 13): a windshield
// that is never split does not pay for a second pool of drops, and a twin made late holds what a
// twin mirrored from the start would.
import { describe, expect, it } from 'vitest';
import { SplitTwin } from '../../src/widget/twin';
import { glassParams } from '../../src/widget/glassPresets';
import { createSimulation } from '../../src/sim';

const quiet = (): void => {};

describe('SplitTwin', () => {
  it('a glass never split makes no twin, whatever is set, stepped or reset', () => {
    const glasses = new SplitTwin(1024, quiet, false);
    glasses.set('rainRate', 30);
    glasses.setParams({ crosswind: 10, carSpeed: 80 });
    glasses.update(1 / 30);
    glasses.step(3);
    glasses.reset();
    expect(glasses.twinIfMade).toBeNull();
  });

  it('a twin made late has the shared parameters set before, and untreated glass', () => {
    const glasses = new SplitTwin(1024, quiet, false);
    glasses.set('rainRate', 30);
    glasses.setParams({ crosswind: 10, carSpeed: 80, advancingAngle: 115, recedingAngle: 95 });
    // what a twin mirrored from the start would hold
    const eager = createSimulation({}, { capacity: 1024, onWarning: quiet });
    eager.setParams(glassParams('untreated'));
    eager.set('rainRate', 30);
    eager.setParams({ crosswind: 10, carSpeed: 80 });
    const twin = glasses.twin;
    expect(twin.params).toEqual(eager.params);
    expect(twin.params.advancingAngle).not.toBe(glasses.sim.params.advancingAngle);
    expect(glasses.twinIfMade).toBe(twin);
    // from now on it follows every shared set()
    glasses.set('crosswind', -5);
    expect(twin.params.crosswind).toBe(-5);
  });

  it('split, both glasses step under the same rain; unsplit, the twin waits', () => {
    const glasses = new SplitTwin(4096, quiet, false);
    glasses.setParams({ rainRate: 50 });
    glasses.setSplit(true);
    const twin = glasses.twin;
    for (let i = 0; i < 3; i++) glasses.update(0.1); // frame deltas are clamped at 0.1 s
    expect(twin.time).toBeCloseTo(glasses.sim.time, 12);
    expect(twin.time).toBeGreaterThan(0.29);
    expect(twin.budget.rainedCount).toBeGreaterThan(0);
    glasses.setSplit(false);
    const before = twin.time;
    glasses.update(0.1);
    expect(twin.time).toBe(before);
  });
});
