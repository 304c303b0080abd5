import { createSimulation, REAL_GLASS } from '../../src/sim';
const base = JSON.parse(process.env.BASE ?? '{"carSpeed":120,"crosswind":10,"rainRate":20}');
for (const extra of [{}, { turbulenceIntensity: 0 }, { wetTrails: 'off' }, { contactAngleSpread: 0 }, { airflowModel: 'uniform' }, { splash: 'off' }, { turbulenceIntensity: 0, wetTrails: 'off', contactAngleSpread: 0, airflowModel: 'uniform', splash: 'off', detachment: 'off' }]) {
  const sim = createSimulation({ seed: 1, ...base, ...REAL_GLASS, ...extra }, { capacity: 12000, onWarning: () => {} });
  let s = 12345; const rand = () => ((s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 4294967296);
  for (let k = 0; k < 10000; k++) sim.addDrop({ u: -0.5 + (k % 141 + 0.5) / 141, v: (Math.floor(k / 141) + 0.5) * 0.5 / 71, volume: (2 / 3) * Math.PI * (3e-4 + 6e-4 * rand()) ** 3 });
  for (let k = 0; k < 2000; k++) sim.step();
  const t0 = performance.now(); for (let k = 0; k < 400; k++) sim.step(); const ms = (performance.now() - t0) / 400;
  let moving = 0, settled = 0, at = 0; for (let i = 0; i < sim.pool.count; i++) { moving += sim.pool.pinned[i] === 0 ? 1 : 0; settled += sim.pool.settled[i] === 1 ? 1 : 0; at += sim.pool.settled[i] === 3 ? 1 : 0; }
  console.log(JSON.stringify(extra), ms.toFixed(3), 'count', sim.pool.count, 'moving', moving, 'settled', settled, 'atRisk', at);
}
