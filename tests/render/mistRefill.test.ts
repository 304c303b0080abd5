// The rain's own refill rate of the micro-droplet layer (README, "Mist refill"): small impacts per
// area and second from Marshall–Palmer and the normal closing speed (PHYSICS.md), each covering the
// footprint of the hemisphere it becomes. Computed here independently (a fine midpoint sum over
// PHYSICS.md's formulas and Gunn–Kinzer table) and compared with sim.mist.
import { describe, expect, it } from 'vitest';
import { LOOK_SPECS } from '../../src/render/settings';
import { Simulation } from '../../src/sim';
import { presetParams } from '../../src/widget/controller';

const GK_D = [0, 0.2, 0.5, 1.0, 1.4, 2.0, 3.0, 4.0, 5.0, 5.8];
const GK_V = [0, 0.72, 2.06, 4.03, 5.17, 6.49, 8.06, 8.83, 9.09, 9.17];
const fall = (d: number): number => {
  for (let i = 1; i < GK_D.length; i++) if (d <= GK_D[i]) return GK_V[i - 1] + ((d - GK_D[i - 1]) / (GK_D[i] - GK_D[i - 1])) * (GK_V[i] - GK_V[i - 1]);
  return GK_V[GK_V.length - 1];
};

/** Impacts (weight 1) or covered area (weight: footprint, m²) per m² of glass and second, below `top` mm. */
function rate(rainRate: number, kmh: number, tiltDeg: number, dMin: number, top: number, weight: (d: number) => number, bend: number): number {
  const lambda = 4.1 * rainRate ** -0.21; // mm⁻¹
  const u = kmh / 3.6;
  const a = (tiltDeg * Math.PI) / 180;
  const n = 200_000;
  const h = (top - dMin) / n;
  let sum = 0;
  for (let i = 0; i < n; i++) {
    const d = dMin + (i + 0.5) * h;
    sum += 8000 * Math.exp(-lambda * d) * (u * Math.sin(a) + fall(d) * Math.cos(a)) * weight(d);
  }
  return bend * sum * h;
}

describe('the physical refill rate of the mist', () => {
  const footprint = (d: number): number => Math.PI * ((d * 1e-3) / Math.cbrt(4)) ** 2; // hemisphere of the drop's volume
  const bend = Math.sin(0.1) / 0.1; // 1 m glass bent at 5 m: the share of the centre-line flux it catches

  for (const [name, preset] of [['default (8 mm/h, 60 km/h)', 'default'], ['drizzle, parked', 'drizzle-parked'], ['heavy rain, 120 km/h', 'highway-heavy-rain']] as const) {
    it(`${name}: sim.mist.coverageRate is Marshall–Palmer's small impacts × their footprint`, () => {
      const p = presetParams(preset);
      const sim = new Simulation(p);
      const top = Math.min(p.mistDiameter, p.dropDiameterMax);
      const impacts = rate(p.rainRate, p.carSpeed, p.tilt, p.dropDiameterMin, top, () => 1, bend);
      const coverage = rate(p.rainRate, p.carSpeed, p.tilt, p.dropDiameterMin, top, footprint, bend);
      // Simpson's rule over the kinked piecewise-linear fall speed against a fine midpoint sum
      expect(Math.abs(sim.mist.impactRate / impacts - 1)).toBeLessThan(2e-3);
      expect(Math.abs(sim.mist.coverageRate / coverage - 1)).toBeLessThan(2e-3);
      const gain = LOOK_SPECS.mistRefillGain.default;
      console.log(`${name}: ${impacts.toFixed(0)} small impacts /m²/s, coverage rate ${coverage.toExponential(3)} /s: refill time ${(1 / coverage).toFixed(0)} s physical, ${(1 / (gain * coverage)).toFixed(1)} s at the default gain ${gain}`);
    });
  }
});
