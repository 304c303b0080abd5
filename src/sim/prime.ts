/**
 * Node 20's hidden-class priming, explained once (docs/hot-path.md). Called by the Simulation
 * constructor with a way to build one, so this file needs no import of it.
 */
import { REAL_GLASS, type SimParams } from './params';
import type { SimulationOptions } from './options';

type Create = (params: Partial<SimParams>, options: SimulationOptions) => {
  addDrop(drop: { u: number; v: number; volume: number }): number;
  step(): void;
  budget: object;
  mist: object;
};

/**
 * Whether the objects a simulation is made of have taken their final hidden classes in this realm.
 *
 * A class's fields start as small integers (`= 0`) and become doubles once configured or stepped,
 * which moves each object to a new hidden class. Optimised code depends on the classes it saw, so
 * the next simulation built after one has run hot throws the step's optimised code away; Node 20's
 * V8 (11.3) then never optimises those loops again: the second glass of a process stepped 30 %
 * slower and allocated 150–290 kB per step (10k moving drops), for good. Chromium re-optimises.
 * So before the first simulation under Node, two small ones are built, one stepped a few times,
 * with non-integral parameters: every class reaches its final shape before any loop gets hot. A
 * browser skips them (about 20 ms at start-up for nothing measured there).
 */
let primed = !(globalThis as { process?: { versions?: { node?: string } } }).process?.versions?.node;

export function primeShapes(create: Create): void {
  if (primed) return;
  primed = true; // before the two below, which pass through the constructor too
  const base = { carSpeed: 60.5, crosswind: 5.5, rainRate: 20.5, wiperMode: 'high', seed: 7, glassWidth: 0.3, glassHeight: 0.3 } as const;
  const quiet = { capacity: 64, onWarning: () => {} };
  const coated = create(base, quiet);
  for (let k = 0; k < 40; k++) coated.addDrop({ u: -0.14 + 0.007 * k, v: 0.29 - 0.001 * k, volume: 2e-8 + 1e-9 * k });
  for (let k = 0; k < 12; k++) coated.step();
  // (the contact-angle field off: its tables take 30 ms to build and keep their class)
  const real = create({ ...base, ...REAL_GLASS, contactAngleSpread: 0, advancingAngle: 40.5, recedingAngle: 8.5, dropShape: 'cap' }, quiet);
  // the water budget's and mist's fields hold doubles sooner or later (a first pearl, a first
  // splash): all of them at once here
  for (const record of [coated.budget, coated.mist, real.budget, real.mist] as unknown as Record<string, number>[]) {
    for (const key of Object.keys(record)) if (typeof record[key] === 'number') record[key] += 0.5;
  }
}

