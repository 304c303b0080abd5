/**
 * A seeded run of the paper's model through every stage (rain, wind, crosswind, wiper, bent glass,
 * merging; hydrophobic and untreated glass), digested to one FNV-1a hash of the drops' state and
 * the water budget. tests/fixtures/paper-state.json holds the digest the simulation (main at 87b1fbb) gave before the
 * mechanisms beyond the paper were hooked into its step (`npx tsx tests/sim/paperRun.ts <src/sim>`
 * prints it for the simulation in that folder); with every mechanism off the step must reproduce it.
 * A later change to the paper's own arithmetic (the fixture's `patched`) is applied to 87b1fbb's
 * step as well, and the digest that gives replaces the old one.
 */
type Sim = {
  step(): void;
  pool: { count: number; posU: Float64Array; posV: Float64Array; velU: Float64Array; velV: Float64Array; volume: Float64Array; id: Uint32Array };
  budget: object;
};

export const PAPER_BUDGET_KEYS = ['addedVolume', 'rainedCount', 'rainedVolume', 'mistCount', 'mistVolume', 'removedCount', 'removedVolume', 'mergedCount', 'mergedVolume', 'onGlassVolume'];

export const PAPER_RUNS: Record<string, unknown>[] = [
  { seed: 3, rainRate: 40, carSpeed: 70, crosswind: 15, wiperMode: 'low' },
  { seed: 8, rainRate: 25, carSpeed: 20, advancingAngle: 40, recedingAngle: 8, dropShape: 'cap', curvatureRadius: 2 },
];

export function digest(sim: Sim): string {
  let h = 0x811c9dc5;
  const buf = new Float64Array(1);
  const bytes = new Uint8Array(buf.buffer);
  const mix = (x: number): void => {
    buf[0] = x;
    for (let k = 0; k < 8; k++) h = Math.imul(h ^ bytes[k], 0x01000193);
  };
  const p = sim.pool;
  mix(p.count);
  for (let i = 0; i < p.count; i++) {
    mix(p.id[i]);
    mix(p.posU[i]);
    mix(p.posV[i]);
    mix(p.velU[i]);
    mix(p.velV[i]);
    mix(p.volume[i]);
  }
  for (const k of PAPER_BUDGET_KEYS) mix((sim.budget as Record<string, number>)[k]);
  return (h >>> 0).toString(16).padStart(8, '0');
}

export function paperDigests(create: (params: Record<string, unknown>) => Sim, extra: Record<string, unknown> = {}, steps = 1200): string[] {
  return PAPER_RUNS.map((params) => {
    const sim = create({ ...params, ...extra });
    for (let k = 0; k < steps; k++) sim.step();
    return `${sim.pool.count}:${digest(sim)}`;
  });
}

if (process.argv[1]?.endsWith('paperRun.ts')) {
  const dir = process.argv[2] ?? '../../src/sim';
  const { createSimulation } = await import(`${dir}/index.ts`);
  console.log(JSON.stringify(paperDigests((p) => createSimulation(p, { onWarning: () => {} }))));
}
