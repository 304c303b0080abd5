/**
 * A pool that fills up long after the step was optimised. The rain's deposit() and the pearls'
 * shedPearls() each had a branch for a full pool that ran for the first time then; V8 threw the
 * optimised code away there, and deposit(), called once a step, could stay in the baseline tier
 * for about 1,500 steps, boxing every float of every impact (301–1,385 B per step on this glass in
 * 5 of 6 processes). Both count a full pool without a branch of their own now: 0–1 B per step in
 * 8 processes alone or beside two busy ones, but 129–1,480 B in 3 of 10 beside five busy
 * processes and 129 and 481 B in two CI runs (deposit() still optimised where it was checked), a
 * state not traced down; so that figure is not asserted here. What is asserted is that a full pool turns impacts and
 * pearls away with the water counted.
 */
import { describe, expect, it } from 'vitest';
import { createSimulation, REAL_GLASS } from '../../src/sim';
import { fillGlass, seededRandom } from '../bench/isolate';

describe('a pool that fills up late', () => {
  it('counts the impacts it turns away and keeps the water budget (highway, every mechanism on)', { timeout: 60_000 }, () => {
    const sim = createSimulation({ seed: 1, carSpeed: 120, crosswind: 10, rainRate: 20, ...REAL_GLASS }, { capacity: 6000, onWarning: () => {} });
    fillGlass(sim, 4000, seededRandom(7));
    for (let k = 0; k < 600; k++) sim.step();
    const b = sim.budget;
    expect(b.overflowCount).toBe(0);
    // the pool filled at once, with specks at rest along the base
    for (let n = 0; sim.pool.count < sim.pool.capacity; n++) sim.addDrop({ u: -0.5 * sim.glass.width + 0.001 + (n % 500) * 0.002, v: 0.002 + Math.floor(n / 500) * 0.002, volume: 1e-12 });
    const pearls = b.pearlCount;
    for (let k = 0; k < 200; k++) {
      sim.step();
      expect(sim.pool.count).toBeLessThanOrEqual(sim.pool.capacity);
    }
    expect(b.overflowCount).toBeGreaterThan(50); // impacts found it full
    expect(b.overflowVolume).toBeGreaterThan(0);
    expect(b.pearlCount - pearls).toBeGreaterThan(0); // pearls were still shed, into the room merges made
    const inflow = b.addedVolume + b.rainedVolume;
    expect(Math.abs(inflow - (b.onGlassVolume + b.removedVolume)) / inflow).toBeLessThan(1e-9);
  });
});
