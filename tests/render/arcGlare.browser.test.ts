// Arc glare (issue 24, item 5): at night, through glass the blade has just wiped, a light is drawn
// out into a line along the radius through the wiper's pivot (the film's and streaks' fine arcs
// scatter its rays across themselves; composite.frag arcGlare). Measured on a dark HDR picture with
// one light: the light added beside it along the radius and across it, before the stroke, just after
// it and once the film has dried, and in the 8-bit path.
import { afterEach, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import { WindshieldRenderer } from '../../src/render';
import { HdrBackground, createTestMicroDroplets, createTestRenderer, createTestSim, destroyTestRenderer, readCanvas } from '../helpers/renderHelpers';
import { lightOnScreen, lumaAt, pointOfLight, screenPixel } from '../helpers/picture';

const W = 320;
const H = 180;

describe('arc glare', () => {
  const cleanups: (() => void)[] = [];
  afterEach(() => {
    for (const c of cleanups.splice(0)) c();
  });

  it('draws a light out along the radius through the pivot after a wipe, and not across it', async () => {
    const renderer = createTestRenderer(W, H);
    const sim = createTestSim(8);
    const mist = createTestMicroDroplets();
    const view = new WindshieldRenderer(renderer, sim, { fov: 75, settings: { mist: false, specular: false }, microDroplets: { texture: mist, tileSize: 0.02 } });
    const background = new HdrBackground(pointOfLight(W, H, 0.66 * W, 0.62 * H), W / H);
    cleanups.push(() => {
      view.dispose();
      background.dispose();
      mist.dispose();
      destroyTestRenderer(renderer);
    });
    view.setSize(W, H);
    view.setBackground(background);
    view.settings.toneMapping = 'aces';
    const parked = sim.wiper.angle;
    /** One stroke across the glass and back, drawn, and 0.2 s after it. */
    const wipe = (): void => {
      sim.wiper.moveTo((170 * Math.PI) / 180);
      sim.wiper.moveTo(parked);
      view.render(1 / 60);
      sim.wiper.angle = parked;
      view.render(0.2);
    };
    view.render(1 / 30);
    const before = readCanvas(renderer);

    const light = lightOnScreen(before, W, H);
    expect(light.pixels).toBeGreaterThan(3);
    const pivot = screenPixel(view, sim.glass, sim.wiper.pivotU, sim.wiper.pivotV, W, H);
    const radial = { x: light.x - pivot.x, y: light.y - pivot.y };
    const length = Math.hypot(radial.x, radial.y);
    const along = { x: radial.x / length, y: radial.y / length };
    const across = { x: -along.y, y: along.x };

    /** Mean luma above `reference`'s on both sides of the light, 12–40 px away along `dir`, 3 px wide (clear of its halo). */
    const excess = (frame: Uint8Array, reference: Uint8Array, dir: { x: number; y: number }): number => {
      let sum = 0;
      let count = 0;
      for (const side of [-1, 1]) {
        for (let d = 12; d <= 40; d++) {
          for (let w = -1; w <= 1; w++) {
            const x = Math.floor(light.x + side * d * dir.x - w * dir.y);
            const y = Math.floor(light.y + side * d * dir.y + w * dir.x);
            if (x < 0 || y < 0 || x >= W || y >= H) continue;
            sum += lumaAt(frame, y * W + x) - lumaAt(reference, y * W + x);
            count++;
          }
        }
      }
      return sum / Math.max(count, 1);
    };

    wipe();
    const wiped = readCanvas(renderer);
    await page.screenshot({ element: renderer.domElement, path: '../../test-results/screenshots/arc-glare.png' });
    const alongRadius = excess(wiped, before, along);
    const acrossRadius = excess(wiped, before, across);
    for (let t = 0; t < 8; t += 0.5) view.render(0.5);
    const dried = excess(readCanvas(renderer), before, along);
    console.log(`light at (${light.x.toFixed(0)}, ${light.y.toFixed(0)}) px, pivot at (${pivot.x.toFixed(0)}, ${pivot.y.toFixed(0)}): 0.2 s after the stroke +${alongRadius.toFixed(2)} levels along the radius, +${acrossRadius.toFixed(2)} across it; dried +${dried.toFixed(2)}`);
    expect(alongRadius).toBeGreaterThan(3);
    expect(alongRadius).toBeGreaterThan(4 * Math.max(acrossRadius, 0.25));
    expect(Math.abs(dried)).toBeLessThan(0.5);

    // the 8-bit path: the picture clips at 1 and nothing is drawn out
    view.settings.toneMapping = 'none';
    view.render(0);
    const flat = readCanvas(renderer);
    wipe();
    const flatWiped = readCanvas(renderer);
    const flatGlare = excess(flatWiped, flat, along) - excess(flatWiped, flat, across);
    console.log(`8-bit path: along − across ${flatGlare.toFixed(2)} levels`);
    expect(Math.abs(flatGlare)).toBeLessThan(1);
  });
});
