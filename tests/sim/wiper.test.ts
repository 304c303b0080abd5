import { describe, expect, it } from 'vitest';
import { WIPER_CYCLE_SECONDS, createSimulation, microliters, DEG } from '../../src/sim';

const quiet = { onWarning: () => {} };

describe('wiper', () => {
  it('low and high modes run at their cycle rates; off parks; intermittent pauses between cycles', () => {
    for (const mode of ['low', 'high'] as const) {
      const sim = createSimulation({ wiperMode: mode }, quiet);
      const seconds = 10;
      for (let k = 0; k < seconds * 240; k++) sim.step();
      const cycles = sim.wiper.strokes / 2;
      expect(Math.abs(cycles - seconds / WIPER_CYCLE_SECONDS[mode])).toBeLessThanOrEqual(1);
    }
    const inter = createSimulation({ wiperMode: 'intermittent', wiperInterval: 4 }, quiet);
    for (let k = 0; k < 10 * 240; k++) inter.step();
    // each cycle takes 1.33 s + 4 s pause: two cycles started in 10 s
    expect(inter.wiper.strokes).toBeGreaterThanOrEqual(3);
    expect(inter.wiper.strokes).toBeLessThanOrEqual(4);
    const off = createSimulation({}, quiet);
    for (let k = 0; k < 240; k++) off.step();
    expect(off.wiper.angle).toBe(off.params.wiperParkAngle * DEG);
    expect(off.wiper.strokes).toBe(0);
  });

  it('parked and off, a step changes nothing; a write to an angle or the mode takes effect at the next step', () => {
    const sim = createSimulation({}, quiet);
    const w = sim.wiper;
    const park = sim.params.wiperParkAngle * DEG;
    for (let k = 0; k < 3; k++) sim.step(); // idle from here: step() returns at once
    const idle = [w.angle, w.previousAngle, w.angularVelocity, w.strokes, w.pushing];
    sim.step();
    expect([w.angle, w.previousAngle, w.angularVelocity, w.strokes, w.pushing]).toEqual(idle);
    expect(idle).toEqual([park, park, 0, 0, false]);
    // an angle written from outside (the renderer's tests draw the blade so) is parked again as before
    w.angle = Math.PI / 3;
    expect(w.pushing).toBe(true);
    sim.step();
    expect([w.angle, w.previousAngle]).toEqual([park, Math.PI / 3]);
    sim.step();
    expect([w.angle, w.previousAngle, w.pushing]).toEqual([park, park, false]);
    // a mode set while idle starts a stroke
    sim.set('wiperMode', 'high');
    sim.step();
    expect(w.angle).toBeGreaterThan(park);
    expect(w.angularVelocity).toBeGreaterThan(0);
  });

  it('switched off mid-stroke, the blade finishes its cycle and parks', () => {
    const sim = createSimulation({ wiperMode: 'high' }, quiet);
    for (let k = 0; k < 60; k++) sim.step();
    sim.set('wiperMode', 'off');
    expect(sim.wiper.angle).toBeGreaterThan(sim.params.wiperParkAngle * DEG + 0.1);
    for (let k = 0; k < 480; k++) sim.step();
    expect(sim.wiper.angle).toBeCloseTo(sim.params.wiperParkAngle * DEG, 12);
  });

  it('a stroke clears the swept region of drops, pushes them to its end and reports the swept sector', () => {
    const sim = createSimulation({ wiperMode: 'low', curvatureRadius: 0, seed: 2 }, { capacity: 5000, ...quiet });
    const w = sim.wiper;
    let s = 99;
    const rand = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296);
    for (let k = 0; k < 600; k++) sim.addDrop({ u: (rand() - 0.5) * 0.9, v: 0.05 + rand() * 0.4, volume: microliters(0.5 + rand()) });
    const inSweptRegion = (u: number, v: number, margin: number) => {
      const r = Math.hypot(u - w.pivotU, v - w.pivotV);
      const a = Math.atan2(v - w.pivotV, u - w.pivotU);
      return r > w.innerRadius + margin && r < w.outerRadius - margin && a > w.parkAngle + 0.15 && a < w.parkAngle + w.sweep - 0.15;
    };
    let before = 0;
    for (let i = 0; i < sim.pool.count; i++) if (inSweptRegion(sim.pool.posU[i], sim.pool.posV[i], 0.01)) before++;
    expect(before).toBeGreaterThan(100);
    const volume0 = sim.budget.onGlassVolume;
    // one full cycle (out and back)
    const steps = Math.round((WIPER_CYCLE_SECONDS.low * 240) / 2);
    let swept = { from: Infinity, to: -Infinity };
    for (let k = 0; k < steps; k++) {
      sim.step();
      swept = { from: Math.min(swept.from, w.sweptFrom), to: Math.max(swept.to, w.sweptTo) };
      w.consumeSweep();
    }
    // the out stroke is over: the whole sector has been reported as swept
    expect(swept.from).toBeCloseTo(w.parkAngle, 2);
    expect(swept.to).toBeCloseTo(w.parkAngle + w.sweep, 2);
    let after = 0;
    for (let i = 0; i < sim.pool.count; i++) if (inSweptRegion(sim.pool.posU[i], sim.pool.posV[i], 0.01)) after++;
    expect(after).toBe(0);
    // the pushed water piled up into merged drops at the end of the stroke, nothing was lost
    expect(sim.budget.mergedCount).toBeGreaterThan(50);
    const b = sim.budget;
    expect(Math.abs(b.onGlassVolume + b.removedVolume - volume0) / volume0).toBeLessThan(1e-12);
    // and the blade releases them: none is still carried once it reverses
    for (let k = 0; k < 10; k++) sim.step();
    let carried = 0;
    for (let i = 0; i < sim.pool.count; i++) carried += sim.pool.wiped[i];
    expect(carried).toBe(0);
  });
});
