/**
 * What longer steps change in the shipped scenes: `npm run bench:steps`. Each scene preset's
 * simulation (no widget) runs 20 s from an empty glass at the timeStep parameter's 1/240 s and at
 * the 1/120 s and 1/60 s that update() could coarsen to over the work budget (overBudget
 * 'coarsen', src/sim/pacer.ts); one JSON line per preset and step: drops on the glass, moving
 * drops, merges, pearls shed and non-finite drops. It justifies COARSEST_STEP. `--markdown`: a
 * table for docs/physics.md.
 */
import { createSimulation } from '../../src/sim';
import { baseSceneParams, SCENE_PRESETS } from '../../src/widget/presets';
import { grouped, MARKDOWN, markdownTable, printMarkdown } from './markdown';

const SECONDS = 20;
const STEPS = [240, 120, 60];

interface Row {
  preset: string;
  step: string;
  drops: number;
  moving: number;
  merged: number;
  pearls: number;
  nonFinite: number;
}

const rows: Row[] = [];
for (const [preset, scene] of Object.entries(SCENE_PRESETS)) {
  for (const perSecond of STEPS) {
    const sim = createSimulation({ ...baseSceneParams(), ...scene.params, timeStep: 1 / perSecond }, { onWarning: () => {} });
    for (let k = Math.round(SECONDS * perSecond); k > 0; k--) sim.step();
    const p = sim.pool;
    let moving = 0;
    let nonFinite = 0;
    for (let i = 0; i < p.count; i++) {
      if (!Number.isFinite(p.posU[i] + p.posV[i] + p.velU[i] + p.velV[i] + p.volume[i])) nonFinite++;
      if (Math.hypot(p.velU[i], p.velV[i]) > 0.01) moving++;
    }
    const row = { preset, step: `1/${perSecond} s`, drops: p.count, moving, merged: sim.budget.mergedCount, pearls: sim.budget.pearlCount, nonFinite };
    rows.push(row);
    console.log(JSON.stringify(row));
  }
}

if (MARKDOWN) {
  const table = markdownTable<Row>(
    [
      { title: 'preset', cell: (r) => r.preset },
      { title: 'step', cell: (r) => r.step },
      { title: 'drops', cell: (r) => grouped(r.drops) },
      { title: 'moving (> 1 cm/s)', cell: (r) => grouped(r.moving) },
      { title: 'merges', cell: (r) => grouped(r.merged) },
      { title: 'pearls', cell: (r) => grouped(r.pearls) },
      { title: 'non-finite', cell: (r) => r.nonFinite },
    ],
    rows,
  );
  printMarkdown(table, 'npm run bench:steps -- --markdown', `${SECONDS} s of each preset from an empty glass`);
}
