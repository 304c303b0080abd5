import { describe, expect, it } from 'vitest';
import { PARAM_NAMES, PARAM_SPECS, createSimulation, microliters, type Simulation, type SimParams } from '../../src/sim';

const quiet = { onWarning: () => {} };
const storm: Partial<SimParams> = { rainRate: 30, carSpeed: 80, crosswind: 10, wiperMode: 'low' };

function snapshot(sim: Simulation): number[] {
  const p = sim.pool;
  const out: number[] = [p.count, sim.steps];
  for (let i = 0; i < p.count; i++) out.push(p.id[i], p.posU[i], p.posV[i], p.velU[i], p.velV[i], p.volume[i]);
  return out;
}

describe('determinism and frame-rate independence', () => {
  it('the same seed gives the same state; another seed a different one', () => {
    const run = (seed: number) => {
      const sim = createSimulation({ ...storm, seed }, quiet);
      for (let k = 0; k < 480; k++) sim.step();
      return snapshot(sim);
    };
    const a = run(4);
    expect(a[0]).toBeGreaterThan(20);
    expect(run(4)).toEqual(a);
    expect(run(5)).not.toEqual(a);
  });

  it('the same seed gives the same state at 30, 60, 144 and 240 frames per second', () => {
    const run = (fps: number) => {
      const sim = createSimulation({ ...storm, seed: 9 }, quiet);
      for (let f = 0; f < 2 * fps; f++) sim.update(1 / fps);
      return snapshot(sim);
    };
    const ref = run(60);
    expect(ref[1]).toBe(480);
    for (const fps of [30, 144, 240]) expect(run(fps)).toEqual(ref);
  });

  it('irregular frame times give the same state as regular ones with the same total', () => {
    const a = createSimulation({ ...storm, seed: 2 }, quiet);
    const b = createSimulation({ ...storm, seed: 2 }, quiet);
    for (let f = 0; f < 100; f++) a.update(0.01);
    const dts = [0.003, 0.017, 0.0005, 0.0295, 0.05];
    let t = 0;
    for (let f = 0; t < 1 - 1e-12; f++) {
      const dt = Math.min(dts[f % dts.length], 1 - t);
      b.update(dt);
      t += dt;
    }
    expect(snapshot(b)).toEqual(snapshot(a));
  });

  it('a huge frame delta is clamped, never integrated', () => {
    const sim = createSimulation(storm, quiet);
    const steps = sim.update(30); // the tab was hidden for 30 s
    expect(steps).toBe(24); // maxFrameDelta 0.1 s at 240 Hz
    expect(sim.time).toBeCloseTo(0.1, 9);
  });
});

describe('robustness', () => {
  it('no NaN and a balanced water budget after a long run with randomised parameters', () => {
    let s = 77;
    const rand = () => ((s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 4294967296);
    const sim = createSimulation({ rainRate: 40 }, { capacity: 4000, ...quiet });
    for (let round = 0; round < 40; round++) {
      // randomise every numeric parameter within its range (some rejected by cross rules: fine)
      for (const name of PARAM_NAMES) {
        const spec = PARAM_SPECS[name];
        if (spec.kind !== 'number' || name === 'seed' || name === 'timeStep' || name === 'maxSubsteps') continue;
        if (['glassWidth', 'glassHeight', 'rainRate'].includes(name)) continue;
        const value = spec.min + rand() * (spec.max - spec.min);
        sim.set(name, spec.integer ? Math.round(value) : value);
      }
      sim.set('wiperMode', (['off', 'intermittent', 'low', 'high'] as const)[round % 4]);
      sim.set('rainRate', rand() * 60);
      for (let k = 0; k < 60; k++) sim.update(1 / 60);
      const p = sim.pool;
      for (let i = 0; i < p.count; i++) {
        const values = [p.posU[i], p.posV[i], p.velU[i], p.velV[i], p.volume[i], p.radius[i], p.stretch[i]];
        if (!values.every(Number.isFinite)) throw new Error(`NaN in drop ${i} at round ${round}`);
      }
      const b = sim.budget;
      const inflow = b.addedVolume + b.rainedVolume;
      expect(Math.abs(inflow - b.onGlassVolume - b.removedVolume)).toBeLessThanOrEqual(1e-9 * inflow + 1e-18);
      expect(p.count).toBeLessThanOrEqual(p.capacity);
    }
    expect(sim.budget.rainedCount).toBeGreaterThan(100);
  });

  it('a rejected parameter names the problem, keeps the previous value and leaves the state untouched', () => {
    const warnings: string[] = [];
    const sim = createSimulation({ rainRate: 10, carSpeed: 50 }, { onWarning: (m) => warnings.push(m) });
    for (let k = 0; k < 100; k++) sim.step();
    const before = snapshot(sim);
    const bad: [string, unknown][] = [
      ['rainRate', -3], ['rainRate', NaN], ['carSpeed', Infinity], ['tilt', 120], ['wiperMode', 'turbo'],
      ['recedingAngle', 150], ['dropDiameterMin', 8], ['seed', 1.5], ['noSuchParam', 1], ['carSpeed', '90'],
    ];
    for (const [name, value] of bad) {
      const r = sim.set(name, value);
      expect(r.ok).toBe(false);
    }
    expect(warnings.length).toBe(bad.length);
    expect(warnings[0]).toMatch(/rainRate: -3 mm\/h is outside \[0, 500\]/);
    expect(warnings[4]).toMatch(/turbo.*off, intermittent, low, high/);
    expect(warnings[5]).toMatch(/recedingAngle/);
    expect(warnings[8]).toBe('unknown parameter "noSuchParam"'); // nothing to keep
    expect(warnings[9]).toBe('carSpeed: "90" is a string, not a number; keeping 50');
    // values JSON cannot show are named, never thrown on
    expect(sim.set('wiperMode', BigInt(5) as never)).toEqual({ ok: false, message: 'wiperMode: 5n (a BigInt) is not one of off, intermittent, low, high' });
    expect(sim.set('rainRate', Symbol('x') as unknown as number).ok).toBe(false);
    const circular: Record<string, unknown> = {};
    circular.self = circular;
    expect(sim.setParams({ tilt: circular as unknown as number }).tilt).toEqual({ ok: false, message: 'tilt: an object is not a finite number' });
    expect(warnings.at(-1)).toBe("tilt: an object is not a finite number; keeping 45");
    warnings.length = bad.length;
    expect(sim.params.rainRate).toBe(10);
    expect(sim.params.carSpeed).toBe(50);
    expect(sim.params.wiperMode).toBe('off');
    expect(snapshot(sim)).toEqual(before);
    // and the simulation carries on as if nothing happened
    const twin = createSimulation({ rainRate: 10, carSpeed: 50 }, quiet);
    for (let k = 0; k < 150; k++) twin.step();
    for (let k = 0; k < 50; k++) sim.step();
    expect(snapshot(sim)).toEqual(snapshot(twin));
  });

  it('bad drops and bad frame deltas are refused with a message, never stored', () => {
    const warnings: string[] = [];
    const sim = createSimulation({}, { capacity: 2, onWarning: (m) => warnings.push(m) });
    expect(sim.addDrop({ u: NaN, v: 0.1, volume: microliters(5) })).toBe(-1);
    expect(sim.addDrop({ u: 0, v: 0.1, volume: -1 })).toBe(-1);
    expect(sim.addDrop({ u: 3, v: 0.1, volume: microliters(5) })).toBe(-1);
    expect(sim.addDrop({ u: 0, v: 0.1, volume: microliters(5) })).toBeGreaterThan(0);
    expect(sim.addDrop({ u: 0.1, v: 0.1, volume: microliters(5) })).toBeGreaterThan(0);
    expect(sim.addDrop({ u: 0.2, v: 0.1, volume: microliters(5) })).toBe(-1); // full
    expect(warnings.length).toBe(4);
    expect(warnings[3]).toMatch(/full/);
    expect(sim.update(NaN)).toBe(0);
    expect(sim.update(-1)).toBe(0);
    expect(() => sim.step()).not.toThrow();
    expect(sim.pool.count).toBe(2);
  });

  it('cross rules are checked on the whole batch, so the key order does not matter', () => {
    const warnings: string[] = [];
    const onWarning = (m: string) => warnings.push(m);
    const a = createSimulation({ advancingAngle: 40, recedingAngle: 8 }, { onWarning });
    expect([a.params.advancingAngle, a.params.recedingAngle]).toEqual([40, 8]);
    const b = createSimulation({ recedingAngle: 148, advancingAngle: 155 }, { onWarning });
    expect([b.params.advancingAngle, b.params.recedingAngle]).toEqual([155, 148]);
    expect(warnings).toHaveLength(0);
    const r = b.setParams({ advancingAngle: 30, recedingAngle: 12 });
    expect(r.advancingAngle.ok && r.recedingAngle.ok).toBe(true);
    expect([b.params.advancingAngle, b.params.recedingAngle]).toEqual([30, 12]);
    // a batch that breaks a cross rule is rejected whole, with one message
    const bad = b.setParams({ advancingAngle: 50, recedingAngle: 70, rainRate: 5 });
    expect(bad.advancingAngle.ok).toBe(false);
    expect(bad.rainRate.ok).toBe(false);
    expect([b.params.advancingAngle, b.params.recedingAngle, b.params.rainRate]).toEqual([30, 12, 0]);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toMatch(/recedingAngle \(70°\) must not exceed advancingAngle \(50°\)/);
  });

  it('invalid constructor parameters fall back to their defaults with a warning', () => {
    const warnings: string[] = [];
    const sim = createSimulation({ rainRate: -5, tilt: 30 } as Partial<SimParams>, { onWarning: (m) => warnings.push(m) });
    expect(sim.params.rainRate).toBe(0);
    expect(sim.params.tilt).toBe(30);
    expect(warnings).toHaveLength(1);
  });
});
