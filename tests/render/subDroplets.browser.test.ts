// Heavy rain is not drizzle (issue 24, item 5): the rain's sub-millimetre impacts, which the
// simulation keeps as mist, are drawn one by one where the view resolves them, as many as the
// rain's rate of them times their lifetime (composite.frag subDroplets), so the droplets in view
// grow with the rain rate. Counted on the rendered glass: bright dots over a flat grey, against the
// expected number per cm² from the simulation's impact rate.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import type { WebGLRenderer } from 'three';
import type { WindshieldRenderer } from '../../src/render';
import { createSimulation } from '../../src/sim';
import { screenPixel, flatPicture } from '../helpers/picture';
import { createRenderRig, disposeRenderRig, readCanvas, type TestSim, type TextureBackground } from '../helpers/renderHelpers';

const W = 320;
const H = 180;
const GREY = 120;
/** composite.frag SUB_CELL and windshieldRenderer.ts SUB_DROP_LIFETIME. */
const CELL = 0.002;
const LIFETIME = 20;


/** Bright dots: 4-connected groups of pixels 3 levels or more above the frame's median. */
function countDots(pixels: Uint8Array): number {
  const levels = Array.from({ length: W * H }, (_, p) => pixels[4 * p]);
  const median = [...levels].sort((a, b) => a - b)[(W * H) >> 1];
  const seen = new Uint8Array(W * H);
  let dots = 0;
  for (let p = 0; p < W * H; p++) {
    if (seen[p] || levels[p] < median + 3) continue;
    dots++;
    const stack = [p];
    seen[p] = 1;
    while (stack.length > 0) {
      const q = stack.pop()!;
      const x = q % W;
      for (const n of [q - 1, q + 1, q - W, q + W]) {
        if (n < 0 || n >= W * H || seen[n] || levels[n] < median + 3) continue;
        if ((n === q - 1 && x === 0) || (n === q + 1 && x === W - 1)) continue;
        seen[n] = 1;
        stack.push(n);
      }
    }
  }
  return dots;
}

describe('sub-millimetre droplets', () => {
  let renderer: WebGLRenderer;
  let sim: TestSim;
  let view: WindshieldRenderer;
  let background: TextureBackground;

  beforeEach(() => {
    ({ renderer, sim, view, background } = createRenderRig(W, H, { capacity: 8, picture: flatPicture(GREY), options: { fov: 8, microDroplets: { url: null } } }));
    view.settings.specular = false;
  });
  afterEach(() => disposeRenderRig({ renderer, sim, view, background }));

  it('show as many droplets as the rain lands, growing with the rain rate', () => {
    // the glass in view, cm²: the frame's corners on the glass (seen square on)
    const left = screenPixel(view, sim.glass, -0.01, 0.25, W, H);
    const right = screenPixel(view, sim.glass, 0.01, 0.25, W, H);
    const metresPerPixel = 0.02 / Math.hypot(right.x - left.x, right.y - left.y);
    const area = W * H * (metresPerPixel * 100) ** 2;
    const counts: string[] = [];
    const perCm2: number[] = [];
    for (const rainRate of [2, 8, 35]) {
      const rain = createSimulation({ rainRate, carSpeed: 0 });
      rain.update(0.5);
      const impactRate = rain.mist.impactRate;
      (sim as { mist: { coverageRate: number; impactRate?: number } }).mist = { coverageRate: 0, impactRate };
      view.render(1 / 30);
      const dots = countDots(readCanvas(renderer));
      // one per cell at most, each there with probability impacts × lifetime × cell area, seen
      // 0.9 of its life (it appears and fades over a tenth)
      const expected = ((Math.min(0.9, impactRate * LIFETIME * CELL * CELL) / (CELL * CELL)) * 1e-4 * 0.9);
      perCm2.push(dots / area);
      counts.push(`${rainRate} mm/h: ${impactRate.toFixed(0)} impacts/m²/s, ${dots} droplets, ${(dots / area).toFixed(2)} per cm² (expected ${expected.toFixed(2)})`);
      expect(dots / area).toBeGreaterThan(0.7 * expected);
      expect(dots / area).toBeLessThan(1.3 * expected);
    }
    console.log(`${area.toFixed(1)} cm² of glass in view: ${counts.join('; ')}`);
    expect(perCm2[1]).toBeGreaterThan(1.2 * perCm2[0]);
    expect(perCm2[2]).toBeGreaterThan(1.2 * perCm2[1]);
    // defocused with the drops (focus 'road': here a disc of ~5 px), a tenth of a millimetre is gone
    const sharp = countDots(readCanvas(renderer));
    view.settings.focus = 'road';
    view.render(1 / 30);
    const soft = countDots(readCanvas(renderer));
    console.log(`35 mm/h under focus 'road': ${soft} droplets (${sharp} sharp)`);
    expect(soft).toBeLessThan(0.1 * sharp);
    view.settings.focus = 'none';
    // with the mist off, none
    view.settings.mist = false;
    view.render(1 / 30);
    expect(countDots(readCanvas(renderer))).toBe(0);
  });
});
