import { describe, expect, it } from 'vitest';
import { airflowProfiles, criticalVolumeSpread, splashSeries } from '../../src/validation/data';

describe('validation data: the mechanisms beyond the paper', () => {
  it('splashing: the simulated mist share follows the threshold’s prediction', () => {
    const mundo = splashSeries(57.7, 20, [0, 100], 0.5);
    // parked at 45° every particle splashes at K_c = 57.7: half the particle volume to the mist
    expect(mundo.predicted[0]).toBeCloseTo(0.5, 6);
    expect(mundo.threshold[0]).toBe(1);
    const smooth = splashSeries(1000, 20, [0, 50, 100], 0.5);
    expect(smooth.predicted[0]).toBe(0); // parked, nothing reaches K = 1000
    expect(smooth.simulated[0]).toBe(0);
    expect(smooth.predicted[1]).toBeGreaterThan(0); // at 50 km/h only the larger drops do
    expect(smooth.predicted[1]).toBeLessThan(0.5);
    expect(smooth.predicted[2]).toBeGreaterThan(smooth.predicted[1]);
    for (const s of [mundo, smooth]) {
      s.speeds.forEach((_, k) => expect(Math.abs(s.simulated[k] - s.predicted[k])).toBeLessThan(0.06));
    }
  });

  it('heterogeneous glass: the histogram of critical volumes and its prediction are both densities around V_c0', () => {
    const h = criticalVolumeSpread(3, 8, 12);
    const width = h.edges[1] - h.edges[0];
    const area = (xs: number[]) => xs.reduce((a, b) => a + b * width, 0);
    expect(area(h.predicted)).toBeGreaterThan(0.97);
    expect(area(h.density)).toBeGreaterThan(0.95);
    expect(h.uniform).toBeCloseTo(6.1, 1); // PHYSICS: ≈ 6.1 µL at 45° on ODS
    const mean = h.simulated.reduce((a, b) => a + b, 0) / h.simulated.length;
    expect(Math.abs(mean / h.uniform - 1)).toBeLessThan(0.25);
  });

  it('airflow: s(v) is 0 at the cowl, A at the roof and 1 at v*', () => {
    const { heights, profiles } = airflowProfiles([30, 45, 60], 1.2);
    for (const p of profiles) {
      expect(p.speed[0]).toBe(0);
      expect(p.speed.at(-1)).toBeCloseTo(1.2, 12);
      expect(p.exponent).toBeCloseTo(Math.PI / (Math.PI - (p.tilt * Math.PI) / 180) - 1, 12);
      expect(heights.length).toBe(p.speed.length);
    }
  });
});
