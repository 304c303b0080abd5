import { describe, expect, it } from 'vitest';
import { CAP_MIN_ANGLE, capGeometry, createSimulation, microliters, type CapGeometry } from '../../src/sim';

const quiet = { onWarning: () => {} };

describe('edge cases of the parameters and the glass', () => {
  it('timeScale 0 freezes the simulation: no steps, no motion, no rain', () => {
    const sim = createSimulation({ timeScale: 0, rainRate: 50, carSpeed: 100 }, { capacity: 16, ...quiet });
    sim.addDrop({ u: 0, v: 0.25, volume: microliters(30) }); // would slide at once
    let steps = 0;
    for (let f = 0; f < 120; f++) steps += sim.update(1 / 60);
    expect(steps).toBe(0);
    expect(sim.time).toBe(0);
    expect([sim.pool.count, sim.pool.posV[0], sim.budget.rainedCount + sim.budget.mistCount]).toEqual([1, 0.25, 0]);
  });

  it('drops keep their birth time: addDrop writes the current time, rain the start of the step it lands in', () => {
    const sim = createSimulation({ rainRate: 50, carSpeed: 0, seed: 4 }, { capacity: 4096, ...quiet });
    for (let k = 0; k < 100; k++) sim.step();
    const t = sim.time;
    const id = sim.addDrop({ u: 0, v: 0.25, volume: microliters(2) });
    const i = sim.indexOf(id);
    expect(sim.pool.born[i]).toBe(t);
    const before = new Set(Array.from(sim.pool.id.subarray(0, sim.pool.count)));
    sim.step();
    let landed = 0;
    for (let k = 0; k < sim.pool.count; k++) {
      if (before.has(sim.pool.id[k])) continue;
      landed++;
      expect(sim.pool.born[k]).toBe(t); // the step began at t; its age is one step
      expect(sim.time - sim.pool.born[k]).toBeCloseTo(1 / 240, 12);
    }
    expect(landed).toBeGreaterThan(0);
    // older drops are older
    expect(Math.min(...Array.from(sim.pool.born.subarray(0, sim.pool.count)))).toBeLessThan(t - 0.1);
  });

  it('a drop exactly on the glass edge is on the glass; it is removed once it moves off', () => {
    const sim = createSimulation({ curvatureRadius: 0 }, { capacity: 8, ...quiet });
    // small (pinned) drops on each edge and corner
    const edges: [number, number][] = [[-0.5, 0.2], [0.5, 0.2], [0, 0], [0, 0.5], [0.5, 0.5]];
    for (const [u, v] of edges) expect(sim.addDrop({ u, v, volume: microliters(1) })).toBeGreaterThan(0);
    // a large drop on the bottom edge slides off at the first step
    sim.addDrop({ u: -0.3, v: 0, volume: microliters(30) });
    sim.step();
    expect(sim.pool.count).toBe(edges.length);
    expect(sim.budget.removedCount).toBe(1);
    for (let k = 0; k < 240; k++) sim.step();
    expect(sim.pool.count).toBe(edges.length);
    // just outside is refused
    expect(sim.addDrop({ u: 0.5 + 1e-12, v: 0.2, volume: microliters(1) })).toBe(-1);
  });

  it('flat (R_c = 0) and the tightest bend (R_c = W/π) are accepted; tighter is refused', () => {
    const sim = createSimulation({}, quiet);
    expect(sim.set('curvatureRadius', 0).ok).toBe(true);
    expect(sim.set('curvatureRadius', 1 / Math.PI).ok).toBe(true);
    expect(sim.set('curvatureRadius', 0.3).ok).toBe(false);
    // a small drop pinned at the side of the tightest bend, where the glass leans 81°, stays there
    sim.addDrop({ u: 0.45, v: 0.25, volume: microliters(1) });
    for (let k = 0; k < 240; k++) sim.step();
    expect([sim.pool.posU[0], sim.pool.posV[0], sim.pool.pinned[0]]).toEqual([0.45, 0.25, 1]);
  });

  it('spherical caps at the extreme static angles stay finite (0° is clamped to 1°, 180° is a sphere)', () => {
    const shape: CapGeometry = { contactRadius: 0, footprintRadius: 0, height: 0, frontalArea: 0 };
    // 1°: 1 − cos θ = 1.52305e-4, ρ = ∛(3 · 3e-9 / (π · 2.99985 · 1.52305e-4²)) = 0.345294 m;
    // contact radius ρ sin 1° = 6.0262 mm, height ρ (1 − cos θ) = 0.052590 mm
    capGeometry(microliters(3), 0, shape);
    expect(shape.contactRadius * 1e3).toBeCloseTo(6.0262, 3);
    expect(shape.height * 1e3).toBeCloseTo(0.05259, 5);
    expect(capGeometry(microliters(3), 0, { ...shape })).toEqual(capGeometry(microliters(3), CAP_MIN_ANGLE, { ...shape }));
    // 180°: a sphere of radius ∛(3V/4π) = 0.894700 mm touching at a point
    capGeometry(microliters(3), Math.PI, shape);
    expect(shape.footprintRadius * 1e3).toBeCloseTo(0.8947, 4);
    expect(shape.height * 1e3).toBeCloseTo(2 * 0.8947, 4);
    expect(shape.contactRadius).toBeLessThan(1e-15);
    for (const angle of [0, 180]) {
      const sim = createSimulation({ dropShape: 'cap', advancingAngle: angle, recedingAngle: angle }, { capacity: 4, onWarning: (m) => { throw new Error(m); } });
      sim.addDrop({ u: 0, v: 0.25, volume: microliters(3) });
      for (let k = 0; k < 24; k++) sim.step();
      expect(sim.pool.count).toBe(1);
      expect(Number.isFinite(sim.pool.radius[0] + sim.pool.posV[0] + sim.pool.velV[0])).toBe(true);
    }
  });
});
