import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { createSimulation, criticalVolume, Random, REAL_GLASS, type SimParams, type Simulation } from '../../src/sim';
import { paperDigests } from './paperRun';

const quiet = { onWarning: () => {} };
const create = (params: Record<string, unknown>) => createSimulation(params as Partial<SimParams>, quiet);
const fixture = JSON.parse(readFileSync(new URL('../fixtures/paper-state.json', import.meta.url), 'utf8')) as { digests: string[] };

describe('mechanisms beyond the paper, switched off', () => {
  it('reproduce the state of the paper’s step from before they were hooked in, bit for bit', () => {
    const off: Partial<SimParams> = { contactAngleSpread: 0, airflowModel: 'uniform', turbulenceIntensity: 0, splash: 'off', wetTrails: 'off', detachment: 'off', pearling: 'off' };
    expect(paperDigests(create, off)).toEqual(fixture.digests);
    // their own parameters change nothing while they are off
    expect(paperDigests(create, { ...off, contactCorrelationLength: 12, roofSpeedup: 2, pillarSpill: 1, turbulenceLength: 0.5, splashThreshold: 5, wetDryingTime: 3, wetRetention: 0, wetRecedingLimit: 90, pearlingLogRatio: 2, pearlingTailWidth: 1, trafficVehicleArea: 10, roadFilmDepth: 3 })).toEqual(fixture.digests);
  });

  it('switched on, each changes the state', () => {
    const offRun = paperDigests(create, {}, 300);
    for (const [name, value] of Object.entries(REAL_GLASS)) {
      const on = paperDigests(create, { [name]: value }, 300);
      // wet trails and pearls only act on untreated glass (the second run: coated glass pearls above
      // 4.4 m/s), detachment only at high lateral speed
      // (evaporation acts once the rain stops, and these runs rain throughout: tests/sim/evaporation.test.ts)
      if (name === 'humidity') expect(on).toEqual(offRun);
      else if (name === 'wetTrails' || name === 'pearling') expect(on[1]).not.toEqual(offRun[1]);
      else if (name !== 'detachment') expect(on[0]).not.toEqual(offRun[0]);
    }
  });
});

const DEG = Math.PI / 180;
const UL = 1e-9;

describe('heterogeneous glass', () => {
  const glass: Partial<SimParams> = { tilt: 45, curvatureRadius: 0, advancingAngle: 105, recedingAngle: 90, contactCorrelationLength: 5 };

  /** The smallest volume (m³) that slides from rest at (u, v), by bisection on one step of the simulation. */
  function criticalVolumeAt(sim: Simulation, u: number, v: number): number {
    let lo = 0.2 * UL;
    let hi = 60 * UL;
    for (let k = 0; k < 22; k++) {
      const mid = Math.sqrt(lo * hi);
      sim.reset();
      sim.addDrop({ u, v, volume: mid });
      sim.step();
      if (sim.pool.pinned[0] === 0) hi = mid;
      else lo = mid;
    }
    return Math.sqrt(lo * hi);
  }

  it('drops of one size depin at different places: the spread of critical volumes matches the field’s statistics', () => {
    const sigma = 3;
    const sim = createSimulation({ ...glass, contactAngleSpread: sigma }, quiet);
    const positions: [number, number][] = [];
    for (let a = 0; a < 14; a++) for (let b = 0; b < 14; b++) positions.push([-0.13 + 0.02 * a, 0.05 + 0.02 * b]); // 4ℓ apart
    const simulated = positions.map(([u, v]) => criticalVolumeAt(sim, u, v));
    // independently: V_c = V_c0 (Δcos / Δcos0)^(3/2) (R² ∝ Δcos at m g sin α = k γ 2R Δcos), with
    // Δcos = cos(θ_r + σ ξ_r) − cos(θ_a + σ ξ_a), ξ independent standard normals
    const vc0 = criticalVolume(45 * DEG, 105 * DEG, 90 * DEG, Math.PI / 4, 9.81);
    const d0 = Math.cos(90 * DEG) - Math.cos(105 * DEG);
    const rng = new Random(99);
    const gauss = () => Math.sqrt(-2 * Math.log(rng.nextOpen())) * Math.cos(2 * Math.PI * rng.next());
    const predicted: number[] = [];
    for (let k = 0; k < 200_000; k++) {
      const d = Math.cos((90 + sigma * gauss()) * DEG) - Math.cos((105 + sigma * gauss()) * DEG);
      predicted.push(vc0 * Math.max(d / d0, 0) ** 1.5);
    }
    const stats = (xs: number[]) => {
      const m = xs.reduce((a, b) => a + b, 0) / xs.length;
      return { mean: m, sd: Math.sqrt(xs.reduce((a, b) => a + (b - m) ** 2, 0) / (xs.length - 1)) };
    };
    const s = stats(simulated);
    const p = stats(predicted);
    // 196 independent positions: the sample mean is within 3 SE (3 × 0.42/14 ≈ 9 %) and the SD within 20 %
    expect(p.sd / p.mean).toBeGreaterThan(0.35); // a 3° spread is a ±40 % spread of critical volumes
    expect(Math.abs(s.mean - p.mean) / p.mean).toBeLessThan(0.09);
    expect(s.sd / p.sd).toBeGreaterThan(0.8);
    expect(s.sd / p.sd).toBeLessThan(1.2);
    // and position by position the simulation follows the field under the drop: the drop slides
    // once |m g + γ π R² ∇cos θ_s| exceeds k γ 2R (cos θ_r(rear) − cos θ_a(front)), front and rear
    // along that force; ∇cos θ_s here by finite differences of the angles (not the field's own)
    const field = sim.contactField;
    const h = 0.6e-3;
    const cosS = (u: number, v: number) => { const a = field.anglesAt(u, v); return Math.cos(0.5 * (a.advancing + a.receding)); };
    const slides = (u: number, v: number, volume: number): boolean => {
      const r = Math.cbrt((1.5 * volume) / Math.PI);
      const pull = 0.0728 * Math.PI * r * r;
      const fu = (pull * (cosS(u + h, v) - cosS(u - h, v))) / (2 * h);
      const fv = -998.2 * volume * 9.81 * Math.sin(45 * DEG) + (pull * (cosS(u, v + h) - cosS(u, v - h))) / (2 * h);
      const f = Math.hypot(fu, fv);
      const d = Math.cos(field.anglesAt(u - (r * fu) / f, v - (r * fv) / f).receding) - Math.cos(field.anglesAt(u + (r * fu) / f, v + (r * fv) / f).advancing);
      return f > (Math.PI / 4) * 0.0728 * 2 * r * Math.max(d, 0);
    };
    const errors = positions.map(([u, v], k) => {
      let lo = 0.2 * UL;
      let hi = 60 * UL;
      for (let j = 0; j < 40; j++) {
        const mid = Math.sqrt(lo * hi);
        if (slides(u, v, mid)) hi = mid;
        else lo = mid;
      }
      return Math.abs(simulated[k] / lo - 1);
    }).sort((a, b) => a - b);
    // bilinear gradients on a lattice of ℓ/4 against finite differences: a few per cent
    expect(errors[Math.floor(0.9 * errors.length)]).toBeLessThan(0.03);
    // uniform glass: every position gives the paper's critical volume
    const uniform = createSimulation(glass, quiet);
    for (const [u, v] of positions.slice(0, 5)) expect(criticalVolumeAt(uniform, u, v) / vc0).toBeCloseTo(1, 2);
  });

  it('paths wander: the lateral RMS deviation of sliding drops grows with the amplitude and is 0 at 0', () => {
    const rms = (sigma: number): number => {
      const sim = createSimulation({ ...glass, glassWidth: 0.3, glassHeight: 1.5, contactAngleSpread: sigma }, quiet);
      const starts = [-0.105, -0.075, -0.045, -0.015, 0.015, 0.045, 0.075, 0.105];
      for (const u of starts) sim.addDrop({ u, v: 1.45, volume: 30 * UL });
      let sum = 0;
      let n = 0;
      for (let k = 0; k < 240 * 6 && sim.pool.count > 0; k++) {
        sim.step();
        for (let i = 0; i < sim.pool.count; i++) {
          const u0 = starts[sim.pool.id[i] - 1];
          sum += (sim.pool.posU[i] - u0) ** 2;
          n++;
        }
      }
      expect(sim.budget.mergedCount).toBe(0);
      return Math.sqrt(sum / n);
    };
    const r0 = rms(0);
    const r1 = rms(1.5);
    const r2 = rms(3);
    const r3 = rms(6);
    expect(r0).toBe(0);
    expect(r1).toBeGreaterThan(0);
    expect(r2).toBeGreaterThan(r1);
    expect(r3).toBeGreaterThan(r2);
    expect(r3).toBeGreaterThan(1e-4); // a tenth of a millimetre at least: visible meandering
  });
});
