import { describe, expect, it } from 'vitest';
import { createSimulation, GLASS_PRESETS, microliters, type GlassPresetName } from '../../src/sim';
import {
  accelerationSeries,
  airSizeHistogram,
  capCriticalAngle,
  chiSquareCritical,
  chiSquarePValue,
  contactAngleParams,
  criticalAngleSeries,
  DEFAULT_SETTINGS,
  DROP_VOLUMES_UL,
  histogramPlotData,
  impactSizeHistogram,
  WIND_SPEEDS,
  zoneBands,
  zoneOf,
  type Zone,
} from '../../src/validation/data';
import { DEG, GRAVITY } from '../../src/sim';

const ORDER: Record<Zone, number> = { slide: 0, stop: 1, climb: 2 };

describe('acceleration vs wind speed (chart 1)', () => {
  const series = accelerationSeries(DEFAULT_SETTINGS);

  it('has one curve per size over 0–20 m/s, and boundaries per size', () => {
    expect(series.winds).toEqual([...WIND_SPEEDS]);
    expect(series.winds[0]).toBe(0);
    expect(series.winds[series.winds.length - 1]).toBe(20);
    expect(series.volumes).toEqual([...DROP_VOLUMES_UL]);
    expect(series.curves).toHaveLength(DROP_VOLUMES_UL.length);
    for (const c of series.curves) {
      expect(c).toHaveLength(series.winds.length);
      for (const a of c) expect(Number.isFinite(a)).toBe(true);
    }
    expect(series.boundaries.map((b) => b.volume)).toEqual([...DROP_VOLUMES_UL]);
  });

  it('every size goes slide → stop → climb in order, and its boundaries bracket its pinned stretch', () => {
    series.curves.forEach((curve, k) => {
      const zones = curve.map(zoneOf);
      expect(zones[0]).toBe('slide');
      expect(zones).toContain('stop');
      expect(zones[zones.length - 1]).toBe('climb');
      for (let i = 1; i < zones.length; i++) expect(ORDER[zones[i]]).toBeGreaterThanOrEqual(ORDER[zones[i - 1]]);
      const { stop, climb } = series.boundaries[k];
      expect(stop).toBeGreaterThan(0);
      expect(stop).toBeLessThan(climb);
      series.winds.forEach((w, i) => {
        if (w < stop - 1e-6) expect(zones[i]).toBe('slide');
        else if (w > stop + 1e-6 && w < climb - 1e-6) expect(zones[i]).toBe('stop');
        else if (w > climb + 1e-6) expect(zones[i]).toBe('climb');
      });
    });
  });

  it('on the experiment’s ODS glass the boundaries fall near its ~7 and ~11 m/s', () => {
    const b20 = series.boundaries[DROP_VOLUMES_UL.indexOf(20)];
    expect(b20.stop).toBeGreaterThan(5.5);
    expect(b20.stop).toBeLessThan(8.5);
    expect(b20.climb).toBeGreaterThan(10);
    expect(b20.climb).toBeLessThan(13);
  });

  it('the shaded bands cover 0–20 m/s contiguously, slide → stop → climb', () => {
    const bands = series.bands;
    expect(bands[0].from).toBe(0);
    expect(bands[bands.length - 1].to).toBe(20);
    for (let i = 1; i < bands.length; i++) expect(bands[i].from).toBeCloseTo(bands[i - 1].to, 12);
    const pure = bands.filter((b) => b.zone !== 'mixed').map((b) => b.zone);
    expect(pure).toEqual(['slide', 'stop', 'climb']);
    // every size is pinned inside the stop band
    const stopBand = bands.find((b) => b.zone === 'stop')!;
    series.winds.forEach((w, i) => {
      if (w > stopBand.from && w < stopBand.to) for (const c of series.curves) expect(c[i]).toBe(0);
    });
  });

  it('bands handle pinned-at-rest sizes, sizes that never climb, and overlapping transitions', () => {
    expect(zoneBands([{ volume: 10, stop: 0, climb: 15 }], 0, 20)).toEqual([
      { from: 0, to: 15, zone: 'stop' },
      { from: 15, to: 20, zone: 'climb' },
    ]);
    expect(zoneBands([{ volume: 10, stop: 5, climb: NaN }], 0, 20)).toEqual([
      { from: 0, to: 5, zone: 'slide' },
      { from: 5, to: 20, zone: 'stop' },
    ]);
    expect(zoneBands([{ volume: 10, stop: 8, climb: 9 }, { volume: 40, stop: 10, climb: 12 }], 0, 20)).toEqual([
      { from: 0, to: 8, zone: 'slide' },
      { from: 8, to: 12, zone: 'mixed' },
      { from: 12, to: 20, zone: 'climb' },
    ]);
  });

  it('every glass preset reaches the simulation with its own contact angles', () => {
    for (const { advancingAngle, recedingAngle } of Object.values(GLASS_PRESETS)) {
      const warnings: string[] = [];
      const sim = createSimulation(contactAngleParams(advancingAngle, recedingAngle), { capacity: 1, onWarning: (m) => warnings.push(m) });
      expect(warnings).toEqual([]);
      expect([sim.params.advancingAngle, sim.params.recedingAngle]).toEqual([advancingAngle, recedingAngle]);
    }
  });

  it('a thinner boundary layer (more drag on the drop) moves the zones to lower wind', () => {
    const thin = accelerationSeries({ ...DEFAULT_SETTINGS, boundaryLayerHeight: 1 }, [20]);
    const b20 = series.boundaries[DROP_VOLUMES_UL.indexOf(20)];
    expect(thin.boundaries[0].stop).toBeLessThan(b20.stop);
    expect(thin.boundaries[0].climb).toBeLessThan(b20.climb);
  });
});

describe('critical sliding angle vs volume (chart 2)', () => {
  const series = criticalAngleSeries();

  it('one hemisphere and one cap curve per glass preset over 1–100 µL, log spaced', () => {
    expect(series.volumes[0]).toBeCloseTo(1, 12);
    expect(series.volumes[series.volumes.length - 1]).toBeCloseTo(100, 10);
    const ratio = series.volumes[1] / series.volumes[0];
    for (let i = 2; i < series.volumes.length; i++) expect(series.volumes[i] / series.volumes[i - 1]).toBeCloseTo(ratio, 10);
    expect(series.curves.map((c) => c.preset)).toEqual(Object.keys(GLASS_PRESETS));
    for (const c of series.curves) {
      expect(c.hemisphere).toHaveLength(series.volumes.length);
      expect(c.cap).toHaveLength(series.volumes.length);
      for (const curve of [c.hemisphere, c.cap]) {
        for (let i = 0; i < curve.length; i++) {
          expect(curve[i]).toBeGreaterThan(0);
          expect(curve[i]).toBeLessThanOrEqual(90);
          if (i > 0) expect(curve[i]).toBeLessThanOrEqual(curve[i - 1]);
        }
      }
    }
  });

  it('below 90° the hemisphere curve follows sin α_c ∝ V^(−2/3)', () => {
    const ods = series.curves.find((c) => c.preset === 'ods')!;
    const i = series.volumes.findIndex((v, k) => v > 20 && ods.hemisphere[k] < 90);
    const j = series.volumes.length - 1;
    const expected = Math.sin(ods.hemisphere[i] * DEG) * (series.volumes[j] / series.volumes[i]) ** (-2 / 3);
    expect(Math.sin(ods.hemisphere[j] * DEG)).toBeCloseTo(expected, 10);
  });

  it('the cap curve is where the simulation (dropShape "cap") starts to slide at 45°', () => {
    const slides = (preset: GlassPresetName, volume: number): boolean => {
      const { advancingAngle, recedingAngle } = GLASS_PRESETS[preset];
      const warnings: string[] = [];
      const sim = createSimulation(
        { curvatureRadius: 0, glassHeight: 2, dropShape: 'cap', ...contactAngleParams(advancingAngle, recedingAngle) },
        { capacity: 4, onWarning: (m) => warnings.push(m) },
      );
      expect(warnings).toEqual([]);
      expect(sim.params.advancingAngle).toBe(advancingAngle);
      expect(sim.params.recedingAngle).toBe(recedingAngle);
      sim.addDrop({ u: 0, v: 1.5, volume: microliters(volume) });
      for (let k = 0; k < 120; k++) sim.step();
      return sim.pool.posV[0] < 1.5 - 1e-6;
    };
    for (const preset of ['fas', 'untreated', 'superhydrophobic'] as const) {
      const { advancingAngle, recedingAngle } = GLASS_PRESETS[preset];
      // analytic critical volume at 45° from the cap formula, by bisection
      let lo = 0.01;
      let hi = 2000;
      for (let k = 0; k < 60; k++) {
        const mid = Math.sqrt(lo * hi);
        if (capCriticalAngle(microliters(mid), advancingAngle * DEG, recedingAngle * DEG, Math.PI / 4, GRAVITY) < 45 * DEG) hi = mid;
        else lo = mid;
      }
      expect(slides(preset, hi * 1.03)).toBe(true);
      expect(slides(preset, hi / 1.03)).toBe(false);
    }
  });
});

describe('raindrop sizes against Marshall–Palmer (chart 3)', () => {
  const air = airSizeHistogram(10);
  const impact = impactSizeHistogram(10, 100);

  it('the χ² critical values and p-values match the tables', () => {
    expect(chiSquareCritical(0.001, 19)).toBeCloseTo(43.82, 1);
    expect(chiSquareCritical(0.001, 29)).toBeCloseTo(58.3, 1);
    expect(chiSquareCritical(0.05, 1)).toBeCloseTo(3.841, 2);
    expect(chiSquarePValue(30.144, 19)).toBeCloseTo(0.05, 3);
    expect(chiSquarePValue(0, 5)).toBe(1);
  });

  for (const [name, h] of [['air', air], ['impacts', impact]] as const) {
    it(`${name}: 40 bins on [0.1, 6] mm, densities integrate to 1, χ² below the p = 0.001 critical value`, () => {
      expect(h.samples).toBe(50_000);
      expect(h.edges).toHaveLength(41);
      expect(h.edges[0]).toBeCloseTo(0.1, 12);
      expect(h.edges[40]).toBeCloseTo(6, 12);
      expect(h.counts.reduce((s, c) => s + c, 0)).toBe(50_000);
      const width = h.edges[1] - h.edges[0];
      expect(h.density.reduce((s, d) => s + d * width, 0)).toBeCloseTo(1, 9);
      expect(h.expected.reduce((s, e) => s + e, 0)).toBeCloseTo(50_000, 0);
      // the analytic density integrates to 1 too (midpoint rule on a fine grid)
      let integral = 0;
      const n = 20_000;
      for (let i = 0; i < n; i++) integral += h.pdf(0.1 + ((i + 0.5) * 5.9) / n) * (5.9 / n);
      expect(integral).toBeCloseTo(1, 3);
      expect(h.test.dof).toBeGreaterThan(10);
      expect(h.test.chi2).toBeLessThan(h.test.critical);
      expect(h.test.pValue).toBeGreaterThan(0.001);
    });
  }

  it('at speed the impacts are larger than the drops in the air; parked they are larger still relative to v_n ≈ v_t', () => {
    const mean = (h: typeof air): number => h.counts.reduce((s, c, b) => s + c * 0.5 * (h.edges[b] + h.edges[b + 1]), 0) / h.samples;
    const parked = impactSizeHistogram(10, 0);
    expect(mean(impact)).toBeGreaterThan(mean(air));
    expect(mean(parked)).toBeGreaterThan(mean(impact));
  });

  it('a sampler that is off is caught: the χ² of the air sample against a 10 % wrong Λ fails', () => {
    const wrong = airSizeHistogram(10);
    const lambda = 4.1 * 10 ** -0.21 * 1.1;
    const total = Math.exp(-lambda * 0.1) - Math.exp(-lambda * 6);
    const expected = wrong.edges.slice(0, -1).map((a, b) => (50_000 * (Math.exp(-lambda * a) - Math.exp(-lambda * wrong.edges[b + 1]))) / total);
    let chi2 = 0;
    for (let b = 0; b < 30; b++) chi2 += (wrong.counts[b] - expected[b]) ** 2 / expected[b];
    expect(chi2).toBeGreaterThan(chiSquareCritical(0.001, 29));
  });

  it('the plot data share one x grid holding every bin edge; steps equal the bin density', () => {
    const p = histogramPlotData([air, impact]);
    for (const e of air.edges) expect(p.x.some((x) => Math.abs(x - e) < 1e-12)).toBe(true);
    for (let i = 1; i < p.x.length; i++) expect(p.x[i]).toBeGreaterThan(p.x[i - 1]);
    expect(p.steps).toHaveLength(2);
    expect(p.curves).toHaveLength(2);
    for (const s of [...p.steps, ...p.curves]) expect(s).toHaveLength(p.x.length);
    const width = air.edges[1] - air.edges[0];
    p.x.forEach((x, i) => {
      const b = Math.min(39, Math.floor((x - 0.1) / width + 1e-9));
      expect(p.steps[0][i]).toBe(air.density[b] > 0 ? air.density[b] : null);
    });
    expect(p.curves[0][0]).toBeCloseTo(air.pdf(0.1), 12);
  });
});
