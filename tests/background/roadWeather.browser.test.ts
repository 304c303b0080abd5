// The road scene's weather, read from its picture: the rain falling between the eye and the scene
// (road/rain.ts) and the spray behind the cars (road/spray.frag, sprayDensity()).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import { PerspectiveCamera, Vector3, WebGLRenderer } from 'three';
import { RoadSceneSource, type RoadSceneOptions } from '../../src/background/roadScene';
import { CARS, DEFAULT_FOV, EYE_HEIGHT, EYE_X, PITCH_DEGREES, SPRAY } from '../../src/background/road/layout';
import { carPosition, sprayDensity } from '../../src/background/road/traffic';
import { CAR_PARTS } from '../../src/background/road/props';
import { dropsLargerThan } from '../../src/background/road/rain';
import { lumaAt } from '../helpers/picture';

const W = 320;
const H = 180;
let renderer: WebGLRenderer;

beforeAll(() => {
  const canvas = document.createElement('canvas');
  canvas.width = W;
  canvas.height = H;
  renderer = new WebGLRenderer({ canvas, antialias: false });
});

afterAll(() => renderer.dispose());

interface Shot {
  luma: Float32Array; // top row first
  rgba: Uint8Array; // bottom row first (GL order)
}

/** The road after `seconds` at `speed` m/s in `rainRate` mm/h (one update, so travel and time are exact). */
function shoot(options: RoadSceneOptions, speed: number, seconds = 1, extra = 0): Shot {
  const road = new RoadSceneSource({ width: W, height: H, ...options });
  road.update(renderer, seconds, speed);
  if (extra > 0) road.update(renderer, extra, speed);
  const rgba = new Uint8Array(W * H * 4);
  renderer.readRenderTargetPixels(road.readbackTarget(), 0, 0, W, H, rgba);
  road.dispose();
  const luma = new Float32Array(W * H);
  for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) luma[y * W + x] = lumaAt(rgba, (H - 1 - y) * W + x);
  return { luma, rgba };
}

/** Pixels (top row first) whose luma differs by at least `levels`, within columns [x0, x1). */
function changed(a: Shot, b: Shot, levels = 2, x0 = 0, x1 = W): Uint8Array {
  const mask = new Uint8Array(W * H);
  for (let y = 0; y < H; y++) for (let x = Math.round(x0); x < Math.round(x1); x++) mask[y * W + x] = Math.abs(a.luma[y * W + x] - b.luma[y * W + x]) >= levels ? 1 : 0;
  return mask;
}

function fraction(mask: Uint8Array): number {
  return mask.reduce((sum, m) => sum + m, 0) / mask.length;
}

/** P(the pixel `dx`, `dy` away is set | this one is): how a mask's marks run. */
function neighbour(mask: Uint8Array, dx: number, dy: number): number {
  let set = 0;
  let both = 0;
  for (let y = 1; y < H - 1; y++) {
    for (let x = 1; x < W - 1; x++) {
      if (!mask[y * W + x]) continue;
      set++;
      both += mask[(y + dy) * W + x + dx];
    }
  }
  return set === 0 ? 0 : both / set;
}

/**
 * The dominant direction of the marks in `b` − `a` within columns [x0, x1), degrees from the
 * vertical, + where they run down to the right: from the structure tensor of the difference's
 * gradient (the marks run across their gradient).
 */
function streakAngle(a: Shot, b: Shot, x0: number, x1: number): number {
  const d = (x: number, y: number) => b.luma[y * W + x] - a.luma[y * W + x];
  let xx = 0;
  let yy = 0;
  let xy = 0;
  for (let y = 1; y < H - 1; y++) {
    for (let x = Math.max(1, Math.round(x0)); x < Math.min(W - 1, Math.round(x1)); x++) {
      const gx = (d(x + 1, y) - d(x - 1, y)) / 2;
      const gy = (d(x, y + 1) - d(x, y - 1)) / 2; // y grows downwards
      xx += gx * gx;
      yy += gy * gy;
      xy += gx * gy;
    }
  }
  const gradient = 0.5 * Math.atan2(2 * xy, xx - yy); // from the x axis, towards +y (down)
  // the marks run at gradient + 90°: from the vertical (down), + towards +x
  return (-gradient * 180) / Math.PI;
}

async function save(shot: Shot, name: string): Promise<void> {
  const canvas = document.createElement('canvas');
  canvas.width = W;
  canvas.height = H;
  canvas.style.display = 'block';
  const image = new ImageData(W, H);
  for (let y = 0; y < H; y++) image.data.set(shot.rgba.subarray((H - 1 - y) * W * 4, (H - y) * W * 4), y * W * 4);
  canvas.getContext('2d')!.putImageData(image, 0, 0);
  document.body.style.margin = '0';
  document.body.appendChild(canvas);
  await page.viewport(W, H);
  await page.elementLocator(canvas).screenshot({ path: `../../test-results/screenshots/${name}.png` });
  canvas.remove();
}

describe('falling rain', () => {
  it('counts Marshall–Palmer drops over 0.5 mm: more as the rain grows', () => {
    // N0 / Λ · e^(−Λ · 0.5), Λ = 4.1 R^−0.21 (docs/physics.md)
    const expected = (rate: number) => (8000 / (4.1 * rate ** -0.21)) * Math.exp(-4.1 * rate ** -0.21 * 0.5);
    for (const rate of [2, 8, 35]) expect(dropsLargerThan(0.5, rate)).toBeCloseTo(expected(rate), 6);
    expect(dropsLargerThan(0.5, 0)).toBe(0);
    expect(dropsLargerThan(0.5, 8)).toBeGreaterThan(dropsLargerThan(0.5, 2));
  });

  it('draws more rain the harder it rains, none when dry', async () => {
    const options = { lighting: 'night', traffic: false } as const;
    const dry = shoot({ ...options, rainRate: 0 }, 0);
    expect(fraction(changed(dry, shoot({ ...options, rainRate: 0 }, 0)))).toBe(0);
    const wets = [2, 8, 35].map((rainRate) => shoot({ ...options, rainRate }, 0));
    const fractions = wets.map((wet) => fraction(changed(dry, wet)));
    // the light the streaks add: more drops to a streak (and, in light rain, more streaks)
    const light = wets.map((wet) => wet.luma.reduce((sum, y, i) => sum + Math.abs(y - dry.luma[i]), 0) / (W * H));
    console.log(`streak pixels at 2, 8, 35 mm/h: ${fractions.map((f) => (100 * f).toFixed(2)).join(', ')} %; mean change ${light.map((l) => l.toFixed(3)).join(', ')} levels`);
    expect(fractions[0]).toBeGreaterThan(0.005);
    expect(fractions[1]).toBeGreaterThan(fractions[0] * 1.2);
    expect(light[1]).toBeGreaterThan(light[0] * 1.3);
    expect(light[2]).toBeGreaterThan(light[1] * 1.3);
    await save(shoot({ ...options, rainRate: 35 }, 25), 'road-rain-night');
  });

  it('falls as streaks, vertical when parked, fanning out from the heading at speed', () => {
    const options = { lighting: 'night', traffic: false, rainRate: 8 } as const;
    const dryParked = shoot({ ...options, rainRate: 0 }, 0);
    const wetParked = shoot(options, 0);
    const parked = changed(dryParked, wetParked, 2, W / 3, (2 * W) / 3);
    // 3 px away: along a streak (about ten pixels long here) or beside it (one or two wide)
    const down = neighbour(parked, 0, 3);
    const across = neighbour(parked, 3, 0);
    const still = [streakAngle(dryParked, wetParked, W / 6, W / 2), streakAngle(dryParked, wetParked, W / 2, (5 * W) / 6)];
    console.log(`parked: P(below) ${down.toFixed(2)}, P(beside) ${across.toFixed(2)}; angles ${still.map((x) => x.toFixed(1)).join(', ')}°`);
    expect(down).toBeGreaterThan(0.3);
    expect(down).toBeGreaterThan(3 * across);
    for (const angle of still) expect(Math.abs(angle)).toBeLessThan(4);
    // at 25 m/s a streak left of the heading runs down to the left, one right of it down to the
    // right (within the low beams' reach, where the night shows them)
    const dry = shoot({ ...options, rainRate: 0 }, 25);
    const wet = shoot(options, 25);
    const left = streakAngle(dry, wet, W / 6, W / 2);
    const right = streakAngle(dry, wet, W / 2, (5 * W) / 6);
    console.log(`at 25 m/s: streaks at ${left.toFixed(1)}° left of the heading, ${right.toFixed(1)}° right of it`);
    expect(left).toBeLessThan(-8);
    expect(right).toBeGreaterThan(8);
  });

  it('moves with time while it rains, even parked; a dry parked scene stays still', () => {
    const wet = { rainRate: 8, traffic: false } as const;
    const a = shoot(wet, 0, 1);
    const b = shoot(wet, 0, 1, 0.1);
    expect(fraction(changed(a, b, 1))).toBeGreaterThan(0.001);
    const dry = { rainRate: 0, traffic: false } as const;
    expect(fraction(changed(shoot(dry, 0, 1), shoot(dry, 0, 1, 0.1), 1))).toBe(0);
  });

  it('shows against the dark woods by day', () => {
    const options = { traffic: false } as const;
    const mask = changed(shoot({ ...options, rainRate: 0 }, 0), shoot({ ...options, rainRate: 35 }, 0), 1);
    console.log(`day streak pixels at 35 mm/h: ${(100 * fraction(mask)).toFixed(2)} %`);
    expect(fraction(mask)).toBeGreaterThan(0.002);
  });
});

describe('spray behind the cars', () => {
  it('grows with the speed squared up to full speed and with the water on the road', () => {
    expect(sprayDensity(0, 8)).toBe(0);
    expect(sprayDensity(25, 0)).toBe(0);
    expect(sprayDensity(Number.NaN, 8)).toBe(0);
    expect(sprayDensity(12.5, 8) / sprayDensity(25, 8)).toBeCloseTo(0.25, 12);
    expect(sprayDensity(40, 8)).toBe(sprayDensity(25, 8));
    expect(sprayDensity(25, 35)).toBeGreaterThan(sprayDensity(25, 2));
    expect(sprayDensity(25, 1000)).toBeCloseTo(SPRAY.peak, 6);
  });

  it('veils the road and the car behind its rear wheels, more at speed', async () => {
    // where the nearest car's rear wheels meet the road, 1 m behind its bumper
    const camera = new PerspectiveCamera(DEFAULT_FOV, W / H, 0.1, 600);
    camera.position.set(EYE_X, EYE_HEIGHT, 0);
    camera.rotation.set((PITCH_DEGREES * Math.PI) / 180, 0, 0);
    camera.updateMatrixWorld();
    const box = (travel: number) => {
      const car = carPosition(CARS[0], travel, new Vector3());
      const rear = car.z + CAR_PARTS.bumper.z + 1;
      const corners = [
        new Vector3(car.x - 1.1, 0.05, rear),
        new Vector3(car.x + 1.1, 0.7, rear),
      ].map((p) => p.project(camera));
      const px = (ndc: number) => Math.round(((ndc + 1) / 2) * W);
      const py = (ndc: number) => Math.round(((1 - ndc) / 2) * H);
      return { x0: px(corners[0].x), x1: px(corners[1].x), y0: py(corners[1].y), y1: py(corners[0].y) };
    };
    const mean = (shot: Shot, r: { x0: number; x1: number; y0: number; y1: number }) => {
      let sum = 0;
      let n = 0;
      for (let y = r.y0; y < r.y1; y++) for (let x = r.x0; x < r.x1; x++, n++) sum += shot.luma[y * W + x];
      return sum / n;
    };
    const rise = (speed: number) => {
      const region = box(speed); // travel = speed × 1 s
      return mean(shoot({ rainRate: 8 }, speed), region) - mean(shoot({ rainRate: 0 }, speed), region);
    };
    const [slow, fast] = [8, 25].map(rise);
    const region = box(25);
    console.log(`spray region ${region.x1 - region.x0}×${region.y1 - region.y0} px: luma +${slow.toFixed(1)} at 8 m/s, +${fast.toFixed(1)} at 25 m/s`);
    expect(region.x1 - region.x0).toBeGreaterThan(10);
    expect(fast).toBeGreaterThan(8);
    expect(fast).toBeGreaterThan(2 * slow);
    // the spray is behind the car: the sky above it is as it was, but for the rain
    const sky = { x0: region.x0, x1: region.x1, y0: 2, y1: 12 };
    expect(Math.abs(mean(shoot({ rainRate: 8 }, 25), sky) - mean(shoot({ rainRate: 0 }, 25), sky))).toBeLessThan(1.5);
    await save(shoot({ rainRate: 8 }, 25), 'road-spray-day');
  });
});
