// update() over the work budget with overBudget 'coarsen' (issue 27, item 12): a slow machine's
// frames take longer steps, up to 1/120 s, instead of dropping time; the paper's step comes back
// once the load allows, and step() always takes the timeStep parameter.
import { describe, expect, it } from 'vitest';
import { createSimulation, REAL_GLASS, type Simulation } from '../../src/sim';
import { CALM_FRAMES, COARSEST_STEP } from '../../src/sim/pacer';
import { stateDigest } from './stateDigest';

/** 14,400 resting 0.1 µL drops over the glass: at 1/240 s steps, 16 steps of them pass the 150,000 budget. */
function loaded(overBudget: 'drop' | 'coarsen', warnings: string[] = []): Simulation {
  const sim = createSimulation({ rainRate: 0, carSpeed: 0 }, { overBudget, onWarning: (m) => warnings.push(m) });
  for (let i = 0; i < 14_400; i++) sim.addDrop({ u: -0.45 + 0.9 * ((i % 120) / 119), v: 0.05 + 0.4 * (Math.floor(i / 120) / 119), volume: 1e-10 });
  return sim;
}

const SLOW_FRAME = 1 / 15; // 16 steps of 1/240 s: 230,400 drop updates

describe("overBudget 'coarsen'", () => {
  it('keeps real time on a slow machine where the default drops it', () => {
    const dropping = loaded('drop');
    const coarse = loaded('coarsen');
    for (let f = 0; f < 30; f++) {
      dropping.update(SLOW_FRAME);
      coarse.update(SLOW_FRAME);
    }
    // 2 s of frames: the default steps to the budget (10 of 16 steps) and drops the rest
    expect(dropping.droppedSeconds).toBeGreaterThan(0.5);
    expect(dropping.time).toBeLessThan(1.5);
    // coarsened to 1/120 s (8 steps of 14,400 drops fit in 150,000): every second stepped
    expect(coarse.updateStep).toBeCloseTo(COARSEST_STEP, 12);
    expect(coarse.droppedSeconds).toBe(0);
    expect(Math.abs(coarse.time - 2)).toBeLessThan(COARSEST_STEP);
  });

  it('goes back to the parameter step after CALM_FRAMES frames that fit in half the budget', () => {
    const sim = loaded('coarsen');
    sim.update(SLOW_FRAME);
    expect(sim.updateStep).toBeCloseTo(1 / 120, 12);
    // 60 FPS: 4 fine steps of 14,400 drops, 57,600 ≤ 75,000
    for (let f = 1; f < CALM_FRAMES; f++) sim.update(1 / 60);
    expect(sim.updateStep).toBeCloseTo(1 / 120, 12);
    sim.update(1 / 60);
    expect(sim.updateStep).toBe(1 / 240);
    // a slow frame again coarsens at once
    sim.update(SLOW_FRAME);
    expect(sim.updateStep).toBeCloseTo(1 / 120, 12);
  });

  it('coarsens only as far as 1/120 s; beyond, it drops time as the default does, reported once', () => {
    const warnings: string[] = [];
    const sim = loaded('coarsen', warnings);
    for (let f = 0; f < 10; f++) sim.update(0.1); // 12 steps of 1/120 s: 172,800 drop updates
    expect(sim.updateStep).toBeCloseTo(COARSEST_STEP, 12);
    expect(sim.droppedSeconds).toBeGreaterThan(0);
    expect(sim.time + sim.droppedSeconds).toBeCloseTo(1, 6);
    expect(warnings.filter((m) => m.startsWith('update: a frame reached the work budget'))).toHaveLength(1);
    // a timeStep already at 1/120 s or longer is never coarsened
    const long = createSimulation({ rainRate: 0, timeStep: 1 / 100 }, { overBudget: 'coarsen', onWarning: () => {} });
    for (let i = 0; i < 14_400; i++) long.addDrop({ u: -0.45 + 0.9 * ((i % 120) / 119), v: 0.05 + 0.4 * (Math.floor(i / 120) / 119), volume: 1e-10 });
    long.update(0.1);
    expect(long.updateStep).toBe(1 / 100);
  });

  it('step() and advance-style stepping take the timeStep parameter whatever update() chose', () => {
    const sim = loaded('coarsen');
    sim.update(SLOW_FRAME);
    const before = sim.time;
    sim.step();
    expect(sim.time - before).toBeCloseTo(1 / 240, 15);
  });

  it('a coarse step is the parameter step doubled: bit for bit the run of timeStep 1/120 s', () => {
    // 1,500 sliding 20 µL drops under rain with a wiper; a budget of 2.5 drop updates per drop:
    // four fine steps of a 1/60 s frame pass it, two coarse ones fit
    const params = { ...REAL_GLASS, seed: 5, rainRate: 10, carSpeed: 50, wiperMode: 'low' as const };
    const coarse = createSimulation(params, { overBudget: 'coarsen', workPerUpdate: 3750, onWarning: () => {} });
    const plain = createSimulation({ ...params, timeStep: 1 / 120 }, { onWarning: () => {} });
    for (const sim of [coarse, plain]) for (let i = 0; i < 1500; i++) sim.addDrop({ u: -0.45 + 0.9 * ((i % 50) / 49), v: 0.05 + 0.4 * (Math.floor(i / 50) / 29), volume: 2e-8 });
    for (let f = 0; f < 30; f++) {
      coarse.update(1 / 60);
      plain.update(1 / 60);
      expect(coarse.updateStep).toBeCloseTo(1 / 120, 12);
    }
    expect(coarse.steps).toBe(60);
    expect(stateDigest(coarse)).toBe(stateDigest(plain));
  });

  it('is deterministic for a given sequence of frame times', () => {
    const frames = [1 / 15, 1 / 60, 1 / 20, 1 / 15, 1 / 144, 1 / 15];
    const a = loaded('coarsen');
    const b = loaded('coarsen');
    a.set('rainRate', 30);
    b.set('rainRate', 30);
    for (let k = 0; k < 60; k++) {
      a.update(frames[k % frames.length]);
      b.update(frames[k % frames.length]);
    }
    expect(a.time).toBe(b.time);
    expect(a.pool.count).toBe(b.pool.count);
    expect(Array.from(a.pool.posV.subarray(0, a.pool.count))).toEqual(Array.from(b.pool.posV.subarray(0, b.pool.count)));
  });

  it('coarse steps draw the rain at the same rate per second: mist impacts as flux × area × time (Poisson, 5 σ)', () => {
    const sim = createSimulation({ rainRate: 30, carSpeed: 60 }, { overBudget: 'coarsen', workPerUpdate: 1, onWarning: () => {} });
    for (let f = 0; f < 300; f++) sim.update(1 / 60); // a budget of 1: every frame wants coarse steps
    expect(sim.updateStep).toBeCloseTo(1 / 120, 12);
    const expected = sim.mist.impactRate * sim.glass.width * sim.glass.height * sim.time;
    expect(expected).toBeGreaterThan(1000);
    expect(Math.abs(sim.budget.mistCount - expected)).toBeLessThan(5 * Math.sqrt(expected));
  });

  it("an unknown overBudget is reported and 'drop' used", () => {
    const warnings: string[] = [];
    const sim = createSimulation({}, { overBudget: 'faster' as never, onWarning: (m) => warnings.push(m) });
    expect(warnings).toContain(`createSimulation: option overBudget must be 'drop' or 'coarsen', got "faster"; using 'drop'`);
    expect(sim.updateStep).toBe(1 / 240);
  });
});
