/**
 * Removing drops: the clean-up stage moves the last live drop into a removed drop's slot, every
 * per-drop array of the pool with it.
 */
import { describe, expect, it } from 'vitest';
import { createSimulation, defaultParams } from '../../src/sim';
import { emptyBudget } from '../../src/sim/budget';
import { CullStage } from '../../src/sim/stages/cull';
import { StepFrame } from '../../src/sim/state/frame';

describe('the clean-up pass', () => {
  it('moves every per-drop array of the pool with the last live drop into a departed drop\'s slot', () => {
    const sim = createSimulation({ carSpeed: 0, rainRate: 0, seed: 2 }, { capacity: 8, onWarning: () => {} });
    const budget = emptyBudget();
    const cull = new CullStage(sim.pool, new StepFrame(sim.pool.capacity), sim.glass, budget, () => {});
    cull.configure(defaultParams(), 1);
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
    cull.run();
    expect(pool.count).toBe(2);
    expect(budget.removedCount).toBe(1);
    for (const [name, array] of arrays) {
      if (name === 'settled') continue;
      // the source slot keeps what the pass left in it (speed and stretch are recomputed there)
      expect({ name, value: array[0] }).toEqual({ name, value: array[last] });
      expect({ name, moved: array[0] !== 0 }).toEqual({ name, moved: true });
    }
    expect(pool.id[0]).toBe(777);
  });
});
