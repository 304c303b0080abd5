// Wiping like glass (issue 24, item 6): the blade leaves a thin film that dries in about a second
// and a few thicker streaks, where its edge chatters, that last a few. Measured on the rendered
// glass after one stroke over a detailed picture: how far each pixel differs from the glass before
// the stroke, at times after it. The film's pixels fade with the film's e-folding time
// (composite.frag FILM_DRYING, 0.5 s), the streaks' with theirs (STREAK_DRYING, 1.5 s), and after
// 6 s the glass is as it was.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import { DataTexture, RGBAFormat, SRGBColorSpace, UnsignedByteType, type WebGLRenderer } from 'three';
import type { WindshieldRenderer } from '../../src/render';
import { createRenderRig, disposeRenderRig, readCanvas, type TestSim, type TextureBackground } from '../helpers/renderHelpers';

const W = 240;
const H = 135;

/** Fine stripes and a ramp: a film that softens and bends the view changes it everywhere. */
function detailedPicture(width = 512, height = 288): DataTexture {
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const stripe = ((x >> 2) + (y >> 3)) % 2;
      const level = 40 + 160 * stripe + Math.round((30 * y) / height);
      data.set([level, level, level, 255], 4 * (y * width + x));
    }
  }
  const texture = new DataTexture(data, width, height, RGBAFormat, UnsignedByteType);
  texture.colorSpace = SRGBColorSpace;
  texture.needsUpdate = true;
  return texture;
}

describe('the film behind the blade', () => {
  let renderer: WebGLRenderer;
  let sim: TestSim;
  let view: WindshieldRenderer;
  let background: TextureBackground;

  beforeEach(() => {
    ({ renderer, sim, view, background } = createRenderRig(W, H, { capacity: 8, picture: detailedPicture(), options: { fov: 40, microDroplets: { url: null } }, mist: false }));
    view.settings.specular = false;
  });
  afterEach(() => disposeRenderRig({ renderer, sim, view, background }));

  it('dries in about a second, its streaks in a few (test-results/screenshots/blade-film-*.png)', async () => {
    const parked = sim.wiper.angle;
    view.render(1 / 30);
    const before = readCanvas(renderer);
    // one stroke across the glass, and back to where it parks (the blade itself out of the way)
    sim.wiper.moveTo((170 * Math.PI) / 180);
    sim.wiper.moveTo(parked);
    view.render(1 / 60);
    sim.wiper.angle = parked;
    const times = [0, 0.25, 0.5, 1, 2, 3, 6];
    const frames: Uint8Array[] = [];
    let t = 0;
    for (const at of times) {
      while (t < at - 1e-9) {
        const dt = Math.min(1 / 30, at - t);
        view.render(dt);
        t += dt;
      }
      if (at === 0) view.render(0);
      frames.push(readCanvas(renderer));
      if (at === 0.25 || at === 2) await page.screenshot({ element: renderer.domElement, path: `../../test-results/screenshots/blade-film-${at}s.png` });
    }
    const n = W * H;
    const change = (frame: Uint8Array, p: number): number => Math.abs(frame[4 * p] - before[4 * p]);
    // streaks: the pixels still changed 2 s after the stroke; film: the swept pixels that are not
    const late = frames[times.indexOf(2)];
    const fresh = frames[0];
    const streak: number[] = [];
    const film: number[] = [];
    for (let p = 0; p < n; p++) {
      if (change(fresh, p) < 4) continue; // not swept, or no detail there
      if (change(late, p) >= 6) streak.push(p);
      else film.push(p);
    }
    const mean = (pixels: number[], frame: Uint8Array): number => pixels.reduce((s, p) => s + change(frame, p), 0) / Math.max(pixels.length, 1);
    const filmCurve = frames.map((f) => mean(film, f));
    const streakCurve = frames.map((f) => mean(streak, f));
    console.log(`after the stroke at ${times.join(', ')} s: film pixels (${film.length}) ${filmCurve.map((v) => v.toFixed(1)).join(', ')}; streak pixels (${streak.length}) ${streakCurve.map((v) => v.toFixed(1)).join(', ')} levels`);
    expect(film.length).toBeGreaterThan(0.2 * n);
    expect(streak.length).toBeGreaterThan(0.002 * n);
    expect(streak.length).toBeLessThan(0.2 * n);
    // the film's e-folding time from its fade between 0 and 0.5 s: 0.5 s within 30 %
    const filmTau = 0.5 / Math.log(filmCurve[0] / filmCurve[times.indexOf(0.5)]);
    // the streaks' from 2 s to 3 s, when the film between them has dried: 1.5 s within 30 %
    const streakTau = 1 / Math.log(streakCurve[times.indexOf(2)] / streakCurve[times.indexOf(3)]);
    console.log(`e-folding times: film ${filmTau.toFixed(2)} s, streaks ${streakTau.toFixed(2)} s`);
    expect(filmTau).toBeGreaterThan(0.35);
    expect(filmTau).toBeLessThan(0.65);
    expect(streakTau).toBeGreaterThan(1.05);
    expect(streakTau).toBeLessThan(1.95);
    // dry: after 6 s the glass is as it was before the stroke
    expect(mean(film, frames[times.indexOf(6)])).toBeLessThan(0.6);
    expect(mean(streak, frames[times.indexOf(6)])).toBeLessThan(0.05 * streakCurve[0] + 0.6);
  });
});
