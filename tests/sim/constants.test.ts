import { describe, expect, it } from 'vitest';
import {
  AIR_DENSITY, AIR_VISCOSITY, CAPILLARY_LENGTH, DEG, GLASS_PRESETS, GRAVITY, GUNN_KINZER_D, GUNN_KINZER_V, MP_N0,
  SURFACE_TENSION, WATER_DENSITY, WATER_REFRACTIVE_INDEX, WATER_VISCOSITY, defaultParams, kmh, microliters,
  mmPerHour, mpLambda, toMicroliters,
} from '../../src/sim';

// Every number here is typed from shared/PHYSICS.md, not read back from the code.
describe('constants (PHYSICS.md, 20 °C, 1 atm, SI)', () => {
  it('water and air properties, gravity and refractive index', () => {
    expect(SURFACE_TENSION).toBe(0.0728); // γ, N/m
    expect(WATER_DENSITY).toBe(998.2); // ρ_w, kg/m³
    expect(WATER_VISCOSITY).toBe(1.002e-3); // μ_w, Pa·s
    expect(AIR_DENSITY).toBe(1.204); // ρ_a, kg/m³
    expect(AIR_VISCOSITY).toBe(1.81e-5); // μ_a, Pa·s
    expect(GRAVITY).toBe(9.81); // g, m/s²
    expect(WATER_REFRACTIVE_INDEX).toBe(1.333);
    // √(0.0728 / (998.2 · 9.81)) = √(0.0728 / 9792.34) = √(7.4344e-6) = 2.7266e-3 m
    expect(Math.abs(CAPILLARY_LENGTH / 2.7266e-3 - 1)).toBeLessThan(1e-4);
  });

  it('unit conversions at the edges: km/h, mm/h, µL, degrees', () => {
    expect(kmh(36)).toBeCloseTo(10, 12); // 36 000 m / 3600 s
    expect(mmPerHour(36)).toBeCloseTo(1e-5, 18); // 0.036 m / 3600 s
    expect(microliters(20)).toBeCloseTo(2e-8, 20); // 1 µL = 1 mm³ = 1e-9 m³
    expect(toMicroliters(2e-8)).toBeCloseTo(20, 9);
    expect(90 * DEG).toBeCloseTo(Math.PI / 2, 15);
  });

  it('Marshall–Palmer: N0 = 8000 m⁻³ mm⁻¹, Λ = 4.1 R^−0.21 mm⁻¹', () => {
    expect(MP_N0).toBe(8000);
    expect(mpLambda(1)).toBeCloseTo(4.1, 12);
    // 10^−0.21 = 0.616595 → 4.1 · 0.616595 = 2.52804
    expect(mpLambda(10)).toBeCloseTo(2.52804, 5);
    // 500^−0.21 = e^(−0.21 · 6.21461) = e^(−1.30507) = 0.271154 → 1.11173
    expect(mpLambda(500)).toBeCloseTo(1.11173, 5);
  });

  it('Gunn & Kinzer (1949) terminal speeds as listed in PHYSICS.md', () => {
    const listed: [number, number][] = [
      [0.2, 0.72], [0.5, 2.06], [1.0, 4.03], [1.4, 5.17], [2.0, 6.49], [3.0, 8.06], [4.0, 8.83], [5.0, 9.09], [5.8, 9.17],
    ];
    // the code's table is the listed data plus the origin (0 mm, 0 m/s)
    expect([...GUNN_KINZER_D]).toEqual([0, ...listed.map(([d]) => d)]);
    expect([...GUNN_KINZER_V]).toEqual([0, ...listed.map(([, v]) => v)]);
  });
});

describe('glass presets and defaults (PHYSICS.md, paper §4.5)', () => {
  // [θ_a min, θ_a max, θ_r min, θ_r max] in degrees from the PHYSICS.md table; "~" read as ±2°,
  // ">" as an open upper end
  const ranges: Record<keyof typeof GLASS_PRESETS, [number, number, number, number]> = {
    untreated: [20, 40, 5, 20],
    silicone: [100, 110, 70, 90],
    fas: [110, 120, 90, 100],
    ods: [103, 107, 88, 92],
    superhydrophobic: [150, 180, 145, 180],
  };

  it.each(Object.keys(ranges) as (keyof typeof GLASS_PRESETS)[])('%s lies in its PHYSICS.md range, θ_r ≤ θ_a', (name) => {
    const { advancingAngle, recedingAngle } = GLASS_PRESETS[name];
    const [aLo, aHi, rLo, rHi] = ranges[name];
    expect(advancingAngle).toBeGreaterThanOrEqual(aLo);
    expect(advancingAngle).toBeLessThanOrEqual(aHi);
    expect(recedingAngle).toBeGreaterThanOrEqual(rLo);
    expect(recedingAngle).toBeLessThanOrEqual(rHi);
    expect(recedingAngle).toBeLessThanOrEqual(advancingAngle);
    if (name === 'superhydrophobic') {
      expect(advancingAngle).toBeGreaterThan(150);
      expect(recedingAngle).toBeGreaterThan(145);
    }
  });

  it('defaults: the paper’s windshield, the experiment’s ODS surface, Carré–Shanahan k, n = ½, hemisphere', () => {
    const p = defaultParams();
    expect([p.tilt, p.glassWidth, p.glassHeight, p.curvatureRadius]).toEqual([45, 1, 0.5, 5]);
    expect([p.advancingAngle, p.recedingAngle]).toEqual([105, 90]);
    expect(p.retentionCoefficient).toBeCloseTo(0.785398, 6); // π/4
    expect(p.boundaryLayerExponent).toBe(0.5);
    expect(p.dropShape).toBe('hemisphere');
    expect(p.mistDiameter).toBe(1); // drizzle ≲ 1 mm is static (§4.2)
  });
});
