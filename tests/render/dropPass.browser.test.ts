// The two ways of drawing drops — lenses over the glass (default) and the paper's screen-space drop
// normal map refracted by the glass pass — show the same drops in the same places.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { page } from 'vitest/browser';
import { type WebGLRenderer } from 'three';
import { WindshieldRenderer, type DropPass } from '../../src/render';
import { createWindshield } from '../../src/widget';
import { addDrop, createTestPicture, createTestRenderer, createTestSim, destroyTestRenderer, readCanvas, TextureBackground } from '../helpers/renderHelpers';

const W = 320;
const H = 180;

describe('drop passes: lenses and normal map', () => {
  let renderer: WebGLRenderer;
  let background: TextureBackground;

  beforeEach(() => {
    renderer = createTestRenderer(W, H);
    background = new TextureBackground(createTestPicture(), 16 / 9);
  });
  afterEach(() => {
    background.dispose();
    destroyTestRenderer(renderer);
  });

  /** The canvas with no drops and with three drops (one moving, stretched), drawn by `pass`. */
  async function frames(pass: DropPass): Promise<{ dry: Uint8Array; wet: Uint8Array }> {
    const sim = createTestSim(16);
    const view = new WindshieldRenderer(renderer, sim, { fov: 75, microDroplets: { url: null }, trail: { resolution: 256 }, dropPass: pass, settings: { specular: false } });
    view.setBackground(background);
    view.fov = 4; // drops tens of pixels wide
    view.render(1 / 30);
    const dry = readCanvas(renderer);
    addDrop(sim.pool, 0, 0.25, 0.002);
    addDrop(sim.pool, 0.022, 0.235, 0.0015, 0, 0.4, 1.6);
    addDrop(sim.pool, -0.025, 0.262, 0.001);
    view.render(1 / 30);
    const wet = readCanvas(renderer);
    await page.screenshot({ element: renderer.domElement, path: `../../test-results/screenshots/drop-pass-${pass}.png` });
    view.dispose();
    return { dry, wet };
  }

  function changed(a: Uint8Array, b: Uint8Array, k: number): boolean {
    return Math.abs(a[k] - b[k]) + Math.abs(a[k + 1] - b[k + 1]) + Math.abs(a[k + 2] - b[k + 2]) > 6;
  }

  it('draw the same drops in the same places (test-results/screenshots/drop-pass-*.png)', async () => {
    const lenses = await frames('lenses');
    const map = await frames('normal-map');
    let wetLenses = 0;
    let wetMap = 0;
    let both = 0;
    let sum = 0;
    let inside = 0;
    for (let k = 0; k < W * H * 4; k += 4) {
      const a = changed(lenses.dry, lenses.wet, k);
      const b = changed(map.dry, map.wet, k);
      if (a) wetLenses++;
      if (b) wetMap++;
      if (a && b) {
        both++;
        sum += Math.abs(lenses.wet[k] - map.wet[k]) + Math.abs(lenses.wet[k + 1] - map.wet[k + 1]) + Math.abs(lenses.wet[k + 2] - map.wet[k + 2]);
        inside++;
      }
    }
    // the dry glass is the same picture either way
    let dryDiff = 0;
    for (let k = 0; k < W * H * 4; k++) dryDiff = Math.max(dryDiff, Math.abs(lenses.dry[k] - map.dry[k]));
    expect(dryDiff).toBeLessThanOrEqual(1);
    // the drops cover the same pixels (edges may differ by the blend: sRGB vs linear light)
    expect(wetLenses).toBeGreaterThan(60);
    expect(both).toBeGreaterThan(0.85 * Math.max(wetLenses, wetMap));
    // and look the same inside: mean difference per channel under 4/255
    expect(sum / (3 * inside)).toBeLessThan(4);
  });

  it('an unknown pass draws lenses, with one warning', () => {
    const sim = createTestSim(8);
    addDrop(sim.pool, 0, 0.25, 0.002);
    const view = new WindshieldRenderer(renderer, sim, { fov: 75, microDroplets: { url: null }, trail: { resolution: 64 } });
    view.setBackground(background);
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    (view as { dropPass: string }).dropPass = 'hologram';
    view.render(1 / 30);
    view.render(1 / 30);
    expect(warn).toHaveBeenCalledTimes(1);
    expect(String(warn.mock.calls[0][0])).toMatch(/dropPass = "hologram"/);
    expect(view.dropLenses.mesh.visible).toBe(true);
    warn.mockRestore();
    view.dispose();
  });

  it('createWindshield takes dropPass, and a bad one gets one message and the default', async () => {
    for (const [dropPass, expected] of [['normal-map', 0], ['sideways', 1]] as const) {
      const box = document.createElement('div');
      box.style.width = '160px';
      box.style.height = '90px';
      document.body.append(box);
      const messages: string[] = [];
      const windshield = createWindshield(box, { dropPass: dropPass as DropPass, params: { rainRate: 30 }, settle: 0, onMessage: (m) => messages.push(m) });
      await expect.poll(() => windshield.stats().frames, { timeout: 60_000, interval: 50 }).toBeGreaterThan(2);
      expect(messages.filter((m) => m.includes('dropPass')).length).toBe(expected);
      if (expected) expect(messages.find((m) => m.includes('dropPass'))).toMatch(/'lenses' or 'normal-map'/);
      windshield.dispose();
      box.remove();
    }
  });
});
