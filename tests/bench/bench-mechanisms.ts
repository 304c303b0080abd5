/**
 * The mechanisms beyond the paper: `npm run bench:mechanisms`. Three regimes —
 * parked in drizzle, city, highway — each with the paper's model and with REAL_GLASS (every
 * mechanism on), over 10k drops of 0.3–0.9 mm on coated glass and on untreated glass (wet trails
 * act there). One JSON line per case: drops, moving drops, median ms per step, bytes allocated per
 * step, splashes and detached drops over the 2,400 timed and warm-up steps. Each case runs in a
 * process of its own, allocation is read from the young generation (isolate.ts, as bench-sim.ts).
 * `--markdown`: then also the results as a markdown table (markdown.ts), for docs/performance.md.
 */
import { fileURLToPath } from 'node:url';
import { createSimulation, REAL_GLASS, type SimParams, type Simulation } from '../../src/sim';
import { allocationFields, ONE_CASE, runEachInOwnProcess, seededRandom, timeSteps } from './isolate';
import { fixed, grouped, MARKDOWN, markdownTable, printMarkdown } from './markdown';

const rand = seededRandom(12345); // each case runs in a fresh process, so every fill starts from it

function fill(sim: Simulation, target: number): void {
  const w = sim.glass.width;
  const h = sim.glass.height;
  const cols = Math.ceil(Math.sqrt((target * w) / h));
  const rows = Math.ceil(target / cols);
  const pitch = Math.min(w / cols, h / rows);
  for (let k = 0; k < target; k++) {
    const radius = Math.min(0.4 * pitch, 3e-4 + 6e-4 * rand());
    const u = -0.5 * w + ((k % cols) + 0.5) * (w / cols) + (rand() - 0.5) * 0.2 * pitch;
    const v = (Math.floor(k / cols) + 0.5) * (h / rows) + (rand() - 0.5) * 0.2 * pitch;
    sim.addDrop({ u, v, volume: (2 / 3) * Math.PI * radius ** 3 });
  }
}

const REGIMES: Record<string, Partial<SimParams>> = {
  'parked drizzle': { carSpeed: 0, rainRate: 2 },
  city: { carSpeed: 50, crosswind: 5, rainRate: 10 },
  highway: { carSpeed: 120, crosswind: 10, rainRate: 20 },
};
const GLASSES: Record<string, Partial<SimParams>> = {
  coated: {},
  untreated: { advancingAngle: 40, recedingAngle: 8, dropShape: 'cap' },
};

/** One case, in this process. */
async function bench(regime: string, glass: string, model: 'paper' | 'real glass'): Promise<void> {
  const sim = createSimulation({ seed: 1, ...GLASSES[glass], ...REGIMES[regime], ...(model === 'paper' ? {} : REAL_GLASS) }, { capacity: 12000, onWarning: () => {} });
  fill(sim, 10_000);
  for (let k = 0; k < 2000; k++) sim.step();
  const { median, meanDrops, meanMoving } = timeSteps(sim, 400);
  // the counts over the fixed steps so far (the allocation runs below vary in number)
  const splashes = sim.budget.splashCount;
  const detached = sim.budget.detachedCount;
  // the least of up to six runs: the compiler still throws code away in the first thousands of
  // steps when a path first runs (the highway on coated glass with every mechanism on: merge()'s
  // near step 3,800, 10 MB boxed that run; up to 0.9 B a step in the runs before it)
  const allocation = await allocationFields(sim, 500, 6);
  console.log(JSON.stringify({
    case: `${regime}, ${glass}, ${model}`,
    drops: Math.round(meanDrops),
    movingDrops: Math.round(meanMoving),
    msPerStep: +median.toFixed(3),
    ...allocation,
    splashes,
    detached,
  }));
}

const cases: [string, string, 'paper' | 'real glass'][] = [];
for (const regime of Object.keys(REGIMES)) for (const glass of Object.keys(GLASSES)) for (const model of ['paper', 'real glass'] as const) cases.push([regime, glass, model]);
if (ONE_CASE === undefined) {
  const results: Record<string, unknown>[] = [];
  if (!runEachInOwnProcess(fileURLToPath(import.meta.url), cases.map((c) => c.join(', ')), MARKDOWN ? results : undefined)) process.exitCode = 1;
  if (MARKDOWN) {
    const table = markdownTable<Record<string, unknown>>(
      [
        { title: 'case', cell: (r) => r.case },
        { title: 'drops', cell: (r) => grouped(r.drops) },
        { title: 'moving', cell: (r) => grouped(r.movingDrops) },
        { title: 'ms per step (median)', cell: (r) => fixed(r.msPerStep, 3) },
        { title: 'bytes allocated per step', cell: (r) => r.bytesPerStep ?? r.allocationNote },
        { title: 'splashes', cell: (r) => grouped(r.splashes) },
        { title: 'detached', cell: (r) => grouped(r.detached) },
      ],
      results,
    );
    printMarkdown(table, 'npm run bench:mechanisms -- --markdown');
  }
} else {
  const found = cases.find((c) => c.join(', ') === ONE_CASE);
  if (!found) throw new Error(`bench: no case named "${ONE_CASE}"`);
  await bench(...found);
}
