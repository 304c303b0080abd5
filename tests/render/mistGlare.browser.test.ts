// Glare round lights from the mist (issue 24, item 5): at night the micro-droplets scatter a
// light's rays, so through misted glass a light has a halo that clear glass does not give it (the
// haze's blend towards the blurred picture, composite.frag, carries lights above 1 in the HDR path).
// Measured on a dark HDR picture with one light: the mean light on rings round it, misted and clear.
import { afterEach, describe, expect, it } from 'vitest';
import { WindshieldRenderer } from '../../src/render';
import { HdrBackground, createTestMicroDroplets, createTestRenderer, createTestSim, destroyTestRenderer, readCanvas } from '../helpers/renderHelpers';
import { lightOnScreen, lumaAt, pointOfLight } from '../helpers/picture';

const W = 320;
const H = 180;

describe('glare round lights', () => {
  const cleanups: (() => void)[] = [];
  afterEach(() => {
    for (const c of cleanups.splice(0)) c();
  });

  it('a light seen through the mist has a halo that clear glass does not give it', () => {
    const renderer = createTestRenderer(W, H);
    const sim = createTestSim(8);
    sim.wiper.outerRadius = sim.wiper.innerRadius; // no blade
    const mist = createTestMicroDroplets();
    const view = new WindshieldRenderer(renderer, sim, { fov: 75, settings: { specular: false }, microDroplets: { texture: mist, tileSize: 0.02 } });
    const background = new HdrBackground(pointOfLight(W, H, 0.5 * W, 0.55 * H), W / H);
    cleanups.push(() => {
      view.dispose();
      background.dispose();
      mist.dispose();
      destroyTestRenderer(renderer);
    });
    view.setSize(W, H);
    view.setBackground(background);
    view.settings.toneMapping = 'aces';
    const shot = (misted: boolean): Uint8Array => {
      view.settings.mist = misted;
      view.render(0);
      return readCanvas(renderer);
    };
    const clear = shot(false);
    const misted = shot(true);
    // the light on the clear glass
    const light = lightOnScreen(clear, W, H);
    expect(light.pixels).toBeGreaterThan(3);
    const [cx, cy] = [light.x, light.y];
    const ring = (pixels: Uint8Array, from: number, to: number): number => {
      let sum = 0;
      let count = 0;
      for (let y = 0; y < H; y++) {
        for (let x = 0; x < W; x++) {
          const r = Math.hypot(x + 0.5 - cx, y + 0.5 - cy);
          if (r < from || r >= to) continue;
          sum += lumaAt(pixels, y * W + x);
          count++;
        }
      }
      return sum / count;
    };
    const far = [ring(clear, 60, 80), ring(misted, 60, 80)];
    const near = [ring(clear, 6, 20), ring(misted, 6, 20)];
    console.log(`rings 6–20 px from the light: clear ${near[0].toFixed(1)}, misted ${near[1].toFixed(1)}; 60–80 px: clear ${far[0].toFixed(1)}, misted ${far[1].toFixed(1)} (luma)`);
    // the halo: the light spread over the near ring, well above what the mist's veil adds far away
    expect(near[1] - near[0]).toBeGreaterThan(8);
    expect(near[1] - near[0]).toBeGreaterThan(3 * Math.max(far[1] - far[0], 0.5));
  });
});
