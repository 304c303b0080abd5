// Screenshots of the look, saved to test-results/screenshots/ for a person to judge.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { page } from 'vitest/browser';
import { RoadSceneSource } from '../../src/background/roadScene';
import { WindshieldRenderer } from '../../src/render';
import { createSimulation, type Simulation } from '../../src/sim';
import { dropMask, lumaDeviation } from '../helpers/picture';
import { createTestMicroDroplets, createTestRenderer, destroyTestRenderer, readCanvas } from '../helpers/renderHelpers';

const WIDTH = 640;
const HEIGHT = 360;

function scatterDrops(sim: Simulation, count: number, seed = 7): void {
  let s = seed;
  const random = (): number => ((s = (s * 16807) % 2147483647) / 2147483647);
  for (let i = 0; i < count; i++) {
    // diameters 1.5 … 6 mm, more small ones than large
    const radius = 0.00075 + 0.00225 * random() ** 2;
    sim.addDrop({ u: -0.48 + 0.96 * random(), v: 0.02 + 0.46 * random(), volume: (2 / 3) * Math.PI * radius ** 3 });
  }
}

async function shoot(renderer: { domElement: HTMLCanvasElement }, name: string): Promise<void> {
  await page.screenshot({ element: renderer.domElement, path: `../../test-results/screenshots/${name}.png` });
}

/** Mean absolute RGB difference of two frames over the pixels where `mask` is `where`. */
function meanDifference(a: Uint8Array, b: Uint8Array, mask: Uint8Array, where: number): number {
  let sum = 0;
  let n = 0;
  for (let k = 0; k < mask.length; k++) {
    if (mask[k] !== where) continue;
    for (let c = 0; c < 3; c++) sum += Math.abs(a[4 * k + c] - b[4 * k + c]);
    n += 3;
  }
  return n > 0 ? sum / n : 0;
}

const fraction = (mask: Uint8Array): number => mask.reduce((sum, m) => sum + m, 0) / mask.length;

describe('the look (screenshots)', () => {
  const cleanups: (() => void)[] = [];
  afterEach(() => {
    for (const c of cleanups.splice(0)) c();
  });

  async function setup(params: Parameters<typeof createSimulation>[0]) {
    await page.viewport(WIDTH + 40, HEIGHT + 40);
    const renderer = createTestRenderer(WIDTH, HEIGHT);
    const sim = createSimulation(params, { capacity: 4096 });
    const mist = createTestMicroDroplets();
    const view = new WindshieldRenderer(renderer, sim, { fov: 75, microDroplets: { texture: mist, tileSize: 0.02 } }); // stand-in caps of 60–300 µm
    const background = new RoadSceneSource({ width: 512, height: 256, samples: 0 });
    view.setBackground(background);
    view.setSize(WIDTH, HEIGHT);
    cleanups.push(() => {
      view.dispose();
      background.dispose();
      mist.dispose();
      destroyTestRenderer(renderer);
    });
    // the background is the test's: it advances it before each frame, as the player does
    const frame = (dt: number): void => {
      background.update(renderer, dt, sim.params.carSpeed / 3.6);
      view.render(dt);
    };
    return { renderer, sim, view, frame };
  }

  it('drops at rest', async () => {
    const errors = vi.spyOn(console, 'error');
    const { renderer, sim, view, frame } = await setup({ carSpeed: 0 });
    const big = 0.0016; // a 3 mm drop in the middle, for the macro shot
    sim.addDrop({ u: 0, v: 0.25, volume: (2 / 3) * Math.PI * big ** 3 });
    scatterDrops(sim, 600);
    for (let i = 0; i < 3; i++) {
      sim.update(1 / 30);
      frame(1 / 30);
    }
    await shoot(renderer, 'drops-at-rest');
    view.fov = 14; // close-up on the middle of the glass
    frame(1 / 30);
    await shoot(renderer, 'drops-at-rest-closeup');
    view.fov = 1.6; // a few drops, magnified
    frame(1 / 30);
    await shoot(renderer, 'drops-at-rest-macro');
    view.settings.debugView = 'drops';
    frame(1 / 30);
    await shoot(renderer, 'debug-drops-macro');
    expect(errors).not.toHaveBeenCalled();
  });

  it('drops blown up the glass at speed', async () => {
    const errors = vi.spyOn(console, 'error');
    const { renderer, sim, view, frame } = await setup({ carSpeed: 110, rainRate: 0 });
    // drawn sharp: the drop mask below (a render that advances no time) must be the drops' pixels
    // in the frame (tests/render/motionBlur.browser.test.ts covers the smear)
    view.settings.shutterAngle = 0;
    scatterDrops(sim, 600, 11);
    for (let i = 0; i < 5; i++) {
      sim.update(1 / 30);
      frame(1 / 30);
    }
    await shoot(renderer, 'drops-at-speed');
    const wet = readCanvas(renderer);
    view.settings.debugView = 'trail';
    view.render(0);
    await shoot(renderer, 'debug-trail-at-speed');
    view.settings.debugView = 'drops';
    view.render(0);
    const drops = dropMask(readCanvas(renderer));
    view.settings.debugView = 'none';
    view.fov = 20;
    view.render(0);
    await shoot(renderer, 'drops-at-speed-closeup');
    view.fov = 75;
    sim.pool.clear(); // the same glass, mist and trails, without the drops
    view.render(0);
    const dry = readCanvas(renderer);
    // a picture; drops on a part of it, and they change their own pixels, not the rest
    expect(lumaDeviation(wet)).toBeGreaterThan(10);
    expect(fraction(drops)).toBeGreaterThan(0.002); // ~0.5 %: thin streaks
    expect(fraction(drops)).toBeLessThan(0.5);
    const inside = meanDifference(wet, dry, drops, 1);
    const outside = meanDifference(wet, dry, drops, 0);
    expect(inside).toBeGreaterThan(2.5);
    expect(inside).toBeGreaterThan(5 * outside);
    expect(errors).not.toHaveBeenCalled();
  });

  it('after a wiper stroke', async () => {
    const errors = vi.spyOn(console, 'error');
    const { renderer, sim, view, frame } = await setup({ carSpeed: 30, rainRate: 8, wiperMode: 'high' });
    scatterDrops(sim, 800, 5);
    for (let i = 0; i < 16; i++) {
      sim.update(1 / 30);
      frame(1 / 30);
    }
    sim.set('wiperMode', 'off');
    await shoot(renderer, 'wiper-mid-stroke');
    for (let i = 0; i < 20; i++) {
      sim.update(1 / 30);
      frame(1 / 30);
    }
    await shoot(renderer, 'after-wiper-stroke');
    const picture = readCanvas(renderer);
    expect(lumaDeviation(picture)).toBeGreaterThan(10);
    // The swept glass (cleared in the trail map) holds far fewer drops than the glass the blade
    // has not reached: drop coverage per pixel in each, from the debug views of this frame.
    view.settings.debugView = 'trail';
    view.render(0);
    const trail = readCanvas(renderer);
    view.settings.debugView = 'drops';
    view.render(0);
    const drops = dropMask(readCanvas(renderer));
    let swept = 0;
    let sweptDrops = 0;
    let unswept = 0;
    let unsweptDrops = 0;
    for (let k = 0; k < drops.length; k++) {
      const density = trail[4 * k]; // 0 cleared … 255 covered; the dark grey around the glass is ~26
      if (density < 10) {
        swept++;
        sweptDrops += drops[k];
      } else if (density > 200) {
        unswept++;
        unsweptDrops += drops[k];
      }
    }
    expect(swept / drops.length).toBeGreaterThan(0.05);
    expect(unswept / drops.length).toBeGreaterThan(0.05);
    expect(unsweptDrops / unswept).toBeGreaterThan(0.01);
    expect(sweptDrops / swept).toBeLessThan(0.5 * (unsweptDrops / unswept));
    expect(errors).not.toHaveBeenCalled();
  });
});
