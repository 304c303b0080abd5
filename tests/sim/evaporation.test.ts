// Evaporation once the rain stops (src/sim/stages/evaporate.ts, docs/physics.md): the rate of Hu &
// Larson's sessile drop (constant angle) with Ranz & Marshall's convection, nothing while it rains,
// small drops first, and the water budget kept.
import { describe, expect, it } from 'vitest';
import { createSimulation, REAL_GLASS } from '../../src/sim';
import { AIR_DENSITY, AIR_VISCOSITY, SATURATED_VAPOUR_DENSITY, VAPOUR_DIFFUSIVITY, WATER_DENSITY } from '../../src/sim/constants';
import { EVAPORATION_EVERY, evaporationAngleFactor } from '../../src/sim/stages/evaporate';

const DEG = Math.PI / 180;

/** dV/dt (m³/s) of a drop of contact radius a (m) at angle θ, humidity H, air speed U (m/s), as the docs write it. */
function expectedRate(a: number, theta: number, humidity: number, air: number): number {
  const f = 0.27 * Math.min(theta, Math.PI / 2) ** 2 + 1.3;
  const sc = AIR_VISCOSITY / AIR_DENSITY / VAPOUR_DIFFUSIVITY;
  const re = (AIR_DENSITY * air * 2 * a) / AIR_VISCOSITY;
  return (Math.PI * a * VAPOUR_DIFFUSIVITY * SATURATED_VAPOUR_DENSITY * (1 - humidity) * f * (1 + 0.3 * Math.sqrt(re) * Math.cbrt(sc))) / WATER_DENSITY;
}

type Sim = ReturnType<typeof createSimulation>;

/** A level glass (nothing runs) holding hemispheres of the given radii (m), dry air at `humidity`. */
function level(radii: number[], humidity: number, carSpeed = 0, rainRate = 0) {
  const sim = createSimulation({ tilt: 0, rainRate, humidity, carSpeed, wiperMode: 'off', seed: 3 });
  const ids = radii.map((r, k) => sim.addDrop({ u: -0.3 + 0.15 * k, v: 0.25, volume: (2 / 3) * Math.PI * r ** 3 }));
  return { sim, ids };
}

/** The drop with this id, or null once it is gone. */
function drop(sim: Sim, id: number): { volume: number; radius: number; index: number } | null {
  for (let i = 0; i < sim.pool.count; i++) {
    if (sim.pool.id[i] === id) return { volume: sim.pool.volume[i], radius: sim.pool.radius[i], index: i };
  }
  return null;
}

describe('evaporation', () => {
  it('f(θ) is Hu & Larson’s 0.27 θ² + 1.30, held at 90° above it', () => {
    expect(evaporationAngleFactor(0)).toBeCloseTo(1.3, 12);
    expect(evaporationAngleFactor(60 * DEG)).toBeCloseTo(0.27 * (Math.PI / 3) ** 2 + 1.3, 12);
    expect(evaporationAngleFactor(150 * DEG)).toBe(evaporationAngleFactor(90 * DEG));
  });

  it('shrinks a drop at the documented rate, parked and at speed', () => {
    for (const carSpeed of [0, 60]) {
      const { sim, ids } = level([0.5e-3], 0.75, carSpeed);
      const before = drop(sim, ids[0])!;
      const windFactor = sim.pool.windFactor[before.index]; // the boundary layer's (h/δ)^n at the drop's height
      const steps = Math.round(EVAPORATION_EVERY / sim.params.timeStep);
      for (let k = 0; k < steps; k++) sim.step();
      const after = drop(sim, ids[0])!;
      // the paper's hemisphere: contact radius = radius, θ the static angle (θ_a + θ_r) / 2
      const theta = ((sim.params.advancingAngle + sim.params.recedingAngle) / 2) * DEG;
      const air = (carSpeed / 3.6) * windFactor;
      const expected = expectedRate(before.radius, theta, 0.75, air) * steps * sim.params.timeStep;
      console.log(`0.5 mm drop at ${carSpeed} km/h: lost ${(before.volume - after.volume).toExponential(4)} m³ in ${EVAPORATION_EVERY} s (expected ${expected.toExponential(4)})`);
      expect((before.volume - after.volume) / expected).toBeCloseTo(1, 9);
    }
  });

  it('takes nothing while it rains, nor from saturated air', () => {
    for (const [humidity, rainRate] of [[0.75, 5], [1, 0]]) {
      const { sim, ids } = level([0.5e-3], humidity, 0, rainRate);
      const volume = drop(sim, ids[0])!.volume;
      for (let k = 0; k < 240; k++) sim.step();
      expect(drop(sim, ids[0])!.volume).toBe(volume);
      expect(sim.budget.evaporatedVolume).toBe(0);
    }
  });

  it('takes the small drops first, each in about its a² lifetime, and keeps the water budget', () => {
    const radii = [0.1e-3, 0.2e-3, 1e-3];
    const { sim, ids } = level(radii, 0.5);
    const gone: Array<number | null> = radii.map(() => null);
    for (let k = 0; k < 240 * 200 && gone.slice(0, 2).includes(null); k++) {
      sim.step();
      ids.forEach((id, j) => {
        if (gone[j] === null && drop(sim, id) === null) gone[j] = sim.time;
      });
    }
    console.log(`lifetimes at 50 % humidity, parked: 0.1 mm ${gone[0]?.toFixed(1)} s, 0.2 mm ${gone[1]?.toFixed(1)} s; the 1 mm drop lost ${(100 * (1 - drop(sim, ids[2])!.volume / ((2 / 3) * Math.PI * 1e-9))).toFixed(1)} %`);
    expect(gone[0]).not.toBeNull();
    expect(gone[1]).not.toBeNull();
    // diffusion-limited at rest: dV/dt ∝ a and V ∝ a³, so the lifetime ∝ a²: four times as long
    expect(gone[1]! / gone[0]!).toBeGreaterThan(3.5);
    expect(gone[1]! / gone[0]!).toBeLessThan(4.5);
    // the lifetime of a hemisphere at this rate: t = ρ_w π a² / (π D c_s (1 − H) f(θ)) (∫ 2π a² da / rate)
    const theta = ((sim.params.advancingAngle + sim.params.recedingAngle) / 2) * DEG;
    const lifetime = (a: number) => (WATER_DENSITY * Math.PI * a * a) / (Math.PI * VAPOUR_DIFFUSIVITY * SATURATED_VAPOUR_DENSITY * 0.5 * evaporationAngleFactor(theta));
    expect(gone[0]! / lifetime(0.1e-3)).toBeGreaterThan(0.9);
    expect(gone[0]! / lifetime(0.1e-3)).toBeLessThan(1.1);
    expect(drop(sim, ids[2])).not.toBeNull();
    const b = sim.budget;
    expect(b.evaporatedCount).toBe(2);
    expect(b.addedVolume + b.rainedVolume).toBeCloseTo(b.onGlassVolume + b.removedVolume, 18);
  });

  it('is part of REAL_GLASS at 75 % humidity', () => {
    expect(REAL_GLASS.humidity).toBe(0.75);
    expect(createSimulation().params.humidity).toBe(1);
  });
});
