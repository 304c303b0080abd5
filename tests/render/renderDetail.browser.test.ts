// The details of the picture (issue: the first impression, part 2): the bead of water ahead of the
// blade, measured in the rendered image.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import type { DataTexture, WebGLRenderer } from 'three';
import { Look, WindshieldRenderer } from '../../src/render';
import { createSimulation } from '../../src/sim';
import { StatsReadout } from '../../src/demo/stats';
import { WindshieldPlayer } from '../../src/widget/player';
import { SEAM_COLOR, SEAM_HALF_WIDTH, SplitViews } from '../../src/widget/views';
import { WetnessField } from '../../src/sim/fields/wetness';
import { brightPicture, lumaAt, renderDropMask, screenPixel } from '../helpers/picture';
import {
  addDrop,
  createRenderRig,
  createTestMicroDroplets,
  createTestRenderer,
  createTestSim,
  destroyTestRenderer,
  disposeRenderRig,
  readCanvas,
  TextureBackground,
  type TestSim,
} from '../helpers/renderHelpers';

const W = 320;
const H = 180;

/** The bright picture behind the glass: sRGB 170–230 from the bottom up, a checker 10 levels lighter. */
const bright = (): DataTexture => brightPicture({ from: 170, to: 230, checker: 10 });

/** Index of the screen pixel (origin bottom left) of surface point (u, v) on the test glass, or null within 2 px of the edge or off screen. */
function pixelAt(view: WindshieldRenderer, sim: TestSim, u: number, v: number): number | null {
  const p = screenPixel(view, sim.glass, u, v, W, H);
  const x = Math.round(p.x - 0.5);
  const y = Math.round(p.y - 0.5);
  return x >= 2 && x < W - 2 && y >= 2 && y < H - 2 ? y * W + x : null;
}

describe('picture details', () => {
  let renderer: WebGLRenderer;
  let sim: TestSim;
  let view: WindshieldRenderer;
  let background: TextureBackground;

  beforeEach(() => {
    ({ renderer, sim, view, background } = createRenderRig(W, H, { capacity: 512, picture: bright(), options: { microDroplets: { url: null }, trail: { resolution: 256 } }, mist: false }));
  });
  afterEach(() => disposeRenderRig({ renderer, sim, view, background }));

  it('the water the blade carries is a continuous bead along its leading edge that grows with the water collected', async () => {
    view.fov = 15; // ~0.7 mm of glass a pixel
    const w = sim.wiper;
    w.angle = Math.atan2(0.25 - w.pivotV, 0.03); // through the middle of the view
    const along = [Math.cos(w.angle), Math.sin(w.angle)];
    const ahead = [-along[1], along[0]]; // towards +angle: the blade moves that way
    const rubber = 0.0035;
    /** Carried drops every 3 cm along the blade (as Wiper.carry() leaves them: just ahead of it), `volume` m³ each. */
    const load = (volume: number): void => {
      sim.pool.clear();
      const radius = Math.cbrt((3 * volume) / (2 * Math.PI));
      for (let r = w.innerRadius + 0.01; r < w.outerRadius; r += 0.03) {
        const off = 1.05 * (rubber + radius);
        const i = addDrop(sim.pool, w.pivotU + r * along[0] + off * ahead[0], w.pivotV + r * along[1] + off * ahead[1], radius);
        sim.pool.volume[i] = volume;
        sim.pool.wiped[i] = 1;
      }
    };
    load(0);
    sim.pool.clear();
    view.render(1 / 30);
    const dry = readCanvas(renderer);
    const frames: Uint8Array[] = [];
    const volumes = [10e-9, 60e-9];
    for (const volume of volumes) {
      load(volume);
      view.render(1 / 30);
      frames.push(readCanvas(renderer));
      expect(view.wiper.carriedVolume).toBeCloseTo(volume * sim.pool.count, 15);
    }
    await page.screenshot({ element: renderer.domElement, path: '../../test-results/screenshots/detail-ridge.png' });
    // samples along the leading edge, 0.4 mm ahead of the rubber (inside a bead 0.2 mm wide), every 2 mm of blade on screen
    const edge: number[] = [];
    for (let r = w.innerRadius; r <= w.outerRadius; r += 0.002) {
      const k = pixelAt(view, sim, w.pivotU + r * along[0] + (rubber + 0.0004) * ahead[0], w.pivotV + r * along[1] + (rubber + 0.0004) * ahead[1]);
      if (k !== null) edge.push(k);
    }
    expect(edge.length).toBeGreaterThan(40);
    const changedArea = (frame: Uint8Array): number => {
      let n = 0;
      for (let k = 0; k < W * H; k++) if (Math.abs(lumaAt(frame, k) - lumaAt(dry, k)) > 6) n++;
      return n;
    };
    const fractions = frames.map((frame) => edge.filter((k) => Math.abs(lumaAt(frame, k) - lumaAt(dry, k)) > 6).length / edge.length);
    const areas = frames.map(changedArea);
    // a continuous bead: (nearly) every edge sample differs from the glass without it, drops 3 cm apart
    expect(fractions[0]).toBeGreaterThan(0.9);
    expect(fractions[1]).toBeGreaterThan(0.9);
    // 6× the water: a bead √6 ≈ 2.4× as wide (its cross-section holds the volume)
    expect(areas[1]).toBeGreaterThan(1.6 * areas[0]);
    // the carried drops are not drawn as lenses of their own
    const mask = renderDropMask(view, renderer);
    expect(mask.reduce((sum, m) => sum + m, 0)).toBe(0);
    // dropped at the stroke's end: released, the drops are lenses again and the bead is gone
    for (let i = 0; i < sim.pool.count; i++) sim.pool.wiped[i] = 0;
    view.render(1 / 30);
    expect(view.wiper.ridge.visible).toBe(false);
    expect(view.wiper.carriedVolume).toBe(0);
  });

  it('a running drop leaves a wet path on untreated glass, a clean one on coated glass', async () => {
    view.dispose();
    view.fov = 30;
    const mist = createTestMicroDroplets(128, 600);
    /** The glass after one drop ran from v = 0.31 to 0.19 at u = 0 (r 2 mm), the drop gone; `wets`: the simulation keeps its film. */
    const run = async (wets: boolean, withMist = true): Promise<Uint8Array> => {
      const field = new WetnessField();
      field.configure(wets, sim.glass.width, sim.glass.height, 30, 0.2);
      const glass = Object.assign(createTestSim(64), { wetness: field });
      const v = new WindshieldRenderer(renderer, glass, { microDroplets: { texture: mist }, trail: { resolution: 1024 }, fov: 30 }); // 1 mm trail texels
      v.settings.mist = withMist;
      v.setBackground(background);
      v.render(0);
      const i = addDrop(glass.pool, 0, 0.31, 0.002, 0, -0.3);
      glass.pool.speed[i] = 0.3;
      for (let frame = 1; frame <= 12; frame++) {
        glass.pool.posV[i] = 0.31 - 0.01 * frame;
        field.setTime(frame / 30);
        if (wets) field.wet(0, glass.pool.posV[i], 0.002); // what the simulation writes under a moving drop on untreated glass
        v.render(1 / 30);
      }
      glass.pool.clear();
      field.setTime(0.5);
      v.render(1 / 30);
      const pixels = readCanvas(renderer);
      await page.screenshot({ element: renderer.domElement, path: `../../test-results/screenshots/detail-wet-path-${wets ? 'untreated' : withMist ? 'coated' : 'dry'}.png` });
      v.dispose();
      return pixels;
    };
    const dry = await run(false, false);
    const coated = await run(false);
    const untreated = await run(true);
    // the path's pixels (u = 0, v 0.21 … 0.29) and the misted glass beside it (u = ±2 cm)
    const difference = (a: Uint8Array, b: Uint8Array, u: number): number => {
      let sum = 0;
      let n = 0;
      for (let p = 0.21; p <= 0.29; p += 0.002) {
        const k = pixelAt(view, sim, u, p);
        if (k === null) continue;
        sum += Math.abs(lumaAt(a, k) - lumaAt(b, k));
        n++;
      }
      return sum / n;
    };
    const mistLevel = (difference(coated, dry, 0.02) + difference(coated, dry, -0.02)) / 2;
    expect(mistLevel).toBeGreaterThan(6); // the mist shows beside the path
    // coated glass: the drop cleared the mist off its path (Lotus effect): dry glass there
    expect(difference(coated, dry, 0)).toBeLessThan(0.25 * mistLevel);
    // untreated glass: a wet film, not clean glass
    expect(difference(untreated, dry, 0)).toBeGreaterThan(0.5 * mistLevel);
    expect(difference(untreated, coated, 0)).toBeGreaterThan(0.5 * mistLevel);
    mist.dispose();
    view = new WindshieldRenderer(renderer, sim, { microDroplets: { url: null } }); // for afterEach
  });
});

describe('the split view', () => {
  it('draws a divider at the seam, and each half clips its own drops there', () => {
    const renderer = createTestRenderer(W, H);
    const background = new TextureBackground(bright(), 16 / 9);
    const coated = createSimulation({ rainRate: 0, carSpeed: 0 });
    const untreated = createSimulation({ rainRate: 0, carSpeed: 0 });
    const options = { look: new Look({ mist: false }, () => {}), dropPass: 'lenses' as const, microDropletUrl: null, fov: 20, onMapError: () => {} };
    const views = new SplitViews(renderer, coated, () => untreated, options, true, background, W, H);
    const frame = (): Uint8Array => {
      views.render(0);
      return readCanvas(renderer);
    };
    const clean = frame();
    // one large drop straddling the seam (u = 0 is the middle column), on either glass in turn
    addDrop(coated.pool, 0, 0.25, 0.006);
    const right = frame();
    coated.pool.clear();
    addDrop(untreated.pool, 0, 0.25, 0.006);
    const left = frame();
    const half = W / 2;
    const seam = { r: Math.round(SEAM_COLOR.clone().convertLinearToSRGB().r * 255) };
    let seamPixels = 0;
    let seamOff = 0;
    let leaked = 0;
    const drawn = [0, 0];
    for (let y = 0; y < H; y++) {
      for (let x = 0; x < W; x++) {
        const k = 4 * (y * W + x);
        if (x >= half - SEAM_HALF_WIDTH && x < half + SEAM_HALF_WIDTH) {
          for (const p of [clean, right, left]) {
            seamPixels++;
            if (Math.abs(p[k] - seam.r) > 1 || Math.abs(p[k + 1] - seam.r) > 1 || Math.abs(p[k + 2] - seam.r) > 1) seamOff++;
          }
          continue;
        }
        // a drop on one glass changes nothing on the other half
        const changedRight = Math.abs(right[k] - clean[k]) + Math.abs(right[k + 1] - clean[k + 1]) > 3;
        const changedLeft = Math.abs(left[k] - clean[k]) + Math.abs(left[k + 1] - clean[k + 1]) > 3;
        if (x < half ? changedRight : changedLeft) leaked++;
        if (x >= half && changedRight) drawn[1]++;
        if (x < half && changedLeft) drawn[0]++;
      }
    }
    expect(seamPixels).toBe(3 * 2 * SEAM_HALF_WIDTH * H);
    expect(seamOff).toBe(0); // the seam columns are the divider's colour, top to bottom
    expect(leaked).toBe(0); // no drop straddles the seam
    expect(drawn[0]).toBeGreaterThan(50); // each drop is drawn on its own side
    expect(drawn[1]).toBeGreaterThan(50);
    views.dispose();
    background.dispose();
    destroyTestRenderer(renderer);
  });
});

describe('the demo stats readout', () => {
  it('counts the drops after a scripted advance()', async () => {
    const canvas = document.createElement('canvas');
    canvas.style.width = '160px';
    canvas.style.height = '90px';
    document.body.append(canvas);
    const player = new WindshieldPlayer({ params: { rainRate: 40, carSpeed: 0 }, paused: true });
    const element = document.createElement('div');
    const stats = new StatsReadout(element, 100);
    player.onFrame = (p) => stats.update(p);
    player.attach(canvas);
    player.advance(2, 0.1);
    const drops = player.stats().drops;
    expect(drops).toBeGreaterThan(0);
    await expect.poll(() => element.textContent, { timeout: 10_000 }).toContain(` ${drops} drops`);
    expect(element.textContent).toContain('paused');
    player.dispose();
    canvas.remove();
  });
});
