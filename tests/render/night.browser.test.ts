// The HDR path: lights above 1 refracted by the drops as bright points, the bloom's halo, and the
// 8-bit path left as it was. One small canvas, a hand-made HDR picture (dark road at 0.01, lights
// at 40, linear half floats) and hand-placed drops.
import { DataTexture, DataUtils, HalfFloatType, LinearFilter, LinearSRGBColorSpace, RGBAFormat, type WebGLRenderer } from 'three';
import { RoadSceneSource } from '../../src/background/roadScene';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { WindshieldRenderer } from '../../src/render';
import { bloomLevels } from '../../src/render/bloom';
import {
  TextureBackground,
  addDrop,
  createTestMicroDroplets,
  createTestPicture,
  createTestRenderer,
  createTestSim,
  destroyTestRenderer,
  readCanvas,
} from '../helpers/renderHelpers';
import { dropMask, lumaAt } from '../helpers/picture';

const WIDTH = 320;
const HEIGHT = 180;
const DARK = 0.01;
const LIGHT = 40;

class HdrBackground extends TextureBackground {
  readonly hdr = true;
}

/** A dark picture of the canvas's shape with a light disc (radius 2 texels) at each point; rows bottom up, like readPixels. */
function nightPicture(lights: Array<[number, number]>): DataTexture {
  const data = new Uint16Array(WIDTH * HEIGHT * 4);
  const dark = DataUtils.toHalfFloat(DARK);
  const light = DataUtils.toHalfFloat(LIGHT);
  const one = DataUtils.toHalfFloat(1);
  for (let y = 0; y < HEIGHT; y++) {
    for (let x = 0; x < WIDTH; x++) {
      const k = 4 * (y * WIDTH + x);
      const lit = lights.some(([lx, ly]) => (x + 0.5 - lx) ** 2 + (y + 0.5 - ly) ** 2 <= 4);
      data[k] = data[k + 1] = data[k + 2] = lit ? light : dark;
      data[k + 3] = one;
    }
  }
  const texture = new DataTexture(data, WIDTH, HEIGHT, RGBAFormat, HalfFloatType);
  texture.colorSpace = LinearSRGBColorSpace;
  texture.minFilter = LinearFilter;
  texture.magFilter = LinearFilter;
  texture.needsUpdate = true;
  return texture;
}

/** Pixel indices the 'drops' debug view shows covered, split into the canvas's left and right halves. */
function dropPixels(debugDrops: Uint8Array): { left: number[]; right: number[] } {
  const left: number[] = [];
  const right: number[] = [];
  const mask = dropMask(debugDrops);
  for (let k = 0; k < WIDTH * HEIGHT; k++) if (mask[k]) (k % WIDTH < WIDTH / 2 ? left : right).push(k);
  return { left, right };
}

function centroid(pixels: number[]): [number, number] {
  let x = 0;
  let y = 0;
  for (const k of pixels) {
    x += (k % WIDTH) + 0.5;
    y += Math.floor(k / WIDTH) + 0.5;
  }
  return [x / pixels.length, y / pixels.length];
}

/** Mean luma on the ring of pixels `d − ½ … d + ½` from (cx, cy). */
function ring(pixels: Uint8Array, cx: number, cy: number, d: number): number {
  let sum = 0;
  let n = 0;
  for (let y = Math.floor(cy - d - 1); y <= cy + d + 1; y++) {
    for (let x = Math.floor(cx - d - 1); x <= cx + d + 1; x++) {
      const r = Math.hypot(x + 0.5 - cx, y + 0.5 - cy);
      if (Math.abs(r - d) > 0.5 || x < 0 || y < 0 || x >= WIDTH || y >= HEIGHT) continue;
      sum += lumaAt(pixels, y * WIDTH + x);
      n++;
    }
  }
  return sum / n;
}

/** How far from (cx, cy) the rings stay brighter than `level` + 3 (8-bit levels): the halo's reach, px. */
function haloReach(pixels: Uint8Array, cx: number, cy: number, level: number): number {
  let reach = 0;
  for (let d = 1; d < 40; d++) if (ring(pixels, cx, cy, d) > level + 3) reach = d;
  return reach;
}

function memory(renderer: WebGLRenderer): { geometries: number; textures: number } {
  return { geometries: renderer.info.memory.geometries, textures: renderer.info.memory.textures };
}

describe('night: the HDR path', () => {
  const cleanups: (() => void)[] = [];
  afterEach(() => {
    for (const c of cleanups.splice(0)) c();
  });

  it('refracts lights as bright points, blooms them over some pixels, and leaves the 8-bit path as it was', () => {
    const errors = vi.spyOn(console, 'error');
    const warnings = vi.spyOn(console, 'warn');
    const renderer = createTestRenderer(WIDTH, HEIGHT);
    const baseline = memory(renderer);
    const sim = createTestSim(16);
    sim.wiper.outerRadius = sim.wiper.innerRadius; // no blade: its antialiased edges blend in linear light in the HDR path
    const mist = createTestMicroDroplets();
    // the paper's 75°, the picture's own field of view: dry glass shows the picture nearly 1:1
    const view = new WindshieldRenderer(renderer, sim, {
      fov: 75,
      settings: { mist: false, specular: false },
      microDroplets: { texture: mist, tileSize: 0.02 },
    });
    const day = new TextureBackground(createTestPicture(WIDTH, HEIGHT), WIDTH / HEIGHT);
    let night: HdrBackground | null = null;
    cleanups.push(() => {
      view.dispose();
      day.dispose();
      night?.dispose();
      mist.dispose();
      destroyTestRenderer(renderer);
    });
    view.setSize(WIDTH, HEIGHT);
    view.setBackground(day);
    const frame = (): Uint8Array => {
      view.render(0);
      return readCanvas(renderer);
    };

    // two drops of 25 mm radius (≈ 12 px across at this small size): one to put over a light, one over the dark road
    addDrop(sim.pool, -0.16, 0.3, 0.025);
    addDrop(sim.pool, 0.18, 0.16, 0.025);
    view.settings.debugView = 'drops';
    const drops = dropPixels(frame());
    view.settings.debugView = 'none';
    expect(drops.left.length).toBeGreaterThan(30);
    expect(drops.right.length).toBeGreaterThan(30);

    // --- the 8-bit path: the default look draws it, and a trip through the HDR path leaves it exactly as it was
    const before = frame();
    Object.assign(view.settings, { toneMapping: 'aces', bloomStrength: 0.5 });
    frame();
    Object.assign(view.settings, { toneMapping: 'none', bloomStrength: 0 });
    const after = frame();
    let roundTrip = 0;
    for (let i = 0; i < before.length; i++) roundTrip = Math.max(roundTrip, Math.abs(before[i] - after[i]));
    expect(roundTrip).toBe(0);
    // ...and the HDR path without tone mapping draws dry glass as the 8-bit path does (within
    // 1/255 of encode and ½ of dither)
    view.settings.exposure = 1e-6;
    const hdrFlat = frame();
    view.settings.exposure = 0;
    // the drops and 3 px around them (their soft edges blend in linear light in the HDR path, in
    // sRGB in the 8-bit path)
    const covered = new Uint8Array(WIDTH * HEIGHT);
    for (const k of [...drops.left, ...drops.right]) {
      for (let dy = -3; dy <= 3; dy++) for (let dx = -3; dx <= 3; dx++) covered[Math.min(Math.max(k + dy * WIDTH + dx, 0), WIDTH * HEIGHT - 1)] = 1;
    }
    let dryDifference = 0;
    for (let k = 0; k < WIDTH * HEIGHT; k++) {
      if (covered[k]) continue;
      for (let c = 0; c < 3; c++) {
        dryDifference = Math.max(dryDifference, Math.abs(before[4 * k + c] - hdrFlat[4 * k + c]));
      }
    }
    expect(dryDifference).toBeLessThanOrEqual(2);

    // --- the night picture: a light under the left drop's centre, one in the open at the top
    const [ax, ay] = centroid(drops.left);
    const [bx, by] = centroid(drops.right);
    const open: [number, number] = [WIDTH - 70, HEIGHT / 2 + 20];
    night = new HdrBackground(nightPicture([[ax, ay], open]), WIDTH / HEIGHT);
    view.setBackground(night);
    Object.assign(view.settings, { toneMapping: 'aces', exposure: 0, bloomStrength: 0 });
    const lit = frame();
    // the tone-mapped level of the dark road, on dry glass far from the lights
    const dryLevels: number[] = [];
    for (let k = 0; k < WIDTH * HEIGHT; k++) {
      const x = (k % WIDTH) + 0.5;
      const y = Math.floor(k / WIDTH) + 0.5;
      if (covered[k] || Math.hypot(x - ax, y - ay) < 30 || Math.hypot(x - open[0], y - open[1]) < 30) continue;
      dryLevels.push(lumaAt(lit, k));
    }
    dryLevels.sort((a, b) => a - b);
    const roadLevel = dryLevels[Math.floor(dryLevels.length / 2)];
    expect(roadLevel).toBeGreaterThan(5); // the dark road is tone-mapped, not black
    expect(roadLevel).toBeLessThan(60);
    // inside the drop over the light: a bright point, far above the road's level
    const centreMax = (pixels: number[], cx: number, cy: number): number => {
      const radius = Math.sqrt(pixels.length / Math.PI);
      let max = 0;
      for (const k of pixels) {
        if (Math.hypot((k % WIDTH) + 0.5 - cx, Math.floor(k / WIDTH) + 0.5 - cy) <= 0.6 * radius) max = Math.max(max, lumaAt(lit, k));
      }
      return max;
    };
    const overLight = centreMax(drops.left, ax, ay);
    const overRoad = centreMax(drops.right, bx, by);
    const brightPoints = drops.left.filter((k) => lumaAt(lit, k) > roadLevel + 100).length;
    expect(overLight).toBeGreaterThan(roadLevel + 150);
    expect(brightPoints).toBeGreaterThan(0);
    // a point, not the whole drop: the drop minifies the light
    expect(brightPoints).toBeLessThan(0.5 * drops.left.length);
    // the drop over the dark road stays near the road's level
    expect(overLight - overRoad).toBeGreaterThan(100);

    // --- bloom: the open light's halo falls off over some pixels with bloom, none without. The
    // light on screen: the brightest dry pixel (the glass shifts and tilts the picture a little).
    let brightest = -1;
    for (let k = 0; k < WIDTH * HEIGHT; k++) if (!covered[k] && (brightest < 0 || lumaAt(lit, k) > lumaAt(lit, brightest))) brightest = k;
    const openOnScreen: [number, number] = [(brightest % WIDTH) + 0.5, Math.floor(brightest / WIDTH) + 0.5];
    expect(Math.hypot(openOnScreen[0] - open[0], openOnScreen[1] - open[1])).toBeLessThan(25);
    open[0] = openOnScreen[0];
    open[1] = openOnScreen[1];
    expect(lumaAt(lit, brightest)).toBeGreaterThan(240);
    const reachOff = haloReach(lit, open[0], open[1], roadLevel);
    Object.assign(view.settings, { bloomStrength: 0.6, bloomThreshold: 1, bloomRadius: 0.1 });
    const bloomed = frame();
    const reachOn = haloReach(bloomed, open[0], open[1], roadLevel);
    expect(reachOff).toBeLessThanOrEqual(4); // the disc (2 px) and its bilinear edge
    expect(reachOn).toBeGreaterThan(12);
    expect(bloomLevels(0.1 * HEIGHT)).toBeGreaterThan(2);
    // it falls off: brighter near the light than further out
    expect(ring(bloomed, open[0], open[1], 5)).toBeGreaterThan(ring(bloomed, open[0], open[1], 12) + 2);
    // a wider radius reaches further
    view.settings.bloomRadius = 0.02;
    const tight = haloReach(frame(), open[0], open[1], roadLevel);
    expect(tight).toBeLessThan(reachOn);

    // bad look values are refused with a message and the last good value kept
    view.settings.bloomStrength = Number.NaN;
    view.settings.toneMapping = 'filmic' as never;
    frame();
    expect(view.settings.bloomStrength).toBe(0.6);
    expect(view.settings.toneMapping).toBe('aces');
    expect(warnings.mock.calls.some((call) => String(call[0]).includes('bloomStrength'))).toBe(true);
    expect(warnings.mock.calls.some((call) => String(call[0]).includes('toneMapping'))).toBe(true);
    console.log(JSON.stringify({ roadLevel, overLight, overRoad, brightPoints, dropPixels: drops.left.length, reachOff, reachOn, tight, dryDifference }));

    // the HDR targets, the bloom pyramid and the half-float copies are freed with the renderer
    view.dispose();
    day.dispose();
    night.dispose();
    mist.dispose();
    expect(memory(renderer)).toEqual(baseline);
    cleanups.length = 0;
    destroyTestRenderer(renderer);
    expect(errors).not.toHaveBeenCalled();
  });

  it('the night road has no seam across it: the lamps’ light and gloss change smoothly from row to row as we drive', () => {
    const renderer = createTestRenderer(64, 32);
    cleanups.push(() => destroyTestRenderer(renderer));
    const W = 256;
    const H = 128;
    const road = new RoadSceneSource({ width: W, height: H, samples: 0, mipmaps: false, lighting: 'night' });
    cleanups.push(() => road.dispose());
    const halves = new Uint16Array(W * H * 4);
    let worst = 0;
    // a few positions along a lamp period (the lamps stand every few tens of metres)
    for (let frame = 0; frame < 8; frame++) {
      road.update(renderer, 0.45, 60 / 3.6);
      renderer.readRenderTargetPixels((road as unknown as { target: Parameters<WebGLRenderer['readRenderTargetPixels']>[0] }).target, 0, 0, W, H, halves);
      // each row's mean brightness over the road (the lower rows; row 0 is the picture's bottom)
      const rows: number[] = [];
      for (let y = 4; y < 48; y++) {
        let sum = 0;
        for (let x = 0; x < W; x++) {
          const k = 4 * (y * W + x);
          sum += 0.2126 * DataUtils.fromHalfFloat(halves[k]) + 0.7152 * DataUtils.fromHalfFloat(halves[k + 1]) + 0.0722 * DataUtils.fromHalfFloat(halves[k + 2]);
        }
        rows.push(sum / W);
      }
      // a seam is a step between neighbouring rows far beyond the step to the rows around them
      for (let r = 2; r < rows.length - 3; r++) {
        const step = Math.abs(rows[r + 1] - rows[r]);
        const around = (Math.abs(rows[r] - rows[r - 1]) + Math.abs(rows[r + 2] - rows[r + 1])) / 2;
        const level = (rows[r] + rows[r + 1]) / 2;
        worst = Math.max(worst, (step - around) / level);
      }
    }
    console.log(`worst row step beyond its neighbours' on the night road: ${(100 * worst).toFixed(1)} % of the level`);
    expect(worst).toBeLessThan(0.15); // 74 % with the two-lamp sum's seam, 5 % without
  });

  it('the night road: lights far above 1 in half floats over a dark sky, and all of it disposed', () => {
    const renderer = createTestRenderer(64, 32);
    cleanups.push(() => destroyTestRenderer(renderer));
    const baseline = memory(renderer);
    const road = new RoadSceneSource({ width: 256, height: 128, samples: 0, mipmaps: false, lighting: 'night' });
    expect(road.hdr).toBe(true);
    expect(road.texture.type).toBe(HalfFloatType);
    road.update(renderer, 1 / 30, 60 / 3.6);
    expect(road.ready).toBe(true);
    const halves = new Uint16Array(256 * 128 * 4);
    renderer.readRenderTargetPixels((road as unknown as { target: Parameters<WebGLRenderer['readRenderTargetPixels']>[0] }).target, 0, 0, 256, 128, halves);
    let brightest = 0;
    const upper: number[] = [];
    for (let k = 0; k < 256 * 128; k++) {
      const value = Math.max(DataUtils.fromHalfFloat(halves[4 * k]), DataUtils.fromHalfFloat(halves[4 * k + 1]), DataUtils.fromHalfFloat(halves[4 * k + 2]));
      brightest = Math.max(brightest, value);
      if (Math.floor(k / 256) >= 120) upper.push(value); // the top rows: sky
    }
    upper.sort((a, b) => a - b);
    expect(brightest).toBeGreaterThan(10); // lamps and tail lights, not clipped at 1
    expect(upper[Math.floor(upper.length / 2)]).toBeLessThan(0.02); // a night sky
    // by day the same scene stays in 8 bits
    const dayRoad = new RoadSceneSource({ width: 64, height: 32, samples: 0 });
    expect(dayRoad.hdr).toBe(false);
    expect(dayRoad.texture.type).not.toBe(HalfFloatType);
    dayRoad.dispose();
    road.dispose();
    expect(memory(renderer)).toEqual(baseline);
  });
});
