// What the layers do: drops change the image only where they are, moving drops clear a trail that
// rain refills, the wiper clears its swept sector, and the drops refract the video.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { DataUtils, VideoTexture, SRGBColorSpace, type WebGLRenderer } from 'three';
import { WindshieldRenderer } from '../../src/render';
import type { BackgroundSource } from '../../src/background/types';
import videoUrl from '../fixtures/road.webm?url';
import { screenPixel } from '../helpers/picture';
import {
  addDrop,
  createRenderRig,
  createTestMicroDroplets,
  createTestPicture,
  createTestRenderer,
  createTestSim,
  destroyTestRenderer,
  disposeRenderRig,
  readCanvas,
  TextureBackground,
  type TestSim,
} from '../helpers/renderHelpers';

const W = 192;
const H = 108;

/** Screen position (px, origin bottom left) and radius (px) of drop i. */
function dropOnScreen(view: WindshieldRenderer, sim: TestSim, i: number): { x: number; y: number; r: number } {
  const { x, y, distance } = screenPixel(view, sim.glass, sim.pool.posU[i], sim.pool.posV[i], W, H);
  const pixelsPerMetre = H / (2 * distance * Math.tan((view.camera.fov * Math.PI) / 360));
  return { x, y, r: sim.pool.radius[i] * sim.pool.stretch[i] * 1.6 * pixelsPerMetre };
}

/** Trail density at surface point (u, v). */
function densityAt(renderer: WebGLRenderer, view: WindshieldRenderer, sim: TestSim, u: number, v: number): number {
  const x = Math.min(view.trail.width - 1, Math.floor((u / sim.glass.width + 0.5) * view.trail.width));
  const y = Math.min(view.trail.height - 1, Math.floor((v / sim.glass.height) * view.trail.height));
  const texel = new Uint16Array(4);
  renderer.readRenderTargetPixels(view.trail.target, x, y, 1, 1, texel);
  return DataUtils.fromHalfFloat(texel[0]);
}

describe('renderer behaviour', () => {
  let renderer: WebGLRenderer;
  let sim: TestSim;
  let view: WindshieldRenderer;
  let background: TextureBackground;

  beforeEach(() => {
    ({ renderer, sim, view, background } = createRenderRig(W, H, { capacity: 64, picture: createTestPicture(), options: { fov: 75, microDroplets: { url: null }, trail: { resolution: 1024 } } }));
  });
  afterEach(() => disposeRenderRig({ renderer, sim, view, background }));

  it('drops change the image where they are and nowhere else', () => {
    view.fov = 10; // a 4 mm drop is several pixels wide
    view.render(1 / 30);
    const dry = readCanvas(renderer);
    addDrop(sim.pool, 0, 0.25, 0.002);
    addDrop(sim.pool, 0.02, 0.235, 0.0015);
    addDrop(sim.pool, -0.025, 0.262, 0.001);
    view.render(1 / 30);
    const wet = readCanvas(renderer);
    const drops = [0, 1, 2].map((i) => dropOnScreen(view, sim, i));
    const changedPerDrop = [0, 0, 0];
    let changedElsewhere = 0;
    for (let y = 0; y < H; y++) {
      for (let x = 0; x < W; x++) {
        const k = 4 * (y * W + x);
        const diff = Math.abs(dry[k] - wet[k]) + Math.abs(dry[k + 1] - wet[k + 1]) + Math.abs(dry[k + 2] - wet[k + 2]);
        if (diff <= 3) continue;
        const owner = drops.findIndex((d) => Math.hypot(x + 0.5 - d.x, y + 0.5 - d.y) <= d.r + 1.5);
        if (owner < 0) changedElsewhere++;
        else changedPerDrop[owner]++;
      }
    }
    expect(changedElsewhere).toBe(0);
    for (let i = 0; i < 3; i++) expect(changedPerDrop[i]).toBeGreaterThan(Math.PI * drops[i].r ** 2 * 0.2);
  });

  it('a drop that moved between frames is drawn where it is now (its rows go straight to the GPU)', () => {
    view.fov = 10;
    view.render(1 / 30);
    const dry = readCanvas(renderer);
    const i = addDrop(sim.pool, -0.02, 0.25, 0.002);
    view.render(1 / 30); // first upload: three's, whole texture
    const gl = renderer.getContext() as WebGL2RenderingContext;
    const upload = vi.spyOn(gl, 'texSubImage2D');
    view.render(1 / 30);
    sim.pool.posU[i] = 0.02; // 4 cm to the right
    view.render(1 / 30);
    // one direct upload per frame: the rows in use, from the drop array at offset 0
    const direct = upload.mock.calls.filter((call: unknown[]) => call.length === 10 && call[8] instanceof Float32Array);
    expect(direct.length).toBe(2);
    expect(direct[1].slice(0, 6)).toEqual([gl.TEXTURE_2D, 0, 0, 0, 1024, 1]);
    upload.mockRestore();
    const wet = readCanvas(renderer);
    const now = dropOnScreen(view, sim, i);
    sim.pool.posU[i] = -0.02;
    const before = dropOnScreen(view, sim, i);
    let changedNow = 0;
    let changedBefore = 0;
    for (let y = 0; y < H; y++) {
      for (let x = 0; x < W; x++) {
        const k = 4 * (y * W + x);
        const diff = Math.abs(dry[k] - wet[k]) + Math.abs(dry[k + 1] - wet[k + 1]) + Math.abs(dry[k + 2] - wet[k + 2]);
        if (diff <= 3) continue;
        if (Math.hypot(x + 0.5 - now.x, y + 0.5 - now.y) <= now.r + 1.5) changedNow++;
        if (Math.hypot(x + 0.5 - before.x, y + 0.5 - before.y) <= before.r + 1.5) changedBefore++;
      }
    }
    expect(changedNow).toBeGreaterThan(Math.PI * now.r ** 2 * 0.2);
    expect(changedBefore).toBe(0);
  });

  it('a moving drop leaves a clear streak that rain refills', () => {
    const i = addDrop(sim.pool, 0, 0.1, 0.002, 0, 0.6, 1.3);
    for (let frame = 0; frame < 8; frame++) {
      sim.pool.posV[i] += 0.6 / 30;
      view.render(1 / 30);
    }
    // the streak from v = 0.1 to 0.26, 2·R/√s ≈ 3.5 mm wide; untouched glass stays covered
    for (const v of [0.13, 0.18, 0.23]) expect(densityAt(renderer, view, sim, 0, v)).toBeLessThan(0.1);
    expect(densityAt(renderer, view, sim, 0.1, 0.18)).toBeCloseTo(1, 2);
    expect(densityAt(renderer, view, sim, 0, 0.4)).toBeCloseTo(1, 2);

    sim.pool.clear();
    sim.mist.coverageRate = 1; // 1/s: the cleared glass is 1 − e^(−t) covered again after t s
    view.settings.mistRefillGain = 1; // the rain's own rate (the look's default multiplies it)
    const history: number[] = [];
    for (let frame = 0; frame < 30; frame++) {
      view.render(1 / 30);
      if (frame % 10 === 9) history.push(densityAt(renderer, view, sim, 0, 0.18));
    }
    expect(history[0]).toBeGreaterThan(0.2);
    expect(history[1]).toBeGreaterThan(history[0]);
    expect(history[2]).toBeGreaterThan(history[1]);
    expect(history[2]).toBeGreaterThan(0.55);
    expect(history[2]).toBeLessThan(0.72);
  });

  it('a wiper stroke clears its swept sector', () => {
    const deg = Math.PI / 180;
    view.render(1 / 30);
    sim.wiper.moveTo(40 * deg);
    sim.wiper.moveTo(95 * deg);
    view.render(1 / 30);
    expect(Number.isNaN(sim.wiper.sweptFrom)).toBe(true); // consumed
    const polar = (angle: number, r: number) => [sim.wiper.pivotU + r * Math.cos(angle * deg), sim.wiper.pivotV + r * Math.sin(angle * deg)] as const;
    for (const [angle, r] of [[20, 0.3], [50, 0.2], [70, 0.45], [90, 0.35]] as const) {
      expect(densityAt(renderer, view, sim, ...polar(angle, r))).toBeLessThan(0.01);
    }
    for (const [angle, r] of [[120, 0.3], [150, 0.3], [8, 0.5]] as const) {
      expect(densityAt(renderer, view, sim, ...polar(angle, r))).toBeCloseTo(1, 2);
    }
    // beyond the blade's reach
    expect(densityAt(renderer, view, sim, ...polar(60, 0.58))).toBeCloseTo(1, 2);
    // nothing new swept: nothing more cleared, and rain refills
    sim.mist.coverageRate = 2;
    view.render(0.5);
    expect(densityAt(renderer, view, sim, ...polar(50, 0.2))).toBeGreaterThan(0.6);
  });

  it('the micro-droplet layer shows where the trail map is full and not where it is cleared', () => {
    const mist = createTestMicroDroplets(128, 600);
    view.microDroplets.setTexture(mist);
    view.render(1 / 30);
    const misted = readCanvas(renderer);
    view.settings.mist = false;
    view.render(1 / 30);
    const clear = readCanvas(renderer);
    let changed = 0;
    for (let k = 0; k < misted.length; k += 4) if (Math.abs(misted[k] - clear[k]) + Math.abs(misted[k + 2] - clear[k + 2]) > 3) changed++;
    expect(changed).toBeGreaterThan(W * H * 0.2);
    mist.dispose();
  });
});

class VideoBackground implements BackgroundSource {
  readonly texture: VideoTexture;
  readonly aspect: number;
  readonly ready = true;
  constructor(readonly video: HTMLVideoElement) {
    this.texture = new VideoTexture(video);
    this.texture.colorSpace = SRGBColorSpace;
    this.aspect = video.videoWidth / video.videoHeight;
  }
  update(): void {}
  dispose(): void {
    this.texture.dispose();
  }
}

function once(target: EventTarget, event: string): Promise<void> {
  return new Promise((resolve, reject) => {
    target.addEventListener(event, () => resolve(), { once: true });
    target.addEventListener('error', () => reject(new Error(`${event}: media error`)), { once: true });
  });
}

describe('refraction samples the video', () => {
  it('changing the video frame changes the refracted pixels', async () => {
    const video = document.createElement('video');
    video.muted = true;
    video.playsInline = true;
    video.preload = 'auto';
    video.src = videoUrl;
    await once(video, 'loadeddata');
    const renderer = createTestRenderer(W, H);
    const sim = createTestSim(16);
    // one large drop in the middle of the view
    addDrop(sim.pool, 0, 0.25, 0.003);
    const view = new WindshieldRenderer(renderer, sim, { microDroplets: { url: null }, trail: { resolution: 64 }, fov: 6 });
    const source = new VideoBackground(video);
    view.setBackground(source);
    const frameAt = async (t: number): Promise<Uint8Array> => {
      const seeked = once(video, 'seeked');
      // 'seeked' can fire before the new frame is ready to upload: wait for it to be presented
      // (requestVideoFrameCallback), with a short fallback, then a frame of the page
      const presented = new Promise<void>((resolve) => {
        const timer = setTimeout(resolve, 500);
        video.requestVideoFrameCallback?.(() => {
          clearTimeout(timer);
          resolve();
        });
      });
      video.currentTime = t;
      await seeked;
      await presented;
      await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
      source.texture.needsUpdate = true;
      view.render(1 / 30);
      return readCanvas(renderer);
    };
    // the fixture is 2 s long: two frames well inside it
    const a = await frameAt(0.4);
    const b = await frameAt(1.6);
    const d = dropOnScreen(view, sim, 0);
    let refractedChange = 0;
    let insideDrop = 0;
    for (let y = 0; y < H; y++) {
      for (let x = 0; x < W; x++) {
        if (Math.hypot(x + 0.5 - d.x, y + 0.5 - d.y) > d.r * 0.5) continue; // the lens's middle, not the rim
        insideDrop++;
        const k = 4 * (y * W + x);
        refractedChange += Math.abs(a[k] - b[k]) + Math.abs(a[k + 1] - b[k + 1]) + Math.abs(a[k + 2] - b[k + 2]);
      }
    }
    expect(insideDrop).toBeGreaterThan(20);
    expect(refractedChange / insideDrop).toBeGreaterThan(10);
    view.dispose();
    source.dispose();
    destroyTestRenderer(renderer);
  });
});
