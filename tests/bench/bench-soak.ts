/**
 * Soak benchmark: `npm run bench:soak [-- --minutes 60 --rain 100 --speed 100 --wiper low --hz 60 --mechanisms]`.
 * Simulates an hour (by default) of heavy rain on the default glass with the wiper running, at 60
 * fixed steps a second by default (a game's step, coarser than the default 240: the harsher test
 * of stability, and an hour in a few minutes; `--hz 240` for the default step), and
 * prints one JSON line per five simulated minutes: the most drops on the glass (the pool bound is
 * the capacity), the worst relative water-budget error seen, the count of non-finite drop values,
 * wall ms per step (mean and 99th percentile), the heap in use and a digest of the whole state
 * (tests/sim/stateDigest.ts); then whether a second simulation replaying the first window reaches
 * the same digest. `--mechanisms` turns every mechanism beyond the paper on (REAL_GLASS). Then one line for the hostile
 * link of the work budget (5 × 5 m vertical glass, 400 km/h, 500 mm/h, 1/30 s steps, 1 s frames):
 * steps and wall ms per update(). Checks run every simulated second. Takes a few minutes.
 * `--markdown`: then also both as markdown tables (markdown.ts), for docs/performance.md.
 */
import { createSimulation, REAL_GLASS, type SimParams } from '../../src/sim';
import { stateDigest } from '../sim/stateDigest';
import { grouped, MARKDOWN, markdownTable, printMarkdown } from './markdown';

const argv = process.argv.slice(2);
const option = (name: string, fallback: string): string => {
  const i = argv.indexOf(`--${name}`);
  return i >= 0 && argv[i + 1] ? argv[i + 1] : fallback;
};
const minutes = Number(option('minutes', '60'));
const mechanisms = argv.includes('--mechanisms');
const params: Partial<SimParams> = {
  ...(mechanisms ? REAL_GLASS : {}),
  rainRate: Number(option('rain', '100')),
  carSpeed: Number(option('speed', '100')),
  crosswind: 10,
  wiperMode: option('wiper', 'low') as SimParams['wiperMode'],
  seed: 7,
  timeStep: 1 / Number(option('hz', '60')),
};
const warnings: string[] = [];
const sim = createSimulation(params, { onWarning: (m) => warnings.push(m) });
const stepsPerSecond = Math.round(1 / sim.params.timeStep);
const window = 300; // simulated seconds per line
const stepTimes = new Float64Array(window * stepsPerSecond);

let worstError = 0;
let nonFinite = 0;
const started = performance.now();
const windows: Record<string, number>[] = [];
for (let w = 0; w < (minutes * 60) / window; w++) {
  let maxDrops = 0;
  let k = 0;
  for (let second = 0; second < window; second++) {
    for (let s = 0; s < stepsPerSecond; s++) {
      const t0 = performance.now();
      sim.step();
      stepTimes[k++] = performance.now() - t0;
    }
    const p = sim.pool;
    if (p.count > maxDrops) maxDrops = p.count;
    for (let i = 0; i < p.count; i++) {
      if (!Number.isFinite(p.posU[i] + p.posV[i] + p.velU[i] + p.velV[i] + p.volume[i] + p.radius[i] + p.stretch[i])) nonFinite++;
    }
    const b = sim.budget;
    const inflow = b.addedVolume + b.rainedVolume;
    if (inflow > 0) worstError = Math.max(worstError, Math.abs(inflow - (b.onGlassVolume + b.removedVolume)) / inflow);
  }
  const sorted = Array.from(stepTimes.subarray(0, k)).sort((a, b) => a - b);
  const mean = sorted.reduce((s, x) => s + x, 0) / k;
  const line = {
    simulatedMinutes: ((w + 1) * window) / 60,
    maxDrops,
    capacity: sim.pool.capacity,
    worstBudgetError: +worstError.toExponential(2),
    nonFiniteValues: nonFinite,
    msPerStep: +mean.toFixed(4),
    p99msPerStep: +sorted[Math.floor(k * 0.99)].toFixed(4),
    heapMB: +(process.memoryUsage().heapUsed / 2 ** 20).toFixed(1),
    wallSeconds: +((performance.now() - started) / 1000).toFixed(1),
    digest: stateDigest(sim),
  };
  windows.push(line as unknown as Record<string, number>);
  console.log(JSON.stringify(line));
}
console.log(JSON.stringify({ warnings: warnings.length, first: warnings.slice(0, 3) }));

// determinism: a second simulation of the same parameters, stepped through the first window,
// must reach the first line's state bit for bit
const replay = createSimulation(params, { onWarning: () => {} });
for (let k = window * stepsPerSecond; k > 0; k--) replay.step();
const deterministic = windows.length > 0 && stateDigest(replay) === (windows[0] as unknown as { digest: string }).digest;
console.log(JSON.stringify({ deterministic, replayedSeconds: window }));

// the work budget against the link that froze the tab (each step had ~570,000 impacts)
const hostile = createSimulation(
  { glassWidth: 5, glassHeight: 5, tilt: 90, carSpeed: 400, rainRate: 500, timeStep: 1 / 30, maxFrameDelta: 1, seed: 2 },
  { onWarning: () => {} },
);
const frames: number[] = [];
let steps = 0;
for (let f = 0; f < 20; f++) {
  const t0 = performance.now();
  steps += hostile.update(1);
  frames.push(performance.now() - t0);
}
frames.sort((a, b) => a - b);
const hostileLine = {
  case: 'hostile link, 20 frames of 1 s',
  stepsPerFrame: steps / 20,
  medianMsPerUpdate: +frames[10].toFixed(1),
  maxMsPerUpdate: +frames[19].toFixed(1),
  droppedSeconds: +hostile.droppedSeconds.toFixed(2),
  lumpedImpacts: hostile.budget.lumpedCount,
};
console.log(JSON.stringify(hostileLine));

if (MARKDOWN) {
  const soak = markdownTable<Record<string, number>>(
    [
      { title: 'simulated minutes', cell: (r) => r.simulatedMinutes },
      { title: 'most drops (capacity)', cell: (r) => `${grouped(r.maxDrops)} (${grouped(r.capacity)})` },
      { title: 'worst budget error', cell: (r) => r.worstBudgetError },
      { title: 'non-finite values', cell: (r) => r.nonFiniteValues },
      { title: 'ms per step (mean)', cell: (r) => r.msPerStep },
      { title: 'p99', cell: (r) => r.p99msPerStep },
      { title: 'heap MB', cell: (r) => r.heapMB },
      { title: 'state digest', cell: (r) => (r as unknown as { digest: string }).digest },
    ],
    windows,
  );
  const link = markdownTable<typeof hostileLine>(
    [
      { title: 'hostile link', cell: (r) => r.case },
      { title: 'steps per frame', cell: (r) => r.stepsPerFrame },
      { title: 'ms per update (median)', cell: (r) => r.medianMsPerUpdate },
      { title: 'max', cell: (r) => r.maxMsPerUpdate },
      { title: 'seconds dropped', cell: (r) => r.droppedSeconds },
      { title: 'impacts folded', cell: (r) => grouped(r.lumpedImpacts) },
    ],
    [hostileLine],
  );
  const setup = `${params.rainRate} mm/h, ${params.carSpeed} km/h, wiper ${params.wiperMode}, ${stepsPerSecond} steps/s${mechanisms ? ', every mechanism on (REAL_GLASS)' : ''}, ${warnings.length} warnings, replay of the first ${window} s ${deterministic ? 'identical' : 'DIFFERENT'}`;
  printMarkdown(`${soak}\n\n${link}`, `npm run bench:soak -- ${argv.join(' ')}`.trim(), setup);
}
