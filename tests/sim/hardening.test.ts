import { describe, expect, it } from 'vitest';
import { MAX_DROP_SPEED, MAX_DROP_VOLUME, createSimulation, microliters, type SimParams, type Simulation } from '../../src/sim';

const balance = (sim: Simulation): number => {
  const b = sim.budget;
  const inflow = b.addedVolume + b.rainedVolume;
  return Math.abs(inflow - (b.onGlassVolume + b.removedVolume)) / inflow;
};

describe('the work budget (issue: in-range parameters froze the tab)', () => {
  // the link that made each step handle ~570,000 impacts, 24 steps a frame
  const hostile: Partial<SimParams> = { glassWidth: 5, glassHeight: 5, tilt: 90, carSpeed: 400, rainRate: 500, timeStep: 1 / 30, maxFrameDelta: 1, seed: 2 };

  it('impacts beyond the per-step count land as fewer, larger deposits with the same water, counted, reported once', () => {
    const warnings: string[] = [];
    const sim = createSimulation(hostile, { onWarning: (m) => warnings.push(m) });
    sim.step();
    const b = sim.budget;
    const impacts = b.rainedCount + b.mistCount + b.overflowCount;
    // 500 mm/h at 400 km/h on vertical 5 × 5 m glass: hundreds of thousands of impacts in 1/30 s
    expect(impacts).toBeGreaterThan(100_000);
    // ... drawn as at most 2048 deposits
    expect(impacts - b.lumpedCount).toBeLessThanOrEqual(2048);
    expect(b.lumpedCount).toBeGreaterThan(impacts - 2048 - 1);
    // the expected count: flux × area × dt, as the mist rate the simulation states (Poisson, 5 σ)
    const mistExpected = sim.mist.impactRate * 25 * (1 / 30);
    expect(Math.abs(b.mistCount - mistExpected)).toBeLessThan(0.05 * mistExpected);
    // the mist water stays what the flux carries: within the spread of 2048 lumped draws
    const mistVolumeExpected = sim.mist.volumeRate * 25 * (1 / 30);
    expect(Math.abs(b.mistVolume / mistVolumeExpected - 1)).toBeLessThan(0.15);
    expect(balance(sim)).toBeLessThan(1e-9);
    sim.step();
    expect(warnings.filter((m) => m.startsWith('rain:'))).toHaveLength(1);
    expect(warnings[0]).toMatch(/^rain: \d+ impacts in one step exceed the work budget of 2048; they land as 2048 deposits of the same water and mist/);
  });

  it('update() stops at its work budget and drops the rest of the frame, reported once; the water still balances', () => {
    const warnings: string[] = [];
    const sim = createSimulation(hostile, { onWarning: (m) => warnings.push(m) });
    let steps = 0;
    for (let f = 0; f < 4; f++) steps += sim.update(1);
    // 4 frames of 1 s at 1/30 s would be 4 × 24 steps (maxSubsteps); a step's drops, its 2048
    // impact draws and its neighbour tests (the large lumped drops search far) add up to the
    // 150,000 drop updates of a frame within a few steps
    expect(steps).toBeLessThan(4 * 12);
    expect(steps).toBeGreaterThanOrEqual(4);
    expect(sim.droppedSeconds).toBeGreaterThan(1);
    expect(sim.time + sim.droppedSeconds).toBeCloseTo(4, 6); // every second of the 4 frames: stepped or dropped
    expect(warnings.filter((m) => m.startsWith('update: a frame reached the work budget'))).toHaveLength(1);
    expect(balance(sim)).toBeLessThan(1e-9);
    // an ordinary scene never meets it: 24 steps of a hostile frame only when the work allows
    const calm = createSimulation({ rainRate: 10 }, { onWarning: (m) => warnings.push(m) });
    expect(calm.update(0.1)).toBe(24);
    expect(calm.droppedSeconds).toBe(0);
  });

  it('the merge stage stops at its neighbour-test budget; touching drops merge in the next steps', () => {
    const warnings: string[] = [];
    const sim = createSimulation({ tilt: 0, rainRate: 0 }, { pairTestsPerStep: 200, onWarning: (m) => warnings.push(m) });
    // 100 pairs of overlapping drops, each pair a tenth of a millimetre apart
    for (let k = 0; k < 100; k++) {
      const u = -0.45 + 0.009 * k;
      sim.addDrop({ u, v: 0.2, volume: microliters(1) });
      sim.addDrop({ u: u + 1e-4, v: 0.2, volume: microliters(1) });
    }
    sim.step();
    expect(sim.pool.count).toBeGreaterThan(100); // the budget stopped the stage before every pair merged
    expect(warnings.filter((m) => m.startsWith('merge: '))).toHaveLength(1);
    for (let k = 0; k < 200 && sim.pool.count > 100; k++) sim.step();
    expect(sim.pool.count).toBe(100);
    expect(sim.budget.mergedCount).toBe(100);
    expect(warnings.filter((m) => m.startsWith('merge: '))).toHaveLength(1);
  });

  it('the budgets are options with checked values', () => {
    const warnings: string[] = [];
    const sim = createSimulation(hostile, { impactsPerStep: 100, workPerUpdate: 1, onWarning: (m) => warnings.push(m) });
    expect(sim.update(1)).toBe(1); // at least one step
    expect(sim.budget.rainedCount + sim.budget.mistCount + sim.budget.overflowCount - sim.budget.lumpedCount).toBeLessThanOrEqual(100);
    createSimulation({}, { impactsPerStep: 0, workPerUpdate: NaN, capacity: -3, pairTestsPerStep: 'x' as never, onWarning: (m) => warnings.push(m) });
    expect(warnings.slice(-4)).toEqual([
      'createSimulation: option capacity must be an integer in [1, 16777216], got -3; using 16384',
      'createSimulation: option impactsPerStep must be an integer in [1, 1048576], got 0; using 2048',
      'createSimulation: option workPerUpdate must be an integer in [1, 1073741824], got NaN; using 150000',
      'createSimulation: option pairTestsPerStep must be an integer in [1, 1073741824], got "x"; using 500000',
    ]);
  });
});

describe('read-only parameters (issue: params was the live object)', () => {
  it('sim.params cannot be written; a write changes nothing and later sets still work', () => {
    const sim = createSimulation({ rainRate: 10 }, { onWarning: () => {} });
    const params = sim.params as { rainRate: number; stretchPerSpeed: number };
    expect(() => {
      params.rainRate = -50;
    }).toThrow(TypeError);
    expect(() => {
      params.stretchPerSpeed = NaN;
    }).toThrow(TypeError);
    expect(Reflect.set(params, 'rainRate', -50)).toBe(false);
    expect(Reflect.deleteProperty(params, 'rainRate')).toBe(false);
    expect(sim.params.rainRate).toBe(10);
    for (let k = 0; k < 10; k++) sim.step();
    for (let i = 0; i < sim.pool.count; i++) expect(Number.isFinite(sim.pool.stretch[i])).toBe(true);
    expect(sim.set('tilt', 30)).toEqual({ ok: true });
    // the view is live: it shows what set() applied, and copies like a plain object
    expect(params).toBe(sim.params);
    expect(sim.params.tilt).toBe(30);
    expect({ ...sim.params }.tilt).toBe(30);
    expect(JSON.parse(JSON.stringify(sim.params)).rainRate).toBe(10);
  });
});

describe('hostile calls never throw (issue: TypeErrors from null and hostile objects)', () => {
  it('null parameters, options and drops; non-objects; throwing getters and Proxy traps', () => {
    const warnings: string[] = [];
    const onWarning = (m: string) => warnings.push(m);
    expect(() => createSimulation(null)).not.toThrow();
    expect(() => createSimulation(null, null)).not.toThrow();
    const sim = createSimulation(7 as never, { onWarning });
    expect(warnings.at(-1)).toBe('createSimulation: the parameters must be an object, got 7; using the defaults');
    expect(sim.setParams(null as never)).toEqual({});
    expect(warnings.at(-1)).toBe('setParams: expected an object of parameters, got null; nothing changed');
    expect(sim.addDrop(null as never)).toBe(-1);
    expect(warnings.at(-1)).toBe('addDrop: expected { u, v, volume }, got null; no drop added');
    expect(sim.addDrop('x' as never)).toBe(-1);
    const trap = new Proxy({}, { ownKeys: () => { throw new Error('no keys'); } });
    expect(sim.setParams(trap)).toEqual({});
    expect(warnings.at(-1)).toBe('setParams: the parameters could not be read (no keys); nothing changed');
    const getter = { rainRate: 5, get tilt(): number { throw new Error('boom'); } };
    const r = sim.setParams(getter);
    expect(r.rainRate).toEqual({ ok: true });
    expect(r.tilt).toEqual({ ok: false, message: '"tilt" could not be read (boom)' });
    expect(sim.params.rainRate).toBe(5);
    expect(sim.addDrop({ get u(): number { throw new Error('bad u'); }, v: 0.1, volume: 1e-9 })).toBe(-1);
    expect(warnings.at(-1)).toBe('addDrop: bad u; no drop added');
    expect(sim.set(Symbol('s') as unknown as string, 1).ok).toBe(false);
    expect(() => sim.update(Symbol('t') as never)).not.toThrow();
    expect(() => createSimulation({}, new Proxy({}, { get: () => { throw new Error('opts'); } }))).not.toThrow();
  });

  it('an onWarning that throws, or is not a function, never makes a call throw; the message still reaches the console', () => {
    const logged: string[] = [];
    const original = console.warn;
    console.warn = (m: string) => logged.push(m);
    try {
      const sim = createSimulation({}, { onWarning: () => { throw new Error('handler broke'); } });
      expect(() => sim.set('rainRate', -1)).not.toThrow();
      expect(logged.at(-1)).toBe('[windshield sim] onWarning threw (handler broke) on: rainRate: -1 mm/h is outside [0, 500] mm/h; keeping 0');
      expect(() => sim.step()).not.toThrow();
      const odd = createSimulation({}, { onWarning: 'x' as never });
      expect(logged.at(-1)).toBe('[windshield sim] createSimulation: onWarning must be a function, got "x"; warnings go to the console');
      odd.set('tilt', 'steep' as never);
      expect(logged.at(-1)).toBe('[windshield sim] tilt: "steep" is a string, not a number; keeping 45');
    } finally {
      console.warn = original;
    }
  });

  it('an unknown parameter name is clipped in the message, as the controller does', () => {
    const warnings: string[] = [];
    const sim = createSimulation({}, { onWarning: (m) => warnings.push(m) });
    const huge = 'k'.repeat(10_000_000);
    const r = sim.set(huge, 1);
    expect(r.ok).toBe(false);
    expect(warnings.at(-1)!.length).toBeLessThan(100);
    expect(warnings.at(-1)).toBe(`unknown parameter "${'k'.repeat(57)}…"`);
    sim.setParams({ [huge]: 2 });
    expect(warnings.at(-1)!.length).toBeLessThan(100);
  });
});

describe('velocities in addDrop are bounded, and what is culled is counted (issue: budget error 1.0)', () => {
  it('addDrop({ velocityU: 1e200 }) is scaled to the bound with a warning; the budget balances', () => {
    const warnings: string[] = [];
    const sim = createSimulation({}, { onWarning: (m) => warnings.push(m) });
    const id = sim.addDrop({ u: 0, v: 0.25, volume: microliters(5), velocityU: 1e200, velocityV: -1e199 });
    expect(id).toBeGreaterThan(0);
    expect(warnings.at(-1)).toMatch(/^addDrop: velocity \(1e\+200, -1e\+199\) m\/s is faster than 250 m\/s; scaled down to that speed$/);
    const d = sim.getDrop(sim.indexOf(id));
    expect(Math.hypot(d.velocityU, d.velocityV)).toBeCloseTo(MAX_DROP_SPEED, 9);
    for (let k = 0; k < 10; k++) sim.step();
    expect(sim.pool.count).toBe(0); // it left the glass
    expect(sim.budget.removedCount).toBe(1);
    expect(balance(sim)).toBeLessThan(1e-12);
  });

  it('a drop of an absurd volume is scaled down to MAX_DROP_VOLUME with a warning, and stays finite', () => {
    const warnings: string[] = [];
    const sim = createSimulation({ rainRate: 0 }, { onWarning: (m) => warnings.push(m) });
    const id = sim.addDrop({ u: 0, v: 0.25, volume: 1e300 });
    expect(id).toBeGreaterThan(0);
    expect(warnings.at(-1)).toBe('addDrop: volume 1e+300 m³ is larger than 0.00001 m³ (10 mL); scaled down to that volume');
    const i = sim.indexOf(id);
    expect(sim.pool.volume[i]).toBe(MAX_DROP_VOLUME);
    expect(Number.isFinite(sim.pool.radius[i])).toBe(true);
    expect(sim.pool.radius[i]).toBeLessThan(0.02); // a 10 mL hemisphere: 16.8 mm
    expect(sim.budget.addedVolume).toBe(MAX_DROP_VOLUME); // the budget counts what went onto the glass
    for (let k = 0; k < 240; k++) sim.step();
    expect(balance(sim)).toBeLessThan(1e-12);
  });

  it('a drop removed for a non-finite state is counted with its volume', () => {
    const warnings: string[] = [];
    const sim = createSimulation({}, { onWarning: (m) => warnings.push(m) });
    sim.addDrop({ u: 0, v: 0.25, volume: microliters(5), velocityU: 1 });
    sim.pool.velV[0] = NaN; // what a bug would leave
    sim.step();
    expect(sim.pool.count).toBe(0);
    expect(warnings.at(-1)).toMatch(/had a non-finite state and was removed$/);
    expect(sim.budget.removedVolume).toBeCloseTo(microliters(5), 20);
    expect(balance(sim)).toBeLessThan(1e-12);
  });
});
