// The blade's motion blur (issue 24, item 5): a blade that turns during the exposure is drawn over
// the sector it swept, its darkness shared out over it. Measured along an arc of the glass round
// the pivot, on a flat grey picture: the angular extent of the blade's darkening grows by the angle
// it turned in the exposure (angular speed × exposure), and the darkening summed over the arc stays.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import type { WebGLRenderer } from 'three';
import type { WindshieldRenderer } from '../../src/render';
import { flatPicture, lumaAt, screenPixel } from '../helpers/picture';
import { createRenderRig, disposeRenderRig, readCanvas, type TestSim, type TextureBackground } from '../helpers/renderHelpers';

const W = 320;
const H = 180;
const GREY = 200;
const RADIUS = 0.4; // m from the pivot: the frame and rubber only (the arm ends at the blade's middle)

describe('motion blur of the blade', () => {
  let renderer: WebGLRenderer;
  let sim: TestSim;
  let view: WindshieldRenderer;
  let background: TextureBackground;

  beforeEach(() => {
    ({ renderer, sim, view, background } = createRenderRig(W, H, { capacity: 8, picture: flatPicture(GREY), options: { fov: 40, microDroplets: { url: null } }, mist: false }));
    view.settings.specular = false;
    view.settings.wetFilm = 0;
  });
  afterEach(() => disposeRenderRig({ renderer, sim, view, background }));

  /** The blade's darkening along the arc of RADIUS, every 0.002 rad from `from` to `to` (rad). */
  function arc(pixels: Uint8Array, from: number, to: number): { angles: number[]; dark: number[] } {
    const angles: number[] = [];
    const dark: number[] = [];
    for (let a = from; a <= to; a += 0.002) {
      const u = sim.wiper.pivotU + RADIUS * Math.cos(a);
      const v = sim.wiper.pivotV + RADIUS * Math.sin(a);
      const p = screenPixel(view, sim.glass, u, v, W, H);
      const x = Math.floor(p.x);
      const y = Math.floor(p.y);
      angles.push(a);
      dark.push(x >= 0 && y >= 0 && x < W && y < H ? Math.max(GREY - lumaAt(pixels, y * W + x), 0) : 0);
    }
    return { angles, dark };
  }

  function extent({ angles, dark }: { angles: number[]; dark: number[] }): { width: number; sum: number } {
    const peak = Math.max(...dark);
    const inside = angles.filter((_, k) => dark[k] > 0.1 * peak);
    return { width: Math.max(...inside) - Math.min(...inside), sum: dark.reduce((s, d) => s + d, 0) };
  }

  /** The blade drawn at 70° turning `step` rad a 1/30 s frame, at `shutterAngle`. */
  function frame(step: number, shutterAngle: number): Uint8Array {
    view.settings.shutterAngle = shutterAngle;
    sim.wiper.angle = (70 * Math.PI) / 180;
    sim.wiper.angularVelocity = step * 30;
    view.render(1 / 30);
    return readCanvas(renderer);
  }

  it('is drawn over the sector it swept in the exposure, its darkness kept (test-results/screenshots/blade-blur.png)', async () => {
    const at = (70 * Math.PI) / 180;
    const step = 0.15; // rad in 1/30 s: 4.5 rad/s, a blade in its stroke
    const sharp = extent(arc(frame(step, 0), at - 0.25, at + 0.1));
    const blurred = extent(arc(frame(step, 180), at - 0.25, at + 0.1));
    await page.screenshot({ element: renderer.domElement, path: '../../test-results/screenshots/blade-blur.png' });
    const still = extent(arc(frame(0, 180), at - 0.25, at + 0.1));
    const turned = (step / (1 / 30)) * (1 / 60); // the angular speed × half the frame
    console.log(`along the arc at ${RADIUS} m: sharp ${sharp.width.toFixed(3)} rad, standing ${still.width.toFixed(3)} rad, blurred at 180° ${blurred.width.toFixed(3)} rad (turned ${turned.toFixed(3)} rad in the exposure); darkening summed ${sharp.sum.toFixed(0)} sharp, ${blurred.sum.toFixed(0)} blurred`);
    expect(still.width).toBeCloseTo(sharp.width, 2);
    expect(blurred.width - sharp.width).toBeGreaterThan(0.8 * turned);
    expect(blurred.width - sharp.width).toBeLessThan(1.2 * turned);
    expect(blurred.sum / sharp.sum).toBeGreaterThan(0.85);
    expect(blurred.sum / sharp.sum).toBeLessThan(1.15);
  });
});
