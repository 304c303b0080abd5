/**
 * Child of osrAllocation.test.ts: a city glass with every mechanism on (run under --always-osr),
 * stepped, then the bytes its step allocates. Prints one JSON line.
 */
import { createSimulation, REAL_GLASS } from '../../src/sim';
import { allocatedBytes } from '../bench/isolate';

const drops = Number(process.env.OSR_DROPS ?? 4000);
const scene = { carSpeed: 50, crosswind: 5, rainRate: 10, ...REAL_GLASS };
const sim = createSimulation({ seed: 1, ...scene }, { capacity: Math.ceil(drops * 1.2), onWarning: () => {} });
const w = sim.glass.width;
const h = sim.glass.height;
const cols = Math.ceil(Math.sqrt((drops * w) / h));
const rows = Math.ceil(drops / cols);
const pitch = Math.min(w / cols, h / rows);
// a regular grid, not the benchmarks' jittered fillGlass(): on that one the code before the fix
// happened to stay out of the state (1.2–2.3 kB per step in 4 of 4 processes), on this one it fell in
for (let k = 0; k < drops; k++) {
  const radius = Math.min(0.4 * pitch, 3e-4 + 6e-4 * ((k * 0.618) % 1));
  sim.addDrop({ u: -0.5 * w + ((k % cols) + 0.5) * (w / cols), v: (Math.floor(k / cols) + 0.5) * (h / rows), volume: (2 / 3) * Math.PI * radius ** 3 });
}
for (let k = 0; k < Number(process.env.OSR_WARM ?? 600); k++) sim.step();
const steps = 100;
const bytes = await allocatedBytes(sim, steps, 3);
console.log(JSON.stringify({ drops: sim.pool.count, bytesPerStep: bytes / steps }));
