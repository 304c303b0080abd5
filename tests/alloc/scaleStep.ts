/**
 * Child of scaling.test.ts: one regime on a glass of `SCALE_AREA` times the default (1 m × 0.5 m), filled
 * with as many times 10,000 drops (the same density, rain, pearls and merges per area), stepped
 * until V8 has optimised the step, then the bytes a step allocates (the least of three runs with
 * no collection). One JSON line.
 */
import { createSimulation, REAL_GLASS, type SimParams } from '../../src/sim';
import { allocatedBytes, fillGlass, seededRandom } from '../bench/isolate';

export const SCALING_REGIMES: Record<string, Partial<SimParams>> = {
  'parked drizzle, untreated': { carSpeed: 0, rainRate: 2, advancingAngle: 40, recedingAngle: 8, dropShape: 'cap' },
  'city, coated': { carSpeed: 50, crosswind: 5, rainRate: 10 },
  'highway, untreated': { carSpeed: 120, crosswind: 10, rainRate: 20, advancingAngle: 40, recedingAngle: 8, dropShape: 'cap' },
};

if (process.argv[1]?.endsWith('scaleStep.ts')) {
  const regime = SCALING_REGIMES[process.env.SCALE_REGIME ?? ''];
  if (!regime) throw new Error(`scaleStep: no regime named ${process.env.SCALE_REGIME}`);
  const area = Number(process.env.SCALE_AREA);
  const side = Math.sqrt(area);
  const drops = Math.round(10_000 * area);
  const sim = createSimulation({ seed: 1, ...regime, ...REAL_GLASS, glassWidth: side, glassHeight: 0.5 * side, curvatureRadius: 0 }, { capacity: 4 * drops, onWarning: () => {} });
  fillGlass(sim, drops, seededRandom(12345));
  for (let k = 0; k < 2000; k++) sim.step();
  const steps = 300;
  const bytes = await allocatedBytes(sim, steps, 3);
  console.log(JSON.stringify({ drops: sim.pool.count, bytesPerStep: bytes / steps }));
}
