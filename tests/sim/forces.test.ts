import { describe, expect, it } from 'vitest';
import {
  AIR_DENSITY, AIR_VISCOSITY, DragTable, SURFACE_TENSION, boundaryLayerFactor, dragCoefficient,
  dragForce, frontalArea, hemisphereRadius, hemisphereVolume, laplacePressure, retentionForce, reynolds,
  rollingResistance, microliters, DEG, CAPILLARY_LENGTH, capGeometry, createSimulation, dropMass,
} from '../../src/sim';

describe('sphere drag coefficient (Morrison 2013)', () => {
  // PHYSICS.md reference values; Morrison's fit is within a few per cent of the standard curve
  it.each([
    [1, 24.7],
    [10, 3.97],
    [100, 1.04],
    [1000, 0.48],
  ])('C_D(%d) ≈ %f within 4 %%', (re, expected) => {
    expect(Math.abs(dragCoefficient(re) - expected) / expected).toBeLessThan(0.04);
  });

  it('approaches Stokes 24/Re at low Re and stays smooth and decreasing up to the drag crisis', () => {
    expect(dragCoefficient(0.1) / (24 / 0.1)).toBeGreaterThan(0.99);
    let prev = Infinity;
    for (let lg = -1; lg <= 5; lg += 0.05) {
      const cd = dragCoefficient(10 ** lg);
      expect(Number.isFinite(cd)).toBe(true);
      expect(cd).toBeLessThan(prev * 1.02); // monotone up to the small Newton-regime bump
      prev = cd;
    }
  });

  it('obeys Stokes, C_D = 24/Re, far below Re 0.1 (no plateau), and gives no drag without flow', () => {
    expect(dragCoefficient(1e-8) / 2.4e9).toBeCloseTo(1, 9);
    expect(dragCoefficient(1e-4) / 2.4e5).toBeCloseTo(1, 4);
    // Stokes drag on the hemisphere: ½ ρ_a (24 μ_a / (ρ_a V 2R)) (π R²/2) V² = 3π μ_a R V
    // R = 1 mm, V = 1e-9 m/s (δ below R: no boundary layer): 3π · 1.81e-5 · 1e-3 · 1e-9 = 1.70588e-16 N
    expect(dragForce(1e-9, 1e-3, 1e-6, 0.5) / 1.70588e-16).toBeCloseTo(1, 5);
    expect(dragForce(0, 1e-3, 2.5e-3, 0.5)).toBe(0);
  });

  it('the lookup table used in the hot loop matches the formula to 0.2 % over Re 0.01 … 1e6', () => {
    const table = new DragTable();
    for (let lg = -2; lg <= 6; lg += 0.013) {
      const re = 10 ** lg;
      expect(Math.abs(table.lookup(re) / dragCoefficient(re) - 1)).toBeLessThan(0.002);
    }
    // below Re 0.1 it is the formula's Stokes branch itself, to the bit
    for (const re of [1e-9, 3.7e-5, 0.002, 0.05, 0.0999]) expect(table.lookup(re)).toBe(dragCoefficient(re));
  });

  it('the lookup is within 0.05 % of Morrison everywhere in Re 0.1 … 1e6, exact at its samples, continuous across them, clamped above 2²⁰', () => {
    const table = new DragTable();
    let worst = 0;
    for (let lg = -1; lg <= 6; lg += 1e-4) {
      const re = 10 ** lg;
      worst = Math.max(worst, Math.abs(table.lookup(re) / dragCoefficient(re) - 1));
    }
    expect(worst).toBeLessThan(5e-4);
    // samples at 2^e (1 + m/64): the table's value there is the formula's, up to the rounding of the fraction
    for (const re of [0.125, 1, 1.5, 3, 1000, 2 ** 10 * (1 + 17 / 64), 65536]) {
      expect(table.lookup(re) / dragCoefficient(re) - 1).toBeCloseTo(0, 12);
    }
    // just below and at an octave's start, and a sample boundary inside one, meet
    for (const edge of [1, 2, 1024, 2 ** 12 * (1 + 5 / 64)]) {
      expect(table.lookup(edge * (1 - 1e-12)) / table.lookup(edge) - 1).toBeCloseTo(0, 9);
    }
    expect(table.lookup(2 ** 20)).toBe(table.lookup(1e9));
    expect(Number.isFinite(table.lookup(Infinity))).toBe(true);
  });
});

describe('drop shape and forces', () => {
  it('hemisphere radius inverts V = (2/3) π R³', () => {
    const r = hemisphereRadius(microliters(20));
    expect(hemisphereVolume(r)).toBeCloseTo(20e-9, 20);
    expect(r * 1e3).toBeCloseTo(2.1216, 3); // (3·20 mm³ / 2π)^(1/3)
    expect(CAPILLARY_LENGTH * 1e3).toBeCloseTo(2.73, 2);
  });

  it('boundary layer (eq. 4): V\' = V (y/δ)^n below δ, V above', () => {
    expect(boundaryLayerFactor(1e-3, 4e-3, 0.5)).toBeCloseTo(0.5, 12);
    expect(boundaryLayerFactor(1e-3, 8e-3, 1 / 3)).toBeCloseTo(0.5, 12);
    expect(boundaryLayerFactor(5e-3, 4e-3, 0.5)).toBe(1);
  });

  it('drag (eq. 3) = ½ ρ_a C_D(Re) S V\'², with S = πR²/2 and Re from V\'', () => {
    const r = 1.5e-3;
    const v = 10;
    const delta = 3e-3;
    const vEff = v * Math.sqrt(r / delta);
    const re = (AIR_DENSITY * vEff * 2 * r) / AIR_VISCOSITY;
    expect(reynolds(vEff, r)).toBeCloseTo(re, 9);
    const expected = 0.5 * AIR_DENSITY * dragCoefficient(re) * (Math.PI * r * r * 0.5) * vEff * vEff;
    expect(dragForce(v, r, delta, 0.5)).toBeCloseTo(expected, 15);
    expect(frontalArea(r)).toBeCloseTo(Math.PI * r * r / 2, 15);
    // by hand: V' = 10 √(1.5/3) = 7.07107 m/s; Re = 1.204 · 7.07107 · 3e-3 / 1.81e-5 = 1411.09;
    // C_D = 24/Re 0.017008 + 2.6(Re/5)/(1+(Re/5)^1.52) 0.138145 + 0.411 term 0.30042 + 0.25 term 0.000352
    //     = 0.45593; S = π (1.5e-3)² / 2 = 3.53429e-6 m²;
    // D = 0.5 · 1.204 · 0.45593 · 3.53429e-6 · 7.07107² = 4.8503e-5 N
    expect(re).toBeCloseTo(1411.09, 1);
    expect(dragCoefficient(re)).toBeCloseTo(0.45593, 4);
    expect(Math.abs(dragForce(v, r, delta, 0.5) / 4.8503e-5 - 1)).toBeLessThan(2e-4);
    // outside the boundary layer (δ = 1 mm < R) V' = V: Re = 1.204 · 10 · 3e-3 / 1.81e-5 = 1995.58
    expect(reynolds(10, r)).toBeCloseTo(1995.58, 1);
  });

  it('retention (corrected eq. 2) with k = π/4 equals Carré & Shanahan (π/2) R γ Δcos', () => {
    const r = 2e-3;
    const ta = 105 * DEG;
    const tr = 90 * DEG;
    const carre = (Math.PI / 2) * r * SURFACE_TENSION * (Math.cos(tr) - Math.cos(ta));
    expect(retentionForce(r, ta, tr, Math.PI / 4)).toBeCloseTo(carre, 15);
    expect(retentionForce(r, ta, tr, 1)).toBeCloseTo(SURFACE_TENSION * 2 * r * (Math.cos(tr) - Math.cos(ta)), 15);
    // ≈ 59 µN for a 2 mm drop on ODS
    expect(retentionForce(r, ta, tr, Math.PI / 4) * 1e6).toBeCloseTo(59.2, 0);
    expect(retentionForce(r, ta, ta, Math.PI / 4)).toBe(0);
    // Furmidge k = 1: 0.0728 · 2 · 2e-3 · (0 − cos 105° = 0.258819) = 7.5368e-5 N; ElSherbini–Jacobi
    // k = 24/π³ = 0.774037: 5.8338e-5 N
    expect(retentionForce(r, ta, tr, 1) * 1e6).toBeCloseTo(75.368, 2);
    expect(retentionForce(r, ta, tr, 24 / Math.PI ** 3) * 1e6).toBeCloseTo(58.338, 2);
  });

  it('rolling resistance (eq. 5) = c μ_w |v| R and Laplace pressure 2γ/R', () => {
    // 100 · 1.002e-3 Pa·s · 0.2 m/s · 1e-3 m = 2.004e-5 N
    expect(rollingResistance(0.2, 1e-3, 100) / 2.004e-5).toBeCloseTo(1, 12);
    expect(laplacePressure(1e-3)).toBeCloseTo(145.6, 6);
    expect(laplacePressure(0.5e-3)).toBeGreaterThan(laplacePressure(1e-3));
  });
});

describe("the simulation's cached drop coefficients", () => {
  // refreshDrop() splits these functions' arithmetic into per-parameter constants times the
  // volume's terms (to call no function with a float): it must still give their values bit for bit
  it.each([
    ['hemisphere', {}],
    ['cap, coated', { dropShape: 'cap' as const }],
    ['cap, untreated (θ_s < 90°)', { dropShape: 'cap' as const, advancingAngle: 40, recedingAngle: 8 }],
    ['cap, thin boundary layer', { dropShape: 'cap' as const, boundaryLayerHeight: 0.4, boundaryLayerExponent: 0.3, retentionCoefficient: 0.9, rollingCoefficient: 120 }],
  ])('equal capGeometry(), retentionForce(), boundaryLayerFactor() and rollingResistance() exactly (%s)', (_name, params) => {
    const sim = createSimulation(params, { onWarning: () => {} });
    const p = sim.params;
    const ts = 0.5 * (p.advancingAngle * DEG + p.recedingAngle * DEG); // as the simulation derives θ_s
    const shape = { contactRadius: 0, footprintRadius: 0, height: 0, frontalArea: 0 };
    for (const ul of [0.001, 0.05, 1, 7.5, 60]) {
      const id = sim.addDrop({ u: 0, v: 0.25, volume: microliters(ul) });
      const i = sim.indexOf(id);
      const vol = sim.pool.volume[i];
      if (p.dropShape === 'cap') capGeometry(vol, ts, shape);
      else {
        const r = hemisphereRadius(vol);
        Object.assign(shape, { contactRadius: r, footprintRadius: r, height: r, frontalArea: frontalArea(r) });
      }
      const s = boundaryLayerFactor(shape.height, p.boundaryLayerHeight * 1e-3, p.boundaryLayerExponent);
      expect(sim.pool.radius[i]).toBe(shape.footprintRadius);
      expect(sim.pool.height[i]).toBe(shape.height);
      expect(sim.pool.mass[i]).toBe(dropMass(vol));
      expect(sim.pool.retention[i]).toBe(retentionForce(shape.contactRadius, p.advancingAngle * DEG, p.recedingAngle * DEG, p.retentionCoefficient));
      expect(sim.pool.windFactor[i]).toBe(s);
      expect(sim.pool.dragFactor[i]).toBe(0.5 * AIR_DENSITY * shape.frontalArea * s * s);
      expect(sim.pool.rolling[i]).toBe(rollingResistance(1, shape.height, p.rollingCoefficient));
      sim.reset();
    }
  });
});
