import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { capShape } from '../../src/mist/cap';
import { DEFAULT_MIST_PARAMS, generateMist, mistStatistics, type MistDrops } from '../../src/mist/generate';
import { MistRandom } from '../../src/mist/random';

// The full run rains 10 million drops on a 0.1 m tile. The process only depends on the number of
// drops per unit area and the sizes, so 20 000 drops on a tile √(20 000 / 10⁷) as wide receive the
// same rain: the same survivor fraction and coverage are expected, up to finite-size noise.
const RAINED = 20_000;
const SMALL_TILE = DEFAULT_MIST_PARAMS.tileSize * Math.sqrt(RAINED / DEFAULT_MIST_PARAMS.drops);
const small = (seed = 1): MistDrops => generateMist({ drops: RAINED, tileSize: SMALL_TILE, seed });

describe('micro-droplet generator', () => {
  const mist = small();
  const stats = mistStatistics(mist);

  it('conserves the total volume of the rain (Σ r³) through every merge', () => {
    let survivingRadiusCubed = 0;
    for (let i = 0; i < mist.count; i++) survivingRadiusCubed += mist.radius[i] ** 3;
    expect(mist.merges).toBeGreaterThan(RAINED / 2); // most drops did merge
    expect(Math.abs(survivingRadiusCubed / mist.rainedRadiusCubed - 1)).toBeLessThan(1e-9);
    expect(mist.count + mist.merges).toBe(RAINED); // each merge absorbs exactly one drop
  });

  it('rains the same volume that an independent replay of the random stream predicts', () => {
    // positions then the diameter by rejection, exactly as the generator draws them
    const p = mist.params;
    const random = new MistRandom(p.seed);
    const perDiameter = capShape(p.contactAngle).radiusPerDiameter / p.tileSize;
    let expected = 0;
    for (let i = 0; i < RAINED; i++) {
      random.next();
      random.next();
      let d: number;
      do d = Math.exp(Math.log(p.medianDiameter) + p.diameterSpread * random.nextNormal());
      while (d < p.minDiameter || d > p.maxDiameter);
      expected += (d * perDiameter) ** 3;
    }
    expect(mist.rainedRadiusCubed).toBeCloseTo(expected, 20);
    expect(Math.abs(mist.rainedRadiusCubed / expected - 1)).toBeLessThan(1e-12);
  });

  it('leaves no two drops overlapping, across the periodic seam too (brute force)', () => {
    let overlaps = 0;
    let closest = Infinity; // smallest gap / (r_i + r_j)
    for (let i = 0; i < mist.count; i++) {
      for (let j = i + 1; j < mist.count; j++) {
        let dx = mist.x[i] - mist.x[j];
        dx -= Math.round(dx);
        let dy = mist.y[i] - mist.y[j];
        dy -= Math.round(dy);
        const sum = mist.radius[i] + mist.radius[j];
        const d2 = dx * dx + dy * dy;
        if (d2 < sum * sum) overlaps++;
        closest = Math.min(closest, Math.sqrt(d2) / sum - 1);
      }
    }
    expect(overlaps).toBe(0);
    expect(closest).toBeGreaterThanOrEqual(0);
    expect(closest).toBeLessThan(0.01); // drops do sit nearly touching: the test is not vacuous
  });

  it('keeps every centre inside the unit tile and every radius positive', () => {
    for (let i = 0; i < mist.count; i++) {
      expect(mist.x[i] >= 0 && mist.x[i] < 1 && mist.y[i] >= 0 && mist.y[i] < 1).toBe(true);
      expect(mist.radius[i]).toBeGreaterThan(0);
    }
  });

  it('ends with about a fifth of the rained drops, as the paper (10 M → ~2 M)', () => {
    // full run (seed 1): 2 043 925 of 10 M = 0.204; seeds 1–5 at this scale give 0.194–0.207
    expect(stats.survivingFraction).toBeGreaterThan(0.18);
    expect(stats.survivingFraction).toBeLessThan(0.23);
  });

  it('covers 42–48 % of the glass, a breath figure short of its ~55 % saturation', () => {
    // full run: 0.447; seeds 1–5 at this scale give 0.446–0.450
    expect(stats.coverage).toBeGreaterThan(0.42);
    expect(stats.coverage).toBeLessThan(0.48);
    let area = 0;
    for (let i = 0; i < mist.count; i++) area += Math.PI * mist.radius[i] ** 2;
    expect(stats.coverage).toBeCloseTo(area, 12);
  });

  it('grows drops by merging: the survivors are larger than the rain', () => {
    const p = mist.params;
    const medianRainRadius = p.medianDiameter * capShape(p.contactAngle).radiusPerDiameter;
    // physical sizes scale with the tile, so compare in tile units
    expect(stats.meanRadius / p.tileSize).toBeGreaterThan((1.5 * medianRainRadius) / p.tileSize);
    expect(stats.maxRadius).toBeGreaterThan(5 * medianRainRadius);
  });

  it('is deterministic: the same seed gives identical arrays, another seed different ones', () => {
    const again = small(1);
    expect(again.count).toBe(mist.count);
    expect(Array.from(again.x)).toEqual(Array.from(mist.x));
    expect(Array.from(again.y)).toEqual(Array.from(mist.y));
    expect(Array.from(again.radius)).toEqual(Array.from(mist.radius));
    const other = small(2);
    expect(other.x[0]).not.toBe(mist.x[0]);
    expect(Array.from(other.radius.subarray(0, 100))).not.toEqual(Array.from(mist.radius.subarray(0, 100)));
    // the statistics, though, are the same rain
    expect(Math.abs(mistStatistics(other).coverage - stats.coverage)).toBeLessThan(0.03);
  });

  it('merges in cascades: a grown drop that reaches further drops absorbs them too', () => {
    expect(mist.cascades).toBeGreaterThan(RAINED / 100);
    expect(mist.cascades).toBeLessThan(mist.merges);
  });

  it('rejects parameters it cannot honour', () => {
    expect(() => generateMist({ drops: -1 })).toThrow(RangeError);
    expect(() => generateMist({ drops: 10, minDiameter: 1e-3, maxDiameter: 1e-5 })).toThrow(RangeError);
    expect(() => generateMist({ drops: 10, contactAngle: 0 })).toThrow(RangeError);
  });
});

describe('src/mist stays platform-neutral', () => {
  it('imports nothing from Node, the DOM or three.js', () => {
    const dir = new URL('../../src/mist/', import.meta.url);
    for (const name of readdirSync(dir)) {
      const source = readFileSync(new URL(name, dir), 'utf8');
      expect(source, name).not.toMatch(/from\s+['"](node:|fs|zlib|three)/);
      expect(source, name).not.toMatch(/\b(document|window|process)\./);
    }
  });
});
