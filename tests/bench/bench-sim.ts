/**
 * Simulation benchmark: `npm run bench:sim`. For 1k, 10k and 100k active drops with merging and
 * wind on, and for three driving regimes grown from a dry glass (parked in drizzle, city,
 * highway), prints one JSON line per case: drops on the glass, how many of them moved, wall ms per
 * step (median of many steps), ns per drop, and bytes allocated per step (isolate.ts: the young
 * generation's growth). BENCH_ALLOC_SITES=1 also prints where the simulation allocated, from V8's
 * sampling heap profiler (which throws the optimised code away, so its bytes are not the figure).
 * BENCH_TYPICAL_ONLY=1: the typical cases only; BENCH_REGIMES_ONLY=1: the regimes only;
 * BENCH_CASE=text: only the cases whose name contains it (e.g. BENCH_CASE='10k allMoving').
 * `--markdown` (`npm run bench:sim -- --markdown`): then also the results as a markdown table, with
 * the date, commit, CPU and Node version (markdown.ts), for docs/performance.md.
 *
 * Each case runs in a process of its own (isolate.ts), as an application runs its one scene: in
 * one shared process 10k all moving measured 2.05 ms per step after the other cases, 1.14 ms on
 * its own.
 */
import { Session } from 'node:inspector';
import { fileURLToPath } from 'node:url';
import { createSimulation, REAL_GLASS } from '../../src/sim';
import { allocationFields, fillGlass, ONE_CASE, runEachInOwnProcess, seededRandom, timeSteps } from './isolate';
import { fixed, grouped, MARKDOWN, markdownTable, printMarkdown } from './markdown';

const rand = seededRandom(12345);

/**
 * `typical`: 50 km/h head wind, 10 km/h crosswind and 10 mm/h rain over drops of 0.3–0.9 mm:
 * hysteresis holds most of them, rain impacts merge into them and the grown drops start to move.
 * `allMoving` (the worst case): every drop the same size (0.8 mm) in a 110 km/h wind, all of them
 * climbing; the glass clears as they leave, so the count is a mean over the timed steps.
 */
interface SamplingNode {
  callFrame: { url: string };
  selfSize: number;
  children: SamplingNode[];
}

/** With BENCH_ALLOC_SITES=1: where the simulation allocated (innermost three frames). */
function printSites(node: SamplingNode & { callFrame: { functionName: string; lineNumber: number } }, stack: string[]): void {
  const name = `${node.callFrame.functionName}@${node.callFrame.url.split('/').pop()}`;
  const here = [...stack, name];
  if (node.selfSize > 0 && here.some((f) => /@(simulation|integrate|merge|pearls|rain|cull|wiper|pool|grid|shape)\.ts/.test(f))) console.error(node.selfSize, here.slice(-3).join(' < '));
  for (const child of node.children) printSites(child as never, here);
}

const session = new Session();
session.connect();
function post(method: string, params: object = {}): Promise<any> {
  return new Promise((resolve, reject) => session.post(method, params, (error, result) => (error ? reject(error) : resolve(result))));
}
await post('HeapProfiler.enable');

/**
 * The regimes, each grown from a dry glass for `grow` simulated seconds (so the drop population is
 * the one the scene makes, not a fill): parked in drizzle (no wind, 2 mm/h, wiper off: drops pile
 * up and few move), city (50 km/h, 10 mm/h, a 10 km/h crosswind, intermittent wiper), highway (110
 * km/h, 30 mm/h, 20 km/h crosswind, low wiper: most drops climb and the blade sweeps), and the
 * highway with every mechanism beyond the paper on (REAL_GLASS). `npm run bench:mechanisms` runs
 * each mechanism's regimes over a 10k fill, on coated and on untreated glass.
 */
/** Untreated glass (the `untreated` glass preset, as a cap): wet trails and pearling both act there. */
const UNTREATED = { advancingAngle: 40, recedingAngle: 8, dropShape: 'cap' } as const;
const REGIMES: Record<string, { params: Parameters<typeof createSimulation>[0]; grow: number }> = {
  'parked drizzle': { params: { carSpeed: 0, rainRate: 2, wiperMode: 'off', seed: 3 }, grow: 300 },
  city: { params: { carSpeed: 50, crosswind: 10, rainRate: 10, wiperMode: 'intermittent', seed: 3 }, grow: 60 },
  highway: { params: { carSpeed: 110, crosswind: 20, rainRate: 30, wiperMode: 'low', seed: 3 }, grow: 60 },
  'highway, real glass': { params: { carSpeed: 110, crosswind: 20, rainRate: 30, wiperMode: 'low', seed: 3, ...REAL_GLASS }, grow: 60 },
  'city, untreated real glass': { params: { carSpeed: 50, crosswind: 10, rainRate: 10, wiperMode: 'intermittent', seed: 3, ...REAL_GLASS, ...UNTREATED }, grow: 60 },
  'highway, untreated real glass': { params: { carSpeed: 110, crosswind: 20, rainRate: 30, wiperMode: 'low', seed: 3, ...REAL_GLASS, ...UNTREATED }, grow: 60 },
};

async function bench(target: number, scenario: 'typical' | 'allMoving' | keyof typeof REGIMES): Promise<void> {
  const typical = scenario === 'typical';
  const regime = REGIMES[scenario];
  const sim = regime
    ? createSimulation(regime.params, { onWarning: () => {} })
    : createSimulation(
        { carSpeed: typical ? 50 : 110, crosswind: typical ? 10 : 0, rainRate: typical ? 10 : 0, seed: 1, glassHeight: typical ? 0.5 : 2, glassWidth: typical ? 1 : 0.25 },
        { capacity: Math.ceil(target * 1.2), onWarning: () => {} },
      );
  if (regime) for (let k = 0, n = Math.round(regime.grow / sim.params.timeStep); k < n; k++) sim.step();
  else if (typical) fillGlass(sim, target, rand);
  else fillGlass(sim, target, rand, 8e-4, 8e-4);
  for (let k = 0; k < 20; k++) sim.step();
  const { median, p90, meanDrops, meanMoving } = timeSteps(sim, regime ? 600 : typical ? (target >= 100_000 ? 200 : 600) : 60);
  // allocation: the compiler's deoptimise/re-optimise rounds first, then a run of steps with no
  // collection in it. The code that runs once a step (the step itself, the rain's count, the
  // wiper) stays in V8's baseline tier, which boxes every float, until about 1,400 steps in
  // Node 20 (about 600 B per step until then): each case steps past that first.
  const allocSteps = regime ? 200 : typical ? (target >= 100_000 ? 50 : 200) : 10;
  let profiled = sim;
  if (typical || regime) {
    for (let k = 0, n = target >= 100_000 ? 1500 : 6000; k < n; k++) sim.step();
  } else {
    // all moving: the glass clears as its drops leave, so the compiler settles over fresh fills
    for (let glass = 0; glass <= 20; glass++) {
      profiled = createSimulation(sim.params, { capacity: Math.ceil(target * 1.2), onWarning: () => {} });
      fillGlass(profiled, target, rand, 8e-4, 8e-4);
      for (let k = 0; k < (glass < 20 ? 80 : 20); k++) profiled.step();
    }
  }
  const allocation = await allocationFields(profiled, allocSteps, 3);
  if (process.env.BENCH_ALLOC_SITES) {
    await post('HeapProfiler.startSampling', { samplingInterval: 32, includeObjectsCollectedByMajorGC: true, includeObjectsCollectedByMinorGC: true });
    for (let k = 0; k < allocSteps; k++) profiled.step();
    printSites((await post('HeapProfiler.stopSampling')).profile.head, []);
  }
  console.log(
    JSON.stringify({
      case: regime ? scenario : `${target / 1000}k ${scenario}`,
      drops: Math.round(meanDrops),
      movingDrops: Math.round(meanMoving),
      msPerStep: +median.toFixed(3),
      p90msPerStep: +p90.toFixed(3),
      nsPerDrop: +((median * 1e6) / meanDrops).toFixed(1),
      ...allocation,
      mergesPerStep: +(sim.budget.mergedCount / (sim.steps)).toFixed(2),
    }),
  );
}

/** --markdown: the JSON lines as the table of docs/performance.md. */
function simTable(results: Record<string, unknown>[]): string {
  return markdownTable<Record<string, unknown>>(
    [
      { title: 'case', cell: (r) => String(r.case).replace(/^(\d+k) allMoving$/, '$1 all moving') },
      { title: 'drops', cell: (r) => grouped(r.drops) },
      { title: 'moving', cell: (r) => grouped(r.movingDrops) },
      { title: 'ms per step (median)', cell: (r) => fixed(r.msPerStep, 3) },
      { title: 'p90', cell: (r) => fixed(r.p90msPerStep, 3) },
      { title: 'ns per drop', cell: (r) => fixed(r.nsPerDrop, 1) },
      { title: 'bytes allocated per step', cell: (r) => r.bytesPerStep ?? r.allocationNote },
    ],
    results,
  );
}

/** The cases in the order printed, as the parent process runs them. */
function caseNames(): string[] {
  const names: string[] = [];
  if (!process.env.BENCH_REGIMES_ONLY) {
    for (const n of [1, 10, 100]) names.push(`${n}k typical`);
    if (!process.env.BENCH_TYPICAL_ONLY) for (const n of [1, 10, 100]) names.push(`${n}k allMoving`);
  }
  if (!process.env.BENCH_TYPICAL_ONLY) names.push(...Object.keys(REGIMES));
  const only = process.env.BENCH_CASE;
  return only ? names.filter((name) => name.includes(only)) : names;
}

const one = ONE_CASE;
if (one === undefined) {
  const results: Record<string, unknown>[] = [];
  if (!runEachInOwnProcess(fileURLToPath(import.meta.url), caseNames(), MARKDOWN ? results : undefined)) process.exitCode = 1;
  if (MARKDOWN) printMarkdown(simTable(results), 'npm run bench:sim -- --markdown');
} else {
  const typical = /^(\d+)k (typical|allMoving)$/.exec(one);
  if (REGIMES[one]) await bench(0, one);
  else if (typical) await bench(Number(typical[1]) * 1000, typical[2] as 'typical' | 'allMoving');
  else throw new Error(`bench: no case named "${one}"`);
}
session.disconnect();
