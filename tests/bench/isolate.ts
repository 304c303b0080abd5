/**
 * What the simulation benchmarks share: each case in a Node process of its own, the timing of a run
 * of steps, and allocation read from V8's young generation.
 *
 * In one shared process the optimising compiler's code for a case is shaped by the cases before
 * it, and V8's sampling heap profiler throws optimised code away when it starts (in Node 20 the
 * step's loops may then stay unoptimised for good): its bytes measured the profiler, not the step.
 * The young generation's growth over steps in which no collection ran changes nothing the
 * compiler sees; the children get 64 MB semi-spaces so that a run of steps fits.
 */
import { spawnSync } from 'node:child_process';
import { PerformanceObserver } from 'node:perf_hooks';
import v8 from 'node:v8';
import type { Simulation } from '../../src/sim';

/** The case a child process runs (BENCH_ONE), or undefined in the parent. */
export const ONE_CASE = process.env.BENCH_ONE;

/**
 * In the parent: runs `file` once per case, each in a child process; false if one failed. With
 * `results`, each child's JSON lines (its stdout, echoed as it ends) are also parsed into it.
 */
export function runEachInOwnProcess(file: string, names: string[], results?: Record<string, unknown>[]): boolean {
  let ok = true;
  for (const name of names) {
    const child = spawnSync(process.execPath, [...process.execArgv, '--max-semi-space-size=64', '--min-semi-space-size=64', file], {
      env: { ...process.env, BENCH_ONE: name },
      stdio: results ? ['inherit', 'pipe', 'inherit'] : 'inherit',
      maxBuffer: 64 * 1024 * 1024,
    });
    if (results && child.stdout) {
      const out = child.stdout.toString();
      process.stdout.write(out);
      for (const line of out.split('\n')) {
        if (!line.startsWith('{')) continue;
        try {
          results.push(JSON.parse(line) as Record<string, unknown>);
        } catch {
          // not a result line
        }
      }
    }
    if (child.status !== 0) {
      console.error(`bench: the case "${name}" failed (exit ${child.status ?? child.signal})`);
      ok = false;
    }
  }
  return ok;
}

/** Median and 90th percentile of the wall time of `samples` steps, ms, and the mean number of drops and of moving drops. */
export function timeSteps(sim: { step(): void; pool: { count: number; pinned: Uint8Array } }, samples: number): { median: number; p90: number; meanDrops: number; meanMoving: number } {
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
  times.sort();
  return { median: times[Math.floor(samples / 2)], p90: times[Math.floor(samples * 0.9)], meanDrops: drops / samples, meanMoving: moving / samples };
}

const collections: { start: number; end: number }[] = [];
let observing = false;

function youngBytes(): number {
  let used = 0;
  for (const space of v8.getHeapSpaceStatistics()) if (space.space_name === 'new_space' || space.space_name === 'new_large_object_space') used += space.space_used_size;
  return used;
}

/**
 * Bytes the young generation grew by over `steps` steps: the least over `runs` runs in which no
 * collection ran (four more tries for runs a collection spoiled). More than one run leaves out a
 * run from before the optimising compiler, which works in the background, had finished.
 */
export async function allocatedBytes(sim: { step(): void }, steps: number, runs = 1): Promise<number> {
  if (!observing) {
    observing = true;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) collections.push({ start: e.startTime, end: e.startTime + e.duration });
    }).observe({ entryTypes: ['gc'] });
  }
  let least = Infinity;
  let clean = 0;
  for (let attempt = 0; attempt < runs + 4 && clean < runs && least > 0; attempt++) {
    const t0 = performance.now();
    const idle = youngBytes();
    const before = youngBytes(); // reading the statistics allocates too: idle → before is that
    for (let k = 0; k < steps; k++) sim.step();
    const after = youngBytes();
    const t1 = performance.now();
    await new Promise((resolve) => setTimeout(resolve, 20)); // collections are reported asynchronously
    if (collections.some((c) => c.end >= t0 && c.start <= t1)) continue;
    clean++;
    least = Math.min(least, Math.max(0, after - before - (before - idle)));
  }
  if (clean === 0) throw new Error('a garbage collection ran during every allocation run');
  return least;
}

/**
 * allocatedBytes() per step as a benchmark line's fields: `bytesPerStep`, or null and the reason
 * when a collection spoiled every run (the case's other figures are still printed).
 */
export async function allocationFields(sim: { step(): void }, steps: number, runs: number): Promise<{ bytesPerStep: number | null; allocationNote?: string }> {
  try {
    return { bytesPerStep: +((await allocatedBytes(sim, steps, runs)) / steps).toFixed(1) };
  } catch (error) {
    const reason = error instanceof Error ? error.message : String(error);
    return { bytesPerStep: null, allocationNote: `${reason}: more than the 64 MB semi-space over ${steps} steps (${Math.round(2 ** 26 / steps)} B per step) or a full collection` };
  }
}

/** A linear congruential generator of uniforms in [0, 1) from `seed`: the benchmarks' fills, the same in every process. */
export function seededRandom(seed: number): () => number {
  let state = seed;
  return () => ((state = (Math.imul(state, 1103515245) + 12345) >>> 0) / 4294967296);
}

/**
 * Fills the glass with `target` hemispheres of 0.3–0.9 mm radius on a jittered grid, none touching
 * another (radius capped at 0.4 × the grid pitch, centres jittered by ±0.1 pitch), drawing from `rand`.
 */
export function fillGlass(sim: Simulation, target: number, rand: () => number, minRadius = 3e-4, maxRadius = 9e-4): void {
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
