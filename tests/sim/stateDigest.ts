/**
 * The whole state of REAL_GLASS runs, digested: every per-drop array of the pool (found by
 * enumeration, so a field added later is hashed too), the water budget, the mist rates, the
 * wiper, the wetness field and the splash log. tests/fixtures/real-glass-state.json holds the
 * digests of the current physics (first taken at f7b7754, before the simulation was split into
 * stages; taken again when a mechanism's physics changes, the commit saying which); a refactor
 * must reproduce them bit for bit. `npx tsx tests/sim/stateDigest.ts` prints them for the current code.
 */
import { createSimulation, REAL_GLASS, type SimParams, type Simulation } from '../../src/sim';
import { seededRandom } from '../bench/isolate';

/** Three regimes, each with every mechanism on; untreated glass in two (wet trails and pearls act there). */
export const DIGEST_RUNS: Record<string, Partial<SimParams>> = {
  'parked drizzle, untreated': { seed: 11, carSpeed: 0, rainRate: 2, wiperMode: 'intermittent', advancingAngle: 40, recedingAngle: 8, dropShape: 'cap', curvatureRadius: 2 },
  'city, coated': { seed: 12, carSpeed: 50, crosswind: 30, rainRate: 10, wiperMode: 'low', trafficDistance: 20, tilt: 80, curvatureRadius: 0.6 },
  'highway, untreated': { seed: 13, carSpeed: 120, crosswind: 40, rainRate: 20, wiperMode: 'high', advancingAngle: 40, recedingAngle: 8, dropShape: 'cap', curvatureRadius: 0.5 },
};
export const DIGEST_STEPS = 2400;
const FILL = 1500;

function fnv(): { mix(x: number): void; value(): string } {
  let h = 0x811c9dc5;
  const buf = new Float64Array(1);
  const bytes = new Uint8Array(buf.buffer);
  return {
    mix(x: number): void {
      buf[0] = x;
      for (let k = 0; k < 8; k++) h = Math.imul(h ^ bytes[k], 0x01000193);
    },
    value: () => (h >>> 0).toString(16).padStart(8, '0'),
  };
}

type Numbers = ArrayLike<number>;
const isArray = (x: unknown): x is Numbers => ArrayBuffer.isView(x) && !(x instanceof DataView);

/** The digest of one simulation's state. */
export function stateDigest(sim: Simulation): string {
  const h = fnv();
  const pool = sim.pool as unknown as Record<string, unknown>;
  h.mix(sim.pool.count);
  for (const name of Object.keys(pool).sort()) {
    const a = pool[name];
    if (!isArray(a) || a.length !== sim.pool.capacity) continue;
    for (let i = 0; i < sim.pool.count; i++) h.mix(a[i]);
  }
  for (const record of [sim.budget, sim.mist] as unknown as Record<string, number>[]) for (const key of Object.keys(record).sort()) h.mix(record[key]);
  h.mix(sim.wiper.angle);
  h.mix(sim.time);
  h.mix(sim.maxRadius);
  // the wetness field through what the renderer reads, on a 60 × 40 lattice
  const g = sim.glass;
  for (let a = 0; a < 60; a++) for (let b = 0; b < 40; b++) h.mix(sim.wetness.wetnessAt(((a + 0.5) / 60 - 0.5) * g.width, ((b + 0.5) / 40) * g.height));
  const log = sim.splashes;
  for (const a of [log.u, log.v, log.volume, log.radius, log.time]) for (let k = 0; k < a.length; k++) h.mix(a[k]);
  return h.value();
}

/** Runs each regime and returns `name: drops:digest` at the end. */
export function runDigests(steps = DIGEST_STEPS): Record<string, string> {
  const out: Record<string, string> = {};
  for (const [name, regime] of Object.entries(DIGEST_RUNS)) {
    const sim = createSimulation({ ...REAL_GLASS, glassWidth: 0.6, glassHeight: 0.4, ...regime }, { capacity: 6000, onWarning: () => {} });
    const rand = seededRandom(99);
    for (let k = 0; k < FILL; k++) {
      const radius = 2e-4 + 8e-4 * rand();
      sim.addDrop({ u: (rand() - 0.5) * 0.58, v: 0.01 + 0.38 * rand(), volume: (2 / 3) * Math.PI * radius ** 3 });
    }
    for (let k = 0; k < steps; k++) sim.step();
    out[name] = `${sim.pool.count}:${stateDigest(sim)}`;
  }
  return out;
}

if (process.argv[1]?.endsWith('stateDigest.ts')) console.log(JSON.stringify(runDigests(), null, 2));
