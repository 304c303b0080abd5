/**
 * A simulation built after another one has run hot steps as well as the first: no allocation per
 * step, its loops still optimised. In Node 20 (V8 11.3) the second glass of a process used to lose
 * its optimised step for good and allocate 150–290 kB per step with 10k moving drops (the
 * objects' hidden classes changed under the first glass's optimised code; simulation.ts
 * primeShapes). Allocation is read as the growth of the young generation over a run of steps in
 * which no garbage collection ran, so the measurement itself changes nothing the compiler sees.
 * (A glass of the paper's model built after a hot one with every mechanism on still loses its
 * optimised step now and then under load, about one run in eight: not covered here.)
 */
import v8 from 'node:v8';
import { PerformanceObserver, performance } from 'node:perf_hooks';
import { afterAll, describe, expect, it } from 'vitest';
import { createSimulation, type SimParams, type Simulation } from '../../src/sim';

/** The benchmark's worst case (bench-sim.ts allMoving): 10k drops of 0.8 mm radius climbing in a 110 km/h wind. */
function allMoving(extra: Partial<SimParams> = {}): Simulation {
  const sim = createSimulation({ carSpeed: 110, crosswind: 0, rainRate: 0, seed: 1, glassHeight: 2, glassWidth: 0.25, ...extra }, { capacity: 12_000, onWarning: () => {} });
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

const collections: { start: number; end: number }[] = [];
const observer = new PerformanceObserver((list) => {
  for (const e of list.getEntries()) collections.push({ start: e.startTime, end: e.startTime + e.duration });
});
observer.observe({ entryTypes: ['gc'] });
afterAll(() => observer.disconnect());

function youngBytes(): number {
  let used = 0;
  for (const space of v8.getHeapSpaceStatistics()) if (space.space_name === 'new_space' || space.space_name === 'new_large_object_space') used += space.space_used_size;
  return used;
}

/**
 * Bytes allocated per step: the least over up to eight runs of `steps` steps in which no collection
 * ran (the optimising compiler works in the background, later under load: a run can precede it).
 */
async function bytesPerStep(sim: Simulation, steps: number): Promise<number> {
  let least = Infinity;
  for (let attempt = 0; attempt < 8 && least > 0; attempt++) {
    const t0 = performance.now();
    const idle = youngBytes();
    const before = youngBytes(); // reading the statistics allocates too: idle → before is that
    for (let k = 0; k < steps; k++) sim.step();
    const after = youngBytes();
    const t1 = performance.now();
    await new Promise((resolve) => setTimeout(resolve, 20)); // the observer reports collections asynchronously
    if (!collections.some((c) => c.end >= t0 && c.start <= t1)) least = Math.min(least, Math.max(0, after - before - (before - idle)) / steps);
  }
  if (least === Infinity) throw new Error('a garbage collection ran during every measured run');
  return least;
}

describe('a second glass in the same process', () => {
  it('steps 10k moving drops without allocating, like the first', { timeout: 60_000 }, async () => {
    const first = allMoving();
    for (let k = 0; k < 150; k++) first.step(); // hot: the step's loops are optimised now
    const firstBytes = await bytesPerStep(first, 10);
    const second = allMoving();
    for (let k = 0; k < 150; k++) second.step();
    const secondBytes = await bytesPerStep(second, 10);
    // a glass whose loops fell back to unoptimised code boxes a number per moving drop: ≥ 16 B × 9k
    expect(firstBytes).toBeLessThan(8192);
    expect(secondBytes).toBeLessThan(8192);
  });
});
