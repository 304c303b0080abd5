import { describe, expect, it } from 'vitest';
import { GLASS_PRESETS, createSimulation, criticalVolume, criticalAngle, DEG, GRAVITY, microliters, toMicroliters, type SimParams } from '../../src/sim';

const quiet = { onWarning: () => {} };

/** Slides (true) or stays (false) after 0.5 s at rest on flat glass with no wind. */
function slides(volume: number, params: Partial<SimParams>): boolean {
  const sim = createSimulation({ curvatureRadius: 0, glassHeight: 2, ...params }, { capacity: 4, ...quiet });
  sim.addDrop({ u: 0, v: 1.5, volume });
  for (let k = 0; k < 120; k++) sim.step();
  return sim.pool.posV[0] < 1.5 - 1e-6;
}

/** Smallest sliding volume found by bisection on the simulation, m³. */
function simulatedCriticalVolume(tilt: number): number {
  let lo = microliters(0.1);
  let hi = microliters(200);
  for (let k = 0; k < 30; k++) {
    const mid = Math.sqrt(lo * hi);
    if (slides(mid, { tilt })) hi = mid;
    else lo = mid;
  }
  return Math.sqrt(lo * hi);
}

describe('contact-angle-hysteresis pinning', () => {
  it('a small drop stays on 45° glass with no wind; a large one slides', () => {
    const small = createSimulation({ curvatureRadius: 0 }, { capacity: 2, ...quiet });
    small.addDrop({ u: 0, v: 0.25, volume: microliters(3) });
    for (let k = 0; k < 240; k++) small.step();
    expect(small.pool.posV[0]).toBe(0.25);
    expect(small.pool.pinned[0]).toBe(1);

    const large = createSimulation({ curvatureRadius: 0 }, { capacity: 2, ...quiet });
    large.addDrop({ u: 0, v: 0.45, volume: microliters(30) });
    for (let k = 0; k < 24; k++) large.step();
    expect(large.pool.velV[0]).toBeLessThan(-0.01);
    expect(large.pool.pinned[0]).toBe(0);
  });

  it('the simulated critical volume matches m g sin α = k γ 2R Δcos within 2 % and falls as the tilt rises', () => {
    // by hand, ODS (Δcos = cos 90° − cos 105° = 0.258819), k = π/4: ρ_w (2/3)π R³ g sin α = k γ 2R Δcos
    // ⇒ R² = 3 k γ Δcos / (π ρ_w g sin α) = 3 · 0.785398 · 0.0728 · 0.258819 / (π · 998.2 · 9.81 · sin α)
    //      = 0.0443963 / (30763.5 sin α); at 45°: 2.04094e-6 m², R = 1.42861 mm, V = (2/3)π R³ = 6.1064 µL;
    // V ∝ (sin α)^−3/2: 20° 18.152, 30° 10.270, 60° 4.5052, 80° 3.7152, 90° 3.6309 µL
    const tilts = [20, 30, 45, 60, 80];
    const byHand = [18.152, 10.27, 6.1064, 4.5052, 3.7152];
    const found = tilts.map((t) => simulatedCriticalVolume(t));
    tilts.forEach((t, i) => {
      const analytic = criticalVolume(t * DEG, 105 * DEG, 90 * DEG, Math.PI / 4, GRAVITY);
      expect(Math.abs(toMicroliters(analytic) / byHand[i] - 1)).toBeLessThan(2e-4);
      expect(Math.abs(toMicroliters(found[i]) / byHand[i] - 1)).toBeLessThan(0.02);
    });
    expect(Math.abs(toMicroliters(criticalVolume(90 * DEG, 105 * DEG, 90 * DEG, Math.PI / 4, GRAVITY)) / 3.6309 - 1)).toBeLessThan(2e-4);
    expect(criticalVolume(0, 105 * DEG, 90 * DEG, Math.PI / 4, GRAVITY)).toBe(Infinity);
    for (let i = 1; i < found.length; i++) expect(found[i]).toBeLessThan(found[i - 1]);
    // on ODS at 45° the critical volume is ≈ 6 µL
    expect(toMicroliters(found[2])).toBeGreaterThan(5);
    expect(toMicroliters(found[2])).toBeLessThan(7.5);
  });

  it('with the spherical-cap shape, untreated glass holds the largest drops, superhydrophobic the smallest', () => {
    const critical = (preset: keyof typeof GLASS_PRESETS): number => {
      const { advancingAngle, recedingAngle } = GLASS_PRESETS[preset];
      let lo = microliters(0.01);
      let hi = microliters(2000);
      for (let k = 0; k < 25; k++) {
        const mid = Math.sqrt(lo * hi);
        if (slides(mid, { dropShape: 'cap', advancingAngle, recedingAngle })) hi = mid;
        else lo = mid;
      }
      return toMicroliters(hi);
    };
    const untreated = critical('untreated');
    const fas = critical('fas');
    const superhydrophobic = critical('superhydrophobic');
    expect(superhydrophobic).toBeLessThan(fas);
    expect(fas).toBeLessThan(untreated);
    // a superhydrophobic coating sheds sub-microlitre drops at 45°; FAS holds a few µL
    expect(superhydrophobic).toBeLessThan(1);
    expect(fas).toBeGreaterThan(2);
    // the hemisphere model's sliding angle follows the hysteresis alone
    const ang = (ta: number, tr: number) => criticalAngle(microliters(20), ta * DEG, tr * DEG, Math.PI / 4, GRAVITY) / DEG;
    expect(ang(155, 148)).toBeLessThan(ang(105, 90));
  });
});
