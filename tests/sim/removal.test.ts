/**
 * Removing drops: the clean-up pass (Simulation.cull) moves the last live drop into a removed
 * drop's slot, every per-drop array of the pool with it, and on a glass at rest, where a drop goes
 * a few times a step, the removal allocates nothing. It used to be a call per drop,
 * DropPool.swapRemove(), made so seldom there that V8 neither inlined it nor optimised it for
 * about 8,000 steps, and its baseline code boxed each of the 15 floats it copied: 28.8 B per step
 * parked in drizzle on untreated glass with every mechanism on (bench:mechanisms), 9 B on coated.
 */
import { describe, expect, it } from 'vitest';
import { createSimulation, REAL_GLASS } from '../../src/sim';
import { allocatedBytes, fillGlass, seededRandom } from '../bench/isolate';

describe('the clean-up pass', () => {
  it('moves every per-drop array of the pool with the last live drop into a departed drop\'s slot', () => {
    const sim = createSimulation({ carSpeed: 0, rainRate: 0, seed: 2 }, { capacity: 8, onWarning: () => {} });
    for (let k = 0; k < 3; k++) sim.addDrop({ u: 0.01 * k, v: 0.1, volume: 1e-9 });
    const pool = sim.pool;
    const last = 2;
    // every typed array of the pool with one element per drop, found rather than listed
    const arrays = Object.entries(pool).filter((e): e is [string, Float64Array | Float32Array | Uint32Array | Uint8Array] => ArrayBuffer.isView(e[1]) && (e[1] as Uint8Array).length === pool.capacity);
    expect(arrays.length).toBeGreaterThanOrEqual(22);
    arrays.forEach(([name, array], k) => {
      array[0] = 0;
      if (name === 'pinned' || name === 'wiped' || name === 'shape') array[last] = 1;
      else if (name === 'settled') array[last] = 0; // visited as moving: its render fields are recomputed
      else if (name === 'id') array[last] = 777;
      else array[last] = 1e-4 * (k + 1); // on the glass, each array its own value
    });
    pool.posV[0] = -1; // below the glass: it departs
    (sim as unknown as { cull(): void }).cull();
    expect(pool.count).toBe(2);
    expect(sim.budget.removedCount).toBe(1);
    for (const [name, array] of arrays) {
      if (name === 'settled') continue;
      // the source slot keeps what the pass left in it (speed and stretch are recomputed there)
      expect({ name, value: array[0] }).toEqual({ name, value: array[last] });
      expect({ name, moved: array[0] !== 0 }).toEqual({ name, moved: true });
    }
    expect(pool.id[0]).toBe(777);
  });
});

describe('removals on a glass at rest', () => {
  it('allocate nothing per step (parked in drizzle, untreated glass, every mechanism on)', { timeout: 120_000 }, async () => {
    const sim = createSimulation(
      { seed: 1, advancingAngle: 40, recedingAngle: 8, dropShape: 'cap', carSpeed: 0, rainRate: 2, ...REAL_GLASS },
      { capacity: 12000, onWarning: () => {} },
    );
    fillGlass(sim, 10_000, seededRandom(12345));
    for (let k = 0; k < 2000; k++) sim.step();
    const before = sim.budget.mergedCount;
    for (let k = 0; k < 400; k++) sim.step();
    const mergesPerStep = (sim.budget.mergedCount - before) / 400;
    const steps = 500;
    const perStep = (await allocatedBytes(sim, steps, 3)) / steps;
    // a merge (a removal) every few steps, each of which boxed 15 floats (240 B) when it was a call
    expect(mergesPerStep).toBeGreaterThan(0.05);
    expect(perStep).toBeLessThan(4);
  });
});
