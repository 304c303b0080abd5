// Motion blur (issue 24, item 5): a drop that moves during the exposure is drawn smeared over the
// way it went. Its image is longer than its footprint by its speed times the shutter time, and it
// keeps its darkness. Measured on a drop that only darkens a flat grey, down the column through its
// centre: the spread (second moment) grows by L²/12 (a box of length L), and the extent by L.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import type { WebGLRenderer } from 'three';
import type { WindshieldRenderer } from '../../src/render';
import { screenPixel, flatPicture } from '../helpers/picture';
import { addDrop, createRenderRig, disposeRenderRig, readCanvas, type TestSim, type TextureBackground } from '../helpers/renderHelpers';

const W = 160;
const H = 240;
const GREY = 200;


/** The darkening down the columns x0…x1 (summed), by row (readCanvas rows from the bottom: flipped here). */
function darkRows(pixels: Uint8Array, x0: number, x1: number): Float64Array {
  const rows = new Float64Array(H);
  for (let y = 0; y < H; y++) for (let x = x0; x <= x1; x++) rows[H - 1 - y] += Math.max(GREY - pixels[4 * (y * W + x)], 0);
  return rows;
}

function moments(rows: Float64Array): { mass: number; mean: number; variance: number; extent: number } {
  let mass = 0;
  let first = 0;
  let second = 0;
  let top = -1;
  let bottom = -1;
  const peak = Math.max(...rows);
  for (let y = 0; y < rows.length; y++) {
    mass += rows[y];
    first += rows[y] * (y + 0.5);
    second += rows[y] * (y + 0.5) ** 2;
    if (rows[y] > 0.1 * peak) {
      if (top < 0) top = y;
      bottom = y;
    }
  }
  const mean = first / mass;
  return { mass, mean, variance: second / mass - mean * mean, extent: bottom - top + 1 };
}

describe('motion blur', () => {
  let renderer: WebGLRenderer;
  let sim: TestSim;
  let view: WindshieldRenderer;
  let background: TextureBackground;

  beforeEach(() => {
    ({ renderer, sim, view, background } = createRenderRig(W, H, { capacity: 8, picture: flatPicture(GREY), options: { fov: 8, microDroplets: { url: null } }, mist: false }));
    // a drop that only darkens: no refracted picture, no glint
    view.settings.brightness = 0;
    view.settings.specular = false;
  });
  afterEach(() => disposeRenderRig({ renderer, sim, view, background }));

  it("a sliding drop's image is longer than its footprint by its speed times the shutter time", () => {
    const speed = 0.6; // m/s, down the slope
    addDrop(sim.pool, 0, 0.25, 0.0012, 0, -speed);
    const c = screenPixel(view, sim.glass, 0, 0.25, W, H);
    const columns: [number, number] = [Math.floor(c.x) - 1, Math.floor(c.x) + 1];
    const dt = 1 / 30;
    view.settings.shutterAngle = 0;
    view.render(dt);
    const sharp = moments(darkRows(readCanvas(renderer), ...columns));
    const cases: string[] = [];
    for (const angle of [90, 180]) {
      view.settings.shutterAngle = angle;
      view.render(dt);
      const blurred = moments(darkRows(readCanvas(renderer), ...columns));
      // during the exposure the drop came down from where it was speed × exposure up the slope
      const exposure = (dt * angle) / 360;
      const from = screenPixel(view, sim.glass, 0, 0.25 + speed * exposure, W, H);
      const length = Math.hypot(from.x - c.x, from.y - c.y);
      const spread = Math.sqrt(12 * (blurred.variance - sharp.variance));
      cases.push(
        `${angle}°: way ${length.toFixed(2)} px; spread √(12Δσ²) ${spread.toFixed(2)} px, extent ${sharp.extent} → ${blurred.extent} px, centre ${(sharp.mean - blurred.mean).toFixed(2)} px higher, darkness kept ${(blurred.mass / sharp.mass).toFixed(3)}`,
      );
      console.log(cases[cases.length - 1]);
      expect(length).toBeGreaterThan(8);
      expect(spread).toBeGreaterThan(0.85 * length);
      expect(spread).toBeLessThan(1.15 * length);
      // (at a tenth of the peak: the smear's ends fade over the drop's own length)
      expect(blurred.extent - sharp.extent).toBeGreaterThan(0.75 * length);
      expect(blurred.extent - sharp.extent).toBeLessThan(length + 2);
      // smeared behind it, up the screen (rows from the top), by half the way
      expect(sharp.mean - blurred.mean).toBeGreaterThan(0.4 * length);
      expect(sharp.mean - blurred.mean).toBeLessThan(0.6 * length);
      expect(blurred.mass / sharp.mass).toBeGreaterThan(0.9);
      expect(blurred.mass / sharp.mass).toBeLessThan(1.1);
    }
    console.log(`drop of 1.2 mm at ${speed} m/s, frame 1/30 s`);
    // a drop at rest, and a render that advances no time, are sharp
    view.settings.shutterAngle = 180;
    view.render(0);
    expect(moments(darkRows(readCanvas(renderer), ...columns)).variance).toBeCloseTo(sharp.variance, 3);
  });
});
