import { describe, expect, it } from 'vitest';
import { createSimulation, microliters, SURFACE_TENSION } from '../../src/sim';

const quiet = { onWarning: () => {} };

function kinetic(sim: ReturnType<typeof createSimulation>): number {
  let e = 0;
  for (let i = 0; i < sim.pool.count; i++) e += 0.5 * sim.pool.mass[i] * (sim.pool.velU[i] ** 2 + sim.pool.velV[i] ** 2);
  return e;
}

describe('coalescence (§3.7)', () => {
  it('two touching drops become one: volume exact, momentum conserved, centre of mass, the larger survives', () => {
    const params = { tilt: 0, curvatureRadius: 0, retentionCoefficient: 0, rollingCoefficient: 0 };
    const drops = [
      { u: 0, v: 0.25, volume: microliters(20), velocityU: 0.02 },
      { u: 0.003, v: 0.25, volume: microliters(5), velocityU: -0.1, velocityV: 0.05 },
    ];
    // each drop integrated alone for one step gives the momentum the merge must conserve
    const alone = drops.map((d) => {
      const s = createSimulation(params, { capacity: 2, ...quiet });
      s.addDrop(d);
      s.step();
      return { m: s.pool.mass[0], u: s.pool.posU[0], v: s.pool.posV[0], vu: s.pool.velU[0], vv: s.pool.velV[0] };
    });
    const sim = createSimulation(params, { capacity: 8, ...quiet });
    const big = sim.addDrop(drops[0]);
    sim.addDrop(drops[1]);
    const vol0 = sim.budget.onGlassVolume;
    const e0 = kinetic(sim);
    sim.step();
    expect(sim.pool.count).toBe(1);
    expect(sim.pool.id[0]).toBe(big);
    expect(Math.abs(sim.pool.volume[0] - vol0) / vol0).toBeLessThan(1e-12);
    expect(sim.budget.mergedCount).toBe(1);
    expect(sim.budget.mergedVolume).toBeCloseTo(microliters(5), 20);
    const mt = alone[0].m + alone[1].m;
    expect(sim.pool.velU[0] * mt).toBeCloseTo(alone[0].m * alone[0].vu + alone[1].m * alone[1].vu, 15);
    expect(sim.pool.velV[0] * mt).toBeCloseTo(alone[0].m * alone[0].vv + alone[1].m * alone[1].vv, 15);
    // centre of mass: 4/5 of the way towards the larger drop
    expect(sim.pool.posU[0]).toBeCloseTo((alone[0].m * alone[0].u + alone[1].m * alone[1].u) / mt, 12);
    expect(sim.pool.posU[0]).toBeLessThan(0.0015);
    // merging is inelastic: no kinetic energy created beyond the surface energy released
    const r = (v: number) => Math.cbrt((1.5 * v) / Math.PI);
    const surface = (v: number) => 3 * Math.PI * r(v) ** 2; // cap 2πR² + base πR²
    const released = SURFACE_TENSION * (surface(microliters(20)) + surface(microliters(5)) - surface(microliters(25)));
    expect(released).toBeGreaterThan(0);
    expect(kinetic(sim)).toBeLessThanOrEqual(e0 + released);
    expect(kinetic(sim)).toBeLessThan(e0);
  });

  it('two pinned drops below the critical size that merge above it start to slide (45° ODS)', () => {
    // critical volume at 45° on ODS: 6.1064 µL (tests/sim/pinning.test.ts); 4 + 4 = 8 µL is above it.
    // 4 µL: R = ∛(1.5 · 4e-9/π) = 1.24070 mm; centres 2 mm apart < 2R: they touch
    const sim = createSimulation({ curvatureRadius: 0 }, { capacity: 4, ...quiet });
    const first = sim.addDrop({ u: 0, v: 0.25, volume: microliters(4) });
    sim.addDrop({ u: 0.002, v: 0.25, volume: microliters(4) });
    sim.step();
    expect(sim.pool.count).toBe(1);
    expect(sim.pool.id[0]).toBe(first); // equal volumes: the drop that found the other survives
    expect(sim.pool.posU[0]).toBeCloseTo(0.001, 12); // centre of mass
    expect(sim.pool.velV[0]).toBe(0); // both were at rest
    for (let k = 0; k < 24; k++) sim.step();
    expect(sim.pool.pinned[0]).toBe(0);
    expect(sim.pool.velV[0]).toBeLessThan(0);
    // 3 + 2 = 5 µL stays below it and stays put
    const held = createSimulation({ curvatureRadius: 0 }, { capacity: 4, ...quiet });
    held.addDrop({ u: 0, v: 0.25, volume: microliters(3) });
    held.addDrop({ u: 0.0018, v: 0.25, volume: microliters(2) });
    for (let k = 0; k < 25; k++) held.step();
    expect(held.pool.count).toBe(1);
    expect(held.pool.velV[0]).toBe(0);
    expect(held.pool.pinned[0]).toBe(1);
    // the merged hemisphere's radius: ∛(1.5 · 5e-9/π) = 1.336505 mm
    expect(held.pool.radius[0] * 1e3).toBeCloseTo(1.336505, 5);
  });

  it('many random drops: no contact left after merging, volume conserved to 1e-12, capacity never exceeded', () => {
    const capacity = 3000;
    const sim = createSimulation({ tilt: 0, curvatureRadius: 0, seed: 5 }, { capacity, ...quiet });
    let s = 12345;
    const rand = () => ((s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 4294967296);
    for (let k = 0; k < capacity + 500; k++) {
      sim.addDrop({ u: (rand() - 0.5) * 0.2, v: 0.15 + rand() * 0.2, volume: microliters(0.2 + 3 * rand()) });
    }
    expect(sim.pool.count).toBe(capacity);
    const v0 = sim.budget.onGlassVolume;
    for (let k = 0; k < 20; k++) sim.step();
    expect(sim.budget.mergedCount).toBeGreaterThan(100);
    expect(Math.abs(sim.budget.onGlassVolume - v0) / v0).toBeLessThan(1e-12);
    const p = sim.pool;
    let touching = 0;
    for (let i = 0; i < p.count; i++) {
      for (let j = i + 1; j < p.count; j++) {
        if (Math.hypot(p.posU[i] - p.posU[j], p.posV[i] - p.posV[j]) < p.radius[i] + p.radius[j]) touching++;
      }
    }
    expect(touching).toBe(0);
    expect(p.count).toBeLessThanOrEqual(capacity);
  });

  it('a fast drop sweeping over a pinned one within a step picks it up (no tunnelling)', () => {
    const sim = createSimulation({ curvatureRadius: 0, retentionCoefficient: 0.785 }, { capacity: 4, ...quiet });
    // the fast drop is at v = 0.2115 after 8 steps and 0.2015 after 9: 5 mm from the small drop at
    // both ends, more than the 3.2 mm contact distance, so only the swept test catches it
    sim.addDrop({ u: 0, v: 0.2065, volume: microliters(1) }); // pinned, R ≈ 0.78 mm
    sim.addDrop({ u: 0, v: 0.3, volume: microliters(30), velocityV: -3 }); // ≈ 10 mm per step
    for (let k = 0; k < 12; k++) sim.step();
    expect(sim.budget.mergedCount).toBe(1);
    expect(sim.pool.count).toBe(1);
  });
});
