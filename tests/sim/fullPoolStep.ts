/**
 * Child of fullPool.test.ts: a highway glass with every mechanism on, stepped until the step is
 * optimised, then its pool filled at once (specks at rest along the base); prints one JSON line
 * with the impacts and pearls that found it full and the bytes a step allocated after.
 */
import { createSimulation, REAL_GLASS } from '../../src/sim';
import { allocatedBytes, fillGlass, seededRandom } from '../bench/isolate';

const sim = createSimulation({ seed: 1, carSpeed: 120, crosswind: 10, rainRate: 20, ...REAL_GLASS }, { capacity: 6000, onWarning: () => {} });
fillGlass(sim, 4000, seededRandom(7));
for (let k = 0; k < 2400; k++) sim.step();
const b = sim.budget;
const overflowedBefore = b.overflowCount;
for (let n = 0; sim.pool.count < sim.pool.capacity; n++) sim.addDrop({ u: -0.5 * sim.glass.width + 0.001 + (n % 500) * 0.002, v: 0.002 + Math.floor(n / 500) * 0.002, volume: 1e-12 });
const overflowed = b.overflowCount;
const pearls = b.pearlCount;
for (let k = 0; k < 20; k++) sim.step();
const steps = 200;
const bytes = await allocatedBytes(sim, steps, 3);
console.log(JSON.stringify({ overflowedBefore, overflowed: b.overflowCount - overflowed, pearls: b.pearlCount - pearls, bytesPerStep: bytes / steps }));
