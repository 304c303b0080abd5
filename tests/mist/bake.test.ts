import { describe, expect, it } from 'vitest';
import { bakeMist, type BakeDrops } from '../../src/mist/bake';
import { capShape } from '../../src/mist/cap';
import { DEFAULT_MIST_PARAMS, generateMist } from '../../src/mist/generate';

const one = (x: number, y: number, r: number): BakeDrops => ({ count: 1, x: [x], y: [y], radius: [r] });
const SIZE = 64;
/** Channel c of texel (column i, row j). */
const at = (rgba: Uint8Array, i: number, j: number, c: number, size = SIZE): number => rgba[(j * size + i) * 4 + c];

describe('baking the micro-droplet map', () => {
  it('draws a single drop with outward normals, full coverage inside and flat dry glass outside', () => {
    const { rgba, maxHeight } = bakeMist(one(0.5, 0.5, 0.2), { size: SIZE });
    // texel (32, 32) has its corner at the centre; (31…32, 31…32) straddle it
    expect(at(rgba, 32, 32, 3)).toBe(255);
    expect(at(rgba, 31, 31, 3)).toBe(255);
    // right of the centre the normal leans +x, left −x; above (smaller row) +y, below −y
    expect(at(rgba, 44, 32, 0)).toBeGreaterThan(128 + 40);
    expect(at(rgba, 19, 32, 0)).toBeLessThan(128 - 40);
    expect(at(rgba, 32, 19, 1)).toBeGreaterThan(128 + 40);
    expect(at(rgba, 32, 44, 1)).toBeLessThan(128 - 40);
    // on the axes the other component stays flat (up to the texel's half-texel offset)
    expect(Math.abs(at(rgba, 44, 32, 1) - 128)).toBeLessThan(6);
    // thickness peaks at the apex, 0 far away; the apex is R (1 − cos θ)
    expect(maxHeight).toBeCloseTo(0.2 * capShape(DEFAULT_MIST_PARAMS.contactAngle).apexHeightFactor, 12);
    expect(at(rgba, 31, 31, 2)).toBeGreaterThan(250);
    expect(at(rgba, 31, 31, 2)).toBeGreaterThan(at(rgba, 40, 31, 2));
    for (const [i, j] of [[0, 0], [63, 63], [2, 32], [32, 61]]) {
      expect([at(rgba, i, j, 0), at(rgba, i, j, 1), at(rgba, i, j, 2), at(rgba, i, j, 3)]).toEqual([128, 128, 0, 0]);
    }
  });

  it('normals tilt further towards the rim, and the rim is anti-aliased', () => {
    const { rgba } = bakeMist(one(0.5, 0.5, 0.2), { size: SIZE });
    let previous = 0;
    for (let i = 33; i < 44; i++) {
      expect(at(rgba, i, 32, 0)).toBeGreaterThanOrEqual(previous);
      previous = at(rgba, i, 32, 0);
    }
    // the disc's right edge (x = 0.7) cuts texel 44 (0.6875…0.703): partly covered
    const edge = at(rgba, 44, 32, 3);
    expect(edge).toBeGreaterThan(0);
    expect(edge).toBeLessThan(255);
    // the covered area matches π r² to the supersampling error
    let covered = 0;
    for (let t = 0; t < SIZE * SIZE; t++) covered += rgba[t * 4 + 3] / 255;
    expect(covered / (SIZE * SIZE) / (Math.PI * 0.04)).toBeCloseTo(1, 2);
  });

  it('tiles: a drop on the seam appears on both sides, the left column continuing the right one', () => {
    const { rgba } = bakeMist(one(0, 0.5, 0.1), { size: SIZE });
    let seen = 0;
    for (let j = 0; j < SIZE; j++) {
      // column 0 sits half a texel right of the seam, column 63 half a texel left: mirror images
      expect(at(rgba, 0, j, 3)).toBe(at(rgba, SIZE - 1, j, 3));
      expect(at(rgba, 0, j, 0) + at(rgba, SIZE - 1, j, 0)).toBeGreaterThanOrEqual(254);
      expect(at(rgba, 0, j, 0) + at(rgba, SIZE - 1, j, 0)).toBeLessThanOrEqual(256);
      expect(at(rgba, 0, j, 1)).toBe(at(rgba, SIZE - 1, j, 1));
      if (at(rgba, 0, j, 3) === 255) seen++;
    }
    expect(seen).toBeGreaterThan(8);
    // and across the top/bottom seam
    const { rgba: vertical } = bakeMist(one(0.3, 0, 0.1), { size: SIZE });
    for (let i = 0; i < SIZE; i++) expect(at(vertical, i, 0, 3)).toBe(at(vertical, i, SIZE - 1, 3));
    expect(at(vertical, Math.floor(0.3 * SIZE), 0, 3)).toBe(255);
  });

  it('is shift-invariant: moving every drop by half a tile rolls the image by half its size', () => {
    const mist = generateMist({ drops: 3000, tileSize: 0.004, seed: 7 });
    const a = bakeMist(mist, { size: SIZE }).rgba;
    const shifted: BakeDrops = {
      count: mist.count,
      x: Array.from(mist.x, (x) => (x + 0.5) % 1),
      y: Array.from(mist.y, (y) => (y + 0.5) % 1),
      radius: mist.radius,
    };
    const b = bakeMist(shifted, { size: SIZE }).rgba;
    let worst = 0;
    for (let j = 0; j < SIZE; j++) {
      for (let i = 0; i < SIZE; i++) {
        for (let c = 0; c < 4; c++) {
          const moved = at(b, (i + SIZE / 2) % SIZE, (j + SIZE / 2) % SIZE, c);
          worst = Math.max(worst, Math.abs(moved - at(a, i, j, c)));
        }
      }
    }
    expect(worst).toBeLessThanOrEqual(1); // rounding of the shifted centres only
  });

  it('resolves drops smaller than a texel as partial coverage', () => {
    const { rgba } = bakeMist(one(0.5 + 0.5 / SIZE, 0.5 - 0.5 / SIZE, 0.25 / SIZE), { size: SIZE });
    // a disc of radius ¼ texel in the middle of texel (32, 32) covers π/16 of it (8×8 samples: 12/64)
    expect(at(rgba, 32, 32, 3) / 255).toBeCloseTo(Math.PI / 16, 1);
  });
});
