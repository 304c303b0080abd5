// WindshieldRenderer used on its own frames the glass as the widget does: the 'fit' field of view
// (fitFieldOfView) by default, refitted when the canvas or the glass changes shape, so the picture is
// glass to its edges instead of a small window framed by the car's dark interior.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { WindshieldRenderer, fitFieldOfView } from '../../src/render';
import { createTestPicture, createTestRenderer, createTestSim, destroyTestRenderer, readCanvas, TextureBackground } from '../helpers/renderHelpers';

/** Share of the canvas drawn as the car's interior around the glass (every channel below 32/255; the picture behind the glass is never that dark). */
function interiorShare(pixels: Uint8Array): number {
  let dark = 0;
  for (let k = 0; k < pixels.length; k += 4) if (pixels[k] < 32 && pixels[k + 1] < 32 && pixels[k + 2] < 32) dark++;
  return dark / (pixels.length / 4);
}

describe("WindshieldRenderer's field of view", () => {
  let cleanup: Array<() => void> = [];
  afterEach(() => {
    for (const done of cleanup.splice(0).reverse()) done();
    vi.restoreAllMocks();
  });

  function setUp(width: number, height: number, fov?: number | 'fit'): { view: WindshieldRenderer; sim: ReturnType<typeof createTestSim>; pixels: () => Uint8Array } {
    const renderer = createTestRenderer(width, height);
    const sim = createTestSim(4);
    const view = new WindshieldRenderer(renderer, sim, { fov, microDroplets: { url: null }, trail: { resolution: 64 } });
    const background = new TextureBackground(createTestPicture(), 16 / 9); // never darker than 40/255
    view.setBackground(background);
    cleanup.push(() => destroyTestRenderer(renderer), () => view.dispose(), () => background.dispose());
    return {
      view,
      sim,
      pixels: () => {
        view.render(1 / 60);
        return readCanvas(renderer);
      },
    };
  }

  it("fits the glass by default, and the picture is glass to its edges; 75° shows a framed window", () => {
    const fit = setUp(160, 90);
    expect(fit.view.fitsView).toBe(true);
    expect(fit.view.fov).toBeCloseTo(fitFieldOfView(fit.sim.glass, 160 / 90, 0.5), 9);
    const fitShare = interiorShare(fit.pixels());
    const wide = setUp(160, 90, 75);
    expect(wide.view.fitsView).toBe(false);
    const wideShare = interiorShare(wide.pixels());
    expect(fitShare).toBeLessThan(0.02);
    expect(wideShare).toBeGreaterThan(0.2);
  });

  it('refits when the canvas or the glass changes shape, and keeps a fixed angle when given one', () => {
    const { view, sim, pixels } = setUp(160, 90);
    view.setSize(90, 160);
    expect(view.fov).toBeCloseTo(fitFieldOfView(sim.glass, 90 / 160, 0.5), 9);
    sim.glass.height = 0.8; // the renderer follows the glass at its next frame
    pixels();
    expect(view.fov).toBeCloseTo(fitFieldOfView(sim.glass, 90 / 160, 0.5), 9);
    view.fov = 40;
    view.setSize(160, 90);
    expect(view.fov).toBe(40);
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    view.fov = Number.NaN;
    (view as { fov: unknown }).fov = 'wide';
    expect(warn).toHaveBeenCalledTimes(2);
    expect(String(warn.mock.calls[0][0])).toContain('fov');
    expect(view.fov).toBe(40);
    view.fov = 'fit';
    expect(view.fov).toBeCloseTo(fitFieldOfView(sim.glass, 160 / 90, 0.5), 9);
  });
});
