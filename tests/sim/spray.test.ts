import { describe, expect, it } from 'vitest';
import { createSimulation, meanBendCosine, SPRAY_DIAMETER, sprayDeposition, type SimParams } from '../../src/sim';

const quiet = { onWarning: () => {} };
const create = (params: Partial<SimParams>) => createSimulation(params, quiet);

describe('spray from the traffic ahead', () => {
  it('deposits q = η ε h W U sin α exp(−x v_s/(U √A)) / (√A + x)², worked out by hand', () => {
    // a car (A = 2.5 m², √A = 1.58114 m, W = 0.25 √A = 0.395285 m) 20 m ahead at 30 m/s on a 0.5 mm film, 45° glass:
    // 0.5 · 0.1 · 5e-4 · 0.395285 · 30 · 0.707107 · exp(−20 · 0.72 / (30 · 1.58114)) / 21.58114²
    // = 2.09652e-4 · 0.738084 / 465.7456 = 3.32250e-7 m/s (1.196 mm/h)
    expect(sprayDeposition(20, 2.5, 5e-4, 30, Math.PI / 4) / 3.3225e-7).toBeCloseTo(1, 4);
    // closer is wetter (4.04× at 10 m), a truck's wake is wetter at a distance (10 m²: 2.02× at 20 m)
    expect(sprayDeposition(10, 2.5, 5e-4, 30, Math.PI / 4) / sprayDeposition(20, 2.5, 5e-4, 30, Math.PI / 4)).toBeCloseTo(4.0417, 3);
    expect(sprayDeposition(20, 10, 5e-4, 30, Math.PI / 4) / sprayDeposition(20, 2.5, 5e-4, 30, Math.PI / 4)).toBeCloseTo(2.0209, 3);
    let last = Infinity;
    for (const x of [2, 5, 10, 20, 50, 100, 300]) {
      const q = sprayDeposition(x, 2.5, 5e-4, 30, Math.PI / 4);
      expect(q).toBeLessThan(last);
      last = q;
    }
    // none without traffic, at rest or on a dry road
    expect([sprayDeposition(0, 2.5, 5e-4, 30, 1), sprayDeposition(20, 2.5, 5e-4, 0, 1), sprayDeposition(20, 2.5, 0, 30, 1)]).toEqual([0, 0, 0]);
  });

  it('feeds the micro-droplet layer: sim.mist rates and the budget follow the formula; off with no traffic', () => {
    const base: Partial<SimParams> = { carSpeed: 108, rainRate: 10, seed: 4 };
    const dry = create(base);
    const wet = create({ ...base, trafficDistance: 20 });
    const q = meanBendCosine(wet.glass) * sprayDeposition(20, 2.5, 5e-4, 30, Math.PI / 4);
    expect(wet.mist.sprayVolumeRate / q).toBeCloseTo(1, 12);
    expect(wet.mist.volumeRate - dry.mist.volumeRate).toBeCloseTo(q, 18);
    const perDrop = (Math.PI / 6) * SPRAY_DIAMETER ** 3;
    expect((wet.mist.impactRate - dry.mist.impactRate) / (q / perDrop)).toBeCloseTo(1, 9);
    expect((wet.mist.coverageRate - dry.mist.coverageRate) / ((q / perDrop) * Math.PI * (SPRAY_DIAMETER / Math.cbrt(4)) ** 2)).toBeCloseTo(1, 9);
    for (let k = 0; k < 480; k++) {
      dry.step();
      wet.step();
    }
    const expected = q * wet.glass.width * wet.glass.height * 480 * wet.params.timeStep;
    expect(wet.budget.sprayVolume / expected).toBeCloseTo(1, 12);
    expect(wet.budget.mistVolume - dry.budget.mistVolume).toBeCloseTo(wet.budget.sprayVolume, 18);
    // the spray takes no draws from the rain's stream: the drops on the glass are the same
    expect(Array.from(wet.pool.volume.subarray(0, wet.pool.count))).toEqual(Array.from(dry.pool.volume.subarray(0, dry.pool.count)));
    expect([dry.mist.sprayVolumeRate, dry.budget.sprayVolume]).toEqual([0, 0]);
    // parked behind a car: no spray
    expect(create({ trafficDistance: 5 }).mist.sprayVolumeRate).toBe(0);
  });

  it('setSceneTraffic() (a scene feeding its car ahead each frame) gives setParams()\'s spray bit for bit, leaves the parameters and drops alone, yields to the user\'s distance and refuses bad values', () => {
    const params = { carSpeed: 40, rainRate: 20, curvatureRadius: 2.5, seed: 4 };
    const fed = create(params);
    const set = create(params);
    for (let k = 0; k < 720; k++) {
      fed.step();
      set.step();
    }
    const settled = Array.from(fed.pool.settled.subarray(0, fed.pool.count));
    expect(settled.filter((s) => s === 1).length).toBeGreaterThan(10); // drops the step skips until something changes
    expect(fed.setSceneTraffic(18.5, 2.35).ok).toBe(true);
    set.setParams({ trafficDistance: 18.5, trafficVehicleArea: 2.35 });
    expect(fed.params.trafficDistance).toBe(0); // the user's parameters are untouched
    expect(fed.params.trafficVehicleArea).toBe(2.5);
    expect(fed.traffic).toEqual([18.5, 2.35]);
    expect(fed.mist).toEqual(set.mist);
    expect(fed.mist.sprayVolumeRate).toBe(meanBendCosine(fed.glass) * sprayDeposition(18.5, 2.35, 5e-4, 40 / 3.6, fed.glass.tilt));
    // the spray does not act on drops: setSceneTraffic() leaves their settled state as it was (setParams() rechecks every drop)
    expect(Array.from(fed.pool.settled.subarray(0, fed.pool.count))).toEqual(settled);
    // a distance the user sets wins, with their area; back at 0 the scene's vehicle sprays again
    fed.setParams({ trafficDistance: 60, trafficVehicleArea: 10 });
    expect(fed.traffic).toEqual([60, 10]);
    expect(fed.mist.sprayVolumeRate).toBe(meanBendCosine(fed.glass) * sprayDeposition(60, 10, 5e-4, 40 / 3.6, fed.glass.tilt));
    fed.set('trafficDistance', 0);
    expect(fed.mist).toEqual(set.mist);
    expect(fed.setSceneTraffic(0, NaN).ok).toBe(true); // no vehicle (its area is then not read): no spray
    expect(fed.mist.sprayVolumeRate).toBe(0);
    const warnings: string[] = [];
    const strict = createSimulation({ carSpeed: 90 }, { onWarning: (m) => warnings.push(m) });
    strict.setSceneTraffic(30, 2.5);
    const before = { ...strict.mist };
    for (const [d, a] of [[NaN, 2.5], [-1, 2.5], [30, 0], [30, Infinity], [2000, 2.5]]) expect(strict.setSceneTraffic(d, a).ok).toBe(false);
    expect(warnings).toHaveLength(5);
    expect(warnings[0]).toMatch(/setSceneTraffic: .*keeping 30 m, 2.5 m²/);
    expect(strict.traffic).toEqual([30, 2.5]);
    expect(strict.mist).toEqual(before);
  });
});
