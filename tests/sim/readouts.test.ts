// What a physicist reads out of and does to the glass between steps (issue 23, item 8):
// removeDrop() takes one drop off with the water budget kept, airAt() gives the mean air over the glass.
import { describe, expect, it } from 'vitest';
import { createSimulation, kmh, microliters, type Simulation } from '../../src/sim';

/** |added + rained − on glass − removed| / (added + rained): the budget's invariant (docs/physics.md#water-budget). */
function imbalance(sim: Simulation): number {
  const b = sim.budget;
  const inflow = b.addedVolume + b.rainedVolume;
  return Math.abs(inflow - (b.onGlassVolume + b.removedVolume)) / inflow;
}

describe('removeDrop', () => {
  it('takes the drop off by id, counts it as removed, and the others and the budget stay right', () => {
    const warnings: string[] = [];
    const sim = createSimulation({ rainRate: 0, tilt: 0 }, { onWarning: (m) => warnings.push(m) });
    const ids = [0.1, 0.2, 0.3].map((v, k) => sim.addDrop({ u: 0.1 * k - 0.1, v, volume: microliters(1 + k) }));
    expect(sim.removeDrop(ids[1])).toBe(true);
    expect(sim.pool.count).toBe(2);
    expect(sim.indexOf(ids[1])).toBe(-1);
    expect(sim.getDrop(sim.indexOf(ids[2]))!.volume).toBeCloseTo(microliters(3), 18);
    expect(sim.budget.removedCount).toBe(1);
    expect(sim.budget.removedVolume).toBeCloseTo(microliters(2), 18);
    expect(sim.budget.onGlassCount).toBe(2);
    expect(imbalance(sim)).toBeLessThan(1e-12);
    // the step goes on from there, and the budget the clean-up recounts agrees
    for (let k = 0; k < 10; k++) sim.step();
    expect(sim.pool.count).toBe(2);
    expect(imbalance(sim)).toBeLessThan(1e-12);
    expect(warnings).toEqual([]);
  });

  it('an id not on the glass, or not an id, is a warning and false; nothing changes', () => {
    const warnings: string[] = [];
    const sim = createSimulation({ rainRate: 0 }, { onWarning: (m) => warnings.push(m) });
    const id = sim.addDrop({ u: 0, v: 0.2, volume: microliters(1) });
    for (const bad of [id + 1, 0.5, NaN, 'x' as never]) expect(sim.removeDrop(bad)).toBe(false);
    expect(sim.pool.count).toBe(1);
    expect(sim.budget.removedCount).toBe(0);
    expect(warnings).toHaveLength(4);
    expect(warnings[0]).toBe(`removeDrop: no drop ${id + 1} on the glass`);
    expect(sim.removeDrop(id)).toBe(true);
    expect(sim.removeDrop(id)).toBe(false); // once gone, gone
  });
});

describe('airAt', () => {
  it("the paper's uniform stream: the car's speed up the glass (× airflowFactor) and the crosswind across, everywhere", () => {
    const sim = createSimulation({ carSpeed: 72, crosswind: 18, airflowFactor: 0.8 }, { onWarning: () => {} });
    for (const [u, v] of [[0, 0], [-0.4, 0.3], [0.45, 0.5]]) {
      const [across, up] = sim.airAt(u, v);
      expect(up).toBeCloseTo(kmh(72) * 0.8, 12);
      expect(across).toBeCloseTo(kmh(18), 12);
    }
  });

  it('the windshield model: the air stagnates at the cowl and speeds up to the roof; off the glass the edge, NaN a warning', () => {
    const warnings: string[] = [];
    const sim = createSimulation({ carSpeed: 90, airflowModel: 'windshield' }, { onWarning: (m) => warnings.push(m) });
    const h = sim.glass.height;
    expect(sim.airAt(0, 0)[1]).toBe(0);
    let previous = -1;
    for (let k = 1; k <= 10; k++) {
      const up = sim.airAt(0, (h * k) / 10)[1];
      expect(up).toBeGreaterThan(previous);
      previous = up;
    }
    expect(previous).toBeGreaterThan(kmh(90) * sim.params.airflowFactor); // the roof's speed-up
    expect(sim.airAt(0, 2 * h)).toEqual(sim.airAt(0, h));
    expect(sim.airAt(NaN, 0.1)).toEqual([NaN, NaN]);
    expect(warnings).toEqual(['airAt: (NaN, 0.1) is not a point of finite numbers']);
  });
});

describe('impacts', () => {
  it('logs every impact drawn, mist included, with its place, water, raindrop radius and time', () => {
    const sim = createSimulation({ rainRate: 20, carSpeed: 40, seed: 3 }, { onWarning: () => {} });
    for (let k = 0; k < 60; k++) sim.step(); // a quarter second: within the ring (a second here is 13,598 impacts)
    const b = sim.budget;
    const log = sim.impacts;
    expect(b.lumpedCount).toBe(0);
    // one entry per impact: the drops, the mist and what overflowed
    expect(log.written).toBe(b.rainedCount + b.mistCount + b.overflowCount);
    expect(log.written).toBeGreaterThan(100);
    expect(log.written).toBeLessThan(log.capacity);
    const { dropDiameterMin, dropDiameterMax, mistDiameter } = sim.params;
    let mist = 0;
    let mistWater = 0;
    let previous = 0;
    for (let k = 0; k < log.written; k++) {
      const d = 2000 * log.radius[k]; // mm
      expect(d).toBeGreaterThanOrEqual(dropDiameterMin * (1 - 1e-6));
      expect(d).toBeLessThanOrEqual(dropDiameterMax * (1 + 1e-6));
      // a raindrop's water is its sphere, (π/6) D³ (float32 in the log)
      expect(log.volume[k] / ((Math.PI / 6) * (d * 1e-3) ** 3)).toBeCloseTo(1, 4);
      expect(Math.abs(log.u[k])).toBeLessThanOrEqual(0.5 * sim.glass.width + 1e-6);
      expect(log.v[k]).toBeGreaterThanOrEqual(0);
      expect(log.v[k]).toBeLessThanOrEqual(sim.glass.height + 1e-6);
      expect(log.time[k]).toBeGreaterThanOrEqual(previous);
      previous = log.time[k];
      if (d < mistDiameter) {
        mist++;
        mistWater += log.volume[k];
      }
    }
    expect(mist).toBe(b.mistCount);
    expect(mistWater / b.mistVolume).toBeCloseTo(1, 4);
    sim.reset();
    expect(sim.impacts.written).toBe(0);
  });
});
