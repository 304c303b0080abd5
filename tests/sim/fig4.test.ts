import { describe, expect, it } from 'vitest';
import { accelerationCurve, microliters, zoneBoundaries } from '../../src/sim';

// Paper fig. 3/4 (Hashimoto et al. 2008): a drop on tilted hydrophobic glass under a head wind slides
// down at low wind, stops at intermediate wind and climbs at high wind; larger drops accelerate more.
const winds = Array.from({ length: 81 }, (_, i) => i * 0.25); // 0 … 20 m/s
const sizes = [10, 20, 30, 40].map(microliters);

describe('acceleration vs wind speed (fig. 4)', () => {
  const curves = sizes.map((v) => accelerationCurve({}, v, winds));

  it('shows slide-down, stop and climb zones in that order, without oscillating between them', () => {
    for (const curve of curves) {
      const zone = curve.map((a) => (a < 0 ? -1 : a > 0 ? 1 : 0));
      expect(zone[0]).toBe(-1);
      expect(zone[zone.length - 1]).toBe(1);
      expect(zone).toContain(0);
      for (let i = 1; i < zone.length; i++) expect(zone[i]).toBeGreaterThanOrEqual(zone[i - 1]);
      // in the sliding zone the downhill acceleration decreases as the wind rises
      for (let i = 1; i < curve.length && curve[i] < 0; i++) expect(curve[i]).toBeGreaterThan(curve[i - 1]);
    }
  });

  it('larger drops accelerate more in the sliding zone', () => {
    for (const w of [0, 8, 16]) {
      const i = winds.indexOf(w / 4);
      const accel = curves.map((c) => c[i]);
      for (let k = 1; k < accel.length; k++) expect(accel[k]).toBeLessThan(accel[k - 1]);
    }
  });

  it('with the default parameters the zone boundaries fall near the experiment’s ~7 and ~11 m/s', () => {
    const z = zoneBoundaries({}, microliters(20));
    expect(z.stop).toBeGreaterThan(6);
    expect(z.stop).toBeLessThan(8);
    expect(z.climb).toBeGreaterThan(10);
    expect(z.climb).toBeLessThan(12.5);
    for (const v of sizes) {
      const b = zoneBoundaries({}, v);
      expect(b.stop).toBeGreaterThan(4);
      expect(b.stop).toBeLessThan(b.climb);
      expect(b.climb).toBeLessThan(13.5);
    }
  });
});
