/**
 * Simulation benchmark: `npm run bench:sim`. For 1k, 10k and 100k active drops with merging and
 * wind on, prints one JSON line per case: drops on the glass, how many of them moved, wall ms per
 * step (median of many steps), ns per drop, and bytes allocated per step (median and minimum of
 * five runs of heap growth after a forced GC).
 */
import { createSimulation, type Simulation } from '../../src/sim';

const gc = (globalThis as { gc?: () => void }).gc;
if (!gc) console.error('run with node --expose-gc for the allocation figure');

let seed = 12345;
const rand = (): number => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 4294967296);

/**
 * Fills the glass with `target` hemispheres of 0.3–0.9 mm radius on a jittered grid, none touching
 * another (radius capped at 0.4 × the grid pitch, centres jittered by ±0.1 pitch).
 */
function fill(sim: Simulation, target: number, minRadius = 3e-4, maxRadius = 9e-4): void {
  const w = sim.glass.width;
  const h = sim.glass.height;
  const cols = Math.ceil(Math.sqrt((target * w) / h));
  const rows = Math.ceil(target / cols);
  const pitch = Math.min(w / cols, h / rows);
  for (let k = 0; k < target; k++) {
    const radius = Math.min(0.4 * pitch, minRadius + (maxRadius - minRadius) * rand());
    const u = -0.5 * w + ((k % cols) + 0.5) * (w / cols) + (rand() - 0.5) * 0.2 * pitch;
    const v = (Math.floor(k / cols) + 0.5) * (h / rows) + (rand() - 0.5) * 0.2 * pitch;
    sim.addDrop({ u, v, volume: (2 / 3) * Math.PI * radius ** 3 });
  }
}

/**
 * `typical`: 50 km/h head wind, 10 km/h crosswind and 10 mm/h rain over drops of 0.3–0.9 mm:
 * hysteresis holds most of them, rain impacts merge into them and the grown drops start to move.
 * `allMoving` (the worst case): every drop the same size (0.8 mm) in a 110 km/h wind, all of them
 * climbing; the glass clears as they leave, so the count is a mean over the timed steps.
 */
function bench(target: number, scenario: 'typical' | 'allMoving'): void {
  const typical = scenario === 'typical';
  const sim = createSimulation(
    { carSpeed: typical ? 50 : 110, crosswind: typical ? 10 : 0, rainRate: typical ? 10 : 0, seed: 1, glassHeight: typical ? 0.5 : 2, glassWidth: typical ? 1 : 0.25 },
    { capacity: Math.ceil(target * 1.2), onWarning: () => {} },
  );
  if (typical) fill(sim, target);
  else fill(sim, target, 8e-4, 8e-4);
  for (let k = 0; k < 20; k++) sim.step();
  const samples = typical ? (target >= 100_000 ? 200 : 600) : 60;
  const times = new Float64Array(samples);
  let drops = 0;
  let moving = 0;
  for (let k = 0; k < samples; k++) {
    const t0 = performance.now();
    sim.step();
    times[k] = performance.now() - t0;
    drops += sim.pool.count;
    for (let i = 0; i < sim.pool.count; i++) moving += sim.pool.pinned[i] === 0 ? 1 : 0;
  }
  // allocation: heap growth over runs of steps after a forced GC; the median of 5 runs (a run
  // that happens to include optimising-compiler work or a deoptimisation shows up as an outlier)
  const allocSteps = typical ? (target >= 100_000 ? 100 : 1000) : 10;
  const perStep: number[] = [];
  for (let rep = 0; rep < 5; rep++) {
    gc?.();
    const heap0 = process.memoryUsage().heapUsed;
    for (let k = 0; k < allocSteps; k++) sim.step();
    perStep.push((process.memoryUsage().heapUsed - heap0) / allocSteps);
  }
  perStep.sort((a, b) => a - b);
  const sorted = Array.from(times).sort((a, b) => a - b);
  const median = sorted[Math.floor(samples / 2)];
  const meanDrops = drops / samples;
  console.log(
    JSON.stringify({
      case: `${target / 1000}k ${scenario}`,
      drops: Math.round(meanDrops),
      movingDrops: Math.round(moving / samples),
      msPerStep: +median.toFixed(3),
      p90msPerStep: +sorted[Math.floor(samples * 0.9)].toFixed(3),
      nsPerDrop: +((median * 1e6) / meanDrops).toFixed(1),
      bytesPerStep: +Math.max(0, perStep[2]).toFixed(1),
      bytesPerStepMin: +Math.max(0, perStep[0]).toFixed(1),
      mergesPerStep: +(sim.budget.mergedCount / (sim.steps)).toFixed(2),
    }),
  );
}

for (const n of [1_000, 10_000, 100_000]) bench(n, 'typical');
for (const n of [1_000, 10_000, 100_000]) bench(n, 'allMoving');
