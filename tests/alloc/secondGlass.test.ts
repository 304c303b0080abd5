/**
 * V8-tier check (npm run test:alloc): a simulation built after another one has run hot steps as
 * well as the first, its loops still optimised (src/sim/prime.ts says why Node 20 needs priming).
 */
import { describe, expect, it } from 'vitest';
import { createSimulation, type Simulation } from '../../src/sim';
import { allocatedBytes } from '../bench/isolate';

/** The benchmark's worst case (bench-sim.ts allMoving): 10k drops of 0.8 mm radius climbing in a 110 km/h wind. */
function allMoving(): Simulation {
  const sim = createSimulation({ carSpeed: 110, crosswind: 0, rainRate: 0, seed: 1, glassHeight: 2, glassWidth: 0.25 }, { capacity: 12_000, onWarning: () => {} });
  const target = 10_000;
  const w = sim.glass.width;
  const h = sim.glass.height;
  const cols = Math.ceil(Math.sqrt((target * w) / h));
  const rows = Math.ceil(target / cols);
  const pitch = Math.min(w / cols, h / rows);
  const radius = Math.min(0.4 * pitch, 8e-4);
  for (let k = 0; k < target; k++) {
    const u = -0.5 * w + ((k % cols) + 0.5) * (w / cols) + ((k * 0.618) % 1 - 0.5) * 0.2 * pitch;
    const v = (Math.floor(k / cols) + 0.5) * (h / rows);
    sim.addDrop({ u, v, volume: (2 / 3) * Math.PI * radius ** 3 });
  }
  return sim;
}

describe('a second glass in the same process', () => {
  it('steps 10k moving drops without allocating, like the first', { timeout: 60_000 }, async () => {
    const first = allMoving();
    for (let k = 0; k < 150; k++) first.step(); // hot: the step's loops are optimised now
    // the least over up to eight runs: one from before the background compiler has finished does not count
    const firstBytes = (await allocatedBytes(first, 10, 8)) / 10;
    const second = allMoving();
    for (let k = 0; k < 150; k++) second.step();
    const secondBytes = (await allocatedBytes(second, 10, 8)) / 10;
    // a glass whose loops fell back to unoptimised code boxes a number per moving drop: ≥ 16 B × 9k
    expect(firstBytes).toBeLessThan(8192);
    expect(secondBytes).toBeLessThan(8192);
  });
});
