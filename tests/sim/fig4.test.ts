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

  it('the zone boundaries are where drag = m g sin α ∓ F_ret, solved by hand from PHYSICS.md', () => {
    // 20 µL on 45° ODS glass, δ = 2.5 mm, n = ½: R = ∛(1.5 · 20e-9/π) = 2.12157 mm, m = 1.99640e-5 kg,
    // m g sin α = 1.38485e-4 N, F_ret = 0.785398 · 0.0728 · 2 · 2.12157e-3 · 0.258819 = 6.27920e-5 N,
    // s = (2.12157/2.5)^½ = 0.921210, S = π R²/2 = 7.07024e-6 m².
    // stop at V = 6.8968 m/s: V' = 6.35340, Re = 1.204 · 6.35340 · 4.24314e-3 / 1.81e-5 = 1793.25,
    //   C_D(1793.3) = 0.44056, D = 0.602 · 0.44056 · 7.07024e-6 · 6.35340² = 7.5693e-5 N = m g sin α − F_ret
    // climb at V = 11.570 m/s: V' = 10.6583, Re = 3008.3, C_D = 0.41629,
    //   D = 0.602 · 0.41629 · 7.07024e-6 · 10.6583² = 2.0128e-4 N = m g sin α + F_ret
    // level glass (tilt 0), the drop depins at V = 6.2388 m/s: V' = 5.74726, Re = 1622.2, C_D = 0.44663,
    //   D = 0.602 · 0.44663 · 7.07024e-6 · 5.74726² = 6.2792e-5 N = F_ret
    // the same balance for the other sizes (R 1.68389, 2.42859, 2.67301 mm; 40 µL is above δ: s = 1):
    //   10 µL 4.6388 / 12.414, 30 µL 7.6838 / 11.213, 40 µL 8.3839 / 11.382 m/s
    const byHand: [number, number, number][] = [[10, 4.6388, 12.414], [20, 6.8968, 11.57], [30, 7.6838, 11.213], [40, 8.3839, 11.382]];
    for (const [ul, stop, climb] of byHand) {
      const z = zoneBoundaries({}, microliters(ul));
      expect(Math.abs(z.stop / stop - 1)).toBeLessThan(1e-3);
      expect(Math.abs(z.climb / climb - 1)).toBeLessThan(1e-3);
    }
    const level = zoneBoundaries({ tilt: 0 }, microliters(20));
    expect(level.stop).toBe(0);
    expect(Math.abs(level.climb / 6.2388 - 1)).toBeLessThan(1e-3);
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
