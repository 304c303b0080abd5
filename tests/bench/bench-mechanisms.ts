/**
 * The mechanisms beyond the paper: `npm run bench:mechanisms`. Three regimes —
 * parked in drizzle, city, highway — each with the paper's model and with REAL_GLASS (every
 * mechanism on), over 10k drops of 0.3–0.9 mm on coated glass and on untreated glass (wet trails
 * act there). One JSON line per case: drops, moving drops, median ms per step, bytes allocated per
 * step (V8 sampling heap profiler under src/sim, as bench-sim.ts).
 */
import { Session } from 'node:inspector';
import { createSimulation, REAL_GLASS, type SimParams, type Simulation } from '../../src/sim';

let seed = 12345;
const rand = (): number => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 4294967296);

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

interface SamplingNode {
  callFrame: { url: string };
  selfSize: number;
  children: SamplingNode[];
}
function sampledBytes(node: SamplingNode, inSim: boolean): number {
  const here = inSim || node.callFrame.url.includes('/src/sim/');
  let total = here ? node.selfSize : 0;
  for (const child of node.children) total += sampledBytes(child, here);
  return total;
}
const session = new Session();
session.connect();
function post(method: string, params: object = {}): Promise<any> {
  return new Promise((resolve, reject) => session.post(method, params, (error, result) => (error ? reject(error) : resolve(result))));
}
await post('HeapProfiler.enable');

const REGIMES: Record<string, Partial<SimParams>> = {
  'parked drizzle': { carSpeed: 0, rainRate: 2 },
  city: { carSpeed: 50, crosswind: 5, rainRate: 10 },
  highway: { carSpeed: 120, crosswind: 10, rainRate: 20 },
};
const GLASSES: Record<string, Partial<SimParams>> = {
  coated: {},
  untreated: { advancingAngle: 40, recedingAngle: 8, dropShape: 'cap' },
};

for (const [regime, params] of Object.entries(REGIMES)) {
  for (const [glass, glassParams] of Object.entries(GLASSES)) {
    for (const model of ['paper', 'real glass'] as const) {
      seed = 12345;
      const sim = createSimulation({ seed: 1, ...glassParams, ...params, ...(model === 'paper' ? {} : REAL_GLASS) }, { capacity: 12000, onWarning: () => {} });
      fill(sim, 10_000);
      for (let k = 0; k < 2000; k++) sim.step();
      const samples = 400;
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
      let profile: SamplingNode = { callFrame: { url: '' }, selfSize: 0, children: [] };
      const allocSteps = 500;
      for (let round = 0; round < 3; round++) {
        await post('HeapProfiler.startSampling', { samplingInterval: 32, includeObjectsCollectedByMajorGC: true, includeObjectsCollectedByMinorGC: true });
        for (let k = 0; k < allocSteps; k++) sim.step();
        profile = (await post('HeapProfiler.stopSampling')).profile.head;
      }
      const sorted = Array.from(times).sort((a, b) => a - b);
      console.log(JSON.stringify({
        case: `${regime}, ${glass}, ${model}`,
        drops: Math.round(drops / samples),
        movingDrops: Math.round(moving / samples),
        msPerStep: +sorted[samples >> 1].toFixed(3),
        bytesPerStep: +(sampledBytes(profile, false) / allocSteps).toFixed(1),
        splashes: sim.budget.splashCount,
        detached: sim.budget.detachedCount,
      }));
    }
  }
}
session.disconnect();
