import { createSimulation, REAL_GLASS } from './src/sim';
const sim = createSimulation({ carSpeed: 50, rainRate: 10, seed: 3, ...REAL_GLASS, advancingAngle: 40, recedingAngle: 8, dropShape: 'cap' }, { onWarning: () => {} });
for (let k = 0; k < 3000; k++) sim.step();
// @ts-ignore
eval('%DebugPrint(sim.budget)');
