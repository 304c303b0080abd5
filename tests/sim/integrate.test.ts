import { describe, expect, it } from 'vitest';
import { createSimulation, microliters, type SimParams } from '../../src/sim';

// The integration stage against numbers worked out by hand from PHYSICS.md (constants: γ 0.0728 N/m,
// ρ_w 998.2 kg/m³, μ_w 1.002e-3 Pa·s, μ_a 1.81e-5 Pa·s, g 9.81 m/s²; ODS Δcos = cos 90° − cos 105° =
// 0.258819; k = π/4 = 0.785398; c_roll = 100; dt = 1/240 s). One step from rest in still air has
// no drag (the relative air speed is 0), so v₁ = dt (F − F_ret) / m / (1 + dt c_roll μ_w R / m).
const quiet = { onWarning: () => {} };
const dt = 1 / 240;

function oneDrop(params: Partial<SimParams>, drop: { u: number; v: number; volume: number; velocityU?: number; velocityV?: number }) {
  const sim = createSimulation({ curvatureRadius: 0, ...params }, { capacity: 4, ...quiet });
  sim.addDrop(drop);
  return sim;
}

describe('integration of the forces (hand-computed first steps)', () => {
  it('a 30 µL drop on 45° ODS glass: gravity − retention, damped by rolling resistance', () => {
    // R = ∛(1.5 · 30e-9 / π) = 2.42859e-3 m; m = 998.2 · 30e-9 = 2.99460e-5 kg
    // F_ret = 0.785398 · 0.0728 · 2 · 2.42859e-3 · 0.258819 = 7.18790e-5 N
    // m g sin 45° = 2.99460e-5 · 9.81 · 0.707107 = 2.07727e-4 N > F_ret: it slides
    // a₀ = (2.07727e-4 − 7.18790e-5) / 2.99460e-5 = 4.53643 m/s²
    // c_roll μ_w R = 100 · 1.002e-3 · 2.42859e-3 = 2.43345e-4 kg/s; dt/m · that = 0.0338600
    // v₁ = (4.53643 / 240) / 1.0338600 = 0.0182828 m/s down the slope
    const sim = oneDrop({}, { u: 0, v: 0.25, volume: microliters(30) });
    expect(sim.pool.retention[0] / 7.1879e-5).toBeCloseTo(1, 4);
    sim.step();
    expect(sim.pool.velV[0] / -0.0182828).toBeCloseTo(1, 4);
    expect(sim.pool.velU[0]).toBe(0);
    expect(sim.pool.posV[0]).toBeCloseTo(0.25 - 0.0182828 * dt, 9);
  });

  it('gravity on the bent glass: g_u = g sin(u/R_c) cos α, g_v = −g sin α (no hysteresis, no rolling)', () => {
    const free = { advancingAngle: 90, recedingAngle: 90, rollingCoefficient: 0 };
    // horizontal glass bent with R_c = 5 m, drop at u = 0.3 m: g sin 0.06 = 9.81 · 0.05996401 = 0.5882469 m/s²
    const bent = oneDrop({ ...free, tilt: 0, curvatureRadius: 5 }, { u: 0.3, v: 0.25, volume: microliters(10) });
    bent.step();
    expect(bent.pool.velU[0] / (0.5882469 * dt)).toBeCloseTo(1, 6);
    expect(bent.pool.velV[0]).toBe(0);
    // tightest bend R_c = W/π = 0.318310 m at 45°, u = 0.45 m: φ = 0.45π (81°), sin φ = 0.987688;
    // g_u = 9.81 · 0.987688 · 0.707107 = 6.85132, g_v = −9.81 · 0.707107 = −6.93672 m/s²
    const tight = oneDrop({ ...free, tilt: 45, curvatureRadius: 1 / Math.PI }, { u: 0.45, v: 0.25, volume: microliters(10) });
    tight.step();
    expect(tight.pool.velU[0] / (6.85132 * dt)).toBeCloseTo(1, 5);
    expect(tight.pool.velV[0] / (-6.93672 * dt)).toBeCloseTo(1, 5);
    // vertical flat glass: free fall along the glass, −9.81 / 240 = −0.040875 m/s
    const vertical = oneDrop({ ...free, tilt: 90 }, { u: 0, v: 0.25, volume: microliters(10) });
    vertical.step();
    expect(vertical.pool.velV[0]).toBeCloseTo(-0.040875, 12);
    expect(vertical.pool.velU[0]).toBe(0);
    // horizontal flat glass, still air: nothing drives the drop, even with no hysteresis
    const level = oneDrop({ ...free, tilt: 0 }, { u: 0, v: 0.25, volume: microliters(10) });
    for (let k = 0; k < 240; k++) level.step();
    expect([level.pool.posU[0], level.pool.posV[0], level.pool.velU[0], level.pool.velV[0]]).toEqual([0, 0.25, 0, 0]);
  });

  it('θ_r = θ_a (no hysteresis): even a 0.01 µL drop slides at once, at the speed rolling resistance allows', () => {
    // R = ∛(1.5e-11/π) = 1.68389e-4 m, m = 9.982e-9 kg; c_roll μ_w R = 1.68726e-5 kg/s, dt/m · that = 7.04292
    // v₁ = (9.81 · 0.707107 / 240) / 8.04292 = 3.59359e-3 m/s; terminal m g sin α / (c μ_w R) = 4.10384e-3 m/s
    const sim = oneDrop({ advancingAngle: 100, recedingAngle: 100 }, { u: 0, v: 0.25, volume: microliters(0.01) });
    sim.step();
    expect(sim.pool.velV[0] / -3.59359e-3).toBeCloseTo(1, 4);
    for (let k = 0; k < 240; k++) sim.step();
    // the drag of still air on a drop this slow is a ~1e-4 correction
    expect(sim.pool.velV[0] / -4.10384e-3).toBeCloseTo(1, 2);
  });

  it('a 1e-3 mm drop in a 100 km/h wind: Stokes drag in the boundary layer against rolling resistance', () => {
    // h = 1e-6 m, V = (2/3)π h³ = 2.09440e-18 m³, m = 2.09063e-15 kg; s = (h/δ)^½ = (1e-6/2.5e-3)^½ = 0.02
    // Stokes (C_D = 24/Re, S = πh²/2): D = 3π μ_a h s (V_air − v) → k_D = 3π · 1.81e-5 · 1e-6 · 0.02 = 3.41177e-12 kg/s
    // c_roll μ_w h = 1.002e-7 kg/s; m g sin 45° = 1.45024e-14 N; V_air = 27.7778 m/s
    // terminal v = (k_D V_air − m g sin α) / (k_D + c μ_w h) = (9.47716e-11 − 1.45024e-14) / 1.00203e-7 = 9.4565e-4 m/s
    const r = 1e-6;
    const volume = (2 / 3) * Math.PI * r ** 3;
    const sim = oneDrop({ carSpeed: 100, advancingAngle: 100, recedingAngle: 100 }, { u: 0, v: 0.25, volume });
    for (let k = 0; k < 240; k++) sim.step();
    expect(sim.pool.velV[0] / 9.4565e-4).toBeCloseTo(1, 3);
    // on the ODS surface the same drop never moves: 2e-11 N of drag against 3.3e-11 N of retention
    const held = oneDrop({ carSpeed: 100 }, { u: 0, v: 0.25, volume });
    for (let k = 0; k < 240; k++) held.step();
    expect([held.pool.posV[0], held.pool.velV[0], held.pool.pinned[0]]).toEqual([0.25, 0, 1]);
  });
});

describe('static and kinetic friction', () => {
  it('a pinned drop stays exactly in place just below its depinning wind; just above it moves', () => {
    // 20 µL on level ODS glass: F_ret = 0.785398 · 0.0728 · 2 · 2.12157e-3 · 0.258819 = 6.27920e-5 N;
    // the drag balances it at 6.2388 m/s (tests/sim/fig4.test.ts shows the arithmetic)
    const at = (wind: number) => {
      const sim = oneDrop({ tilt: 0, carSpeed: wind * 3.6 }, { u: 0, v: 0.25, volume: microliters(20) });
      for (let k = 0; k < 240; k++) sim.step();
      return sim;
    };
    const below = at(6.2388 * 0.995);
    expect([below.pool.posV[0], below.pool.velV[0], below.pool.pinned[0]]).toEqual([0.25, 0, 1]);
    const above = at(6.2388 * 1.005);
    expect(above.pool.posV[0]).toBeGreaterThan(0.25);
    expect(above.pool.pinned[0]).toBe(0);
  });

  it('retention only brakes: a drop pushed across level glass slows every step, never turns, then stays pinned', () => {
    const sim = oneDrop({ tilt: 0 }, { u: 0, v: 0.25, volume: microliters(10), velocityU: 0.3, velocityV: 0.1 });
    let speed = Math.hypot(0.3, 0.1);
    for (let k = 0; k < 240; k++) {
      sim.step();
      const vu = sim.pool.velU[0];
      const vv = sim.pool.velV[0];
      const s = Math.hypot(vu, vv);
      expect(s).toBeLessThanOrEqual(speed);
      expect(vu * 0.3 + vv * 0.1).toBeGreaterThanOrEqual(0); // never reversed
      expect(vu * 0.1 - vv * 0.3).toBeCloseTo(0, 15); // nor turned: braking is along the motion
      speed = s;
    }
    expect(speed).toBe(0);
    expect(sim.pool.pinned[0]).toBe(1);
    // it stopped where the braking work used up the kinetic energy: ½ m v² = (F_ret + rolling) · d,
    // so d < ½ m v² / F_ret; 10 µL: m = 9.982e-6 kg, R = 1.68389e-3 m,
    // F_ret = 0.785398 · 0.0728 · 2 · 1.68389e-3 · 0.258819 = 4.98381e-5 N: d < 0.5 · 9.982e-6 · 0.1 / 4.98381e-5 = 0.010014 m
    const d = Math.hypot(sim.pool.posU[0], sim.pool.posV[0] - 0.25);
    expect(d).toBeGreaterThan(0);
    expect(d).toBeLessThan(0.010014);
  });

  it('a drop thrown up the slope stops and stays if it is below the critical size, slides back if above', () => {
    // 3 µL < 6.11 µL (critical at 45°): after stopping it stays pinned and never moves down
    const small = oneDrop({}, { u: 0, v: 0.25, volume: microliters(3), velocityV: 0.2 });
    let top = 0.25;
    for (let k = 0; k < 240; k++) {
      small.step();
      expect(small.pool.posV[0]).toBeGreaterThanOrEqual(top);
      top = small.pool.posV[0];
    }
    expect(small.pool.pinned[0]).toBe(1);
    expect(top).toBeGreaterThan(0.25);
    // 30 µL > critical: it climbs, stops, and slides back down past where it started
    const large = oneDrop({}, { u: 0, v: 0.25, volume: microliters(30), velocityV: 0.2 });
    for (let k = 0; k < 240; k++) large.step();
    expect(large.pool.velV[0]).toBeLessThan(0);
    expect(large.pool.posV[0]).toBeLessThan(0.25);
  });
});
