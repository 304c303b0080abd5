// Offline, frame-exact rendering of a video made in the test (moving shapes): the output has the
// input's frames and frame times at the chosen size, differs from the dry-glass frame only where the
// drop mask is set, the drop list lies inside the mask, and the same seed gives the same truth.
import { describe, expect, it } from 'vitest';
import { ALL_FORMATS, BlobSource, Input, VideoSampleSink } from 'mediabunny';
import { renderOffline, type OfflineFrame, type OfflineRenderOptions, type OfflineResult } from '../../src/record/offline';
import { makeFixtureVideo } from './videoFixture';

const IN_W = 320;
const IN_H = 180;
const OUT_W = 384;
const OUT_H = 216;
const FRAMES = 8;
const FPS = 24;

async function decodeAll(blob: Blob): Promise<{ t: number; d: number; pixels: Uint8ClampedArray; width: number; height: number }[]> {
  const input = new Input({ source: new BlobSource(blob), formats: ALL_FORMATS });
  const track = (await input.getPrimaryVideoTrack())!;
  const ctx = new OffscreenCanvas(track.displayWidth, track.displayHeight).getContext('2d', { willReadFrequently: true })!;
  const out: { t: number; d: number; pixels: Uint8ClampedArray; width: number; height: number }[] = [];
  for await (const sample of new VideoSampleSink(track).samples()) {
    sample.draw(ctx, 0, 0);
    out.push({ t: sample.timestamp, d: sample.duration, pixels: ctx.getImageData(0, 0, track.displayWidth, track.displayHeight).data, width: track.displayWidth, height: track.displayHeight });
    sample.close();
  }
  input.dispose();
  return out;
}

/** Per pixel: is it within `radius` pixels of a pixel with coverage > `level`? */
function dilate(coverage: Float32Array, width: number, height: number, level: number, radius: number): Uint8Array {
  const out = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      if (coverage[y * width + x] <= level) continue;
      for (let dy = -radius; dy <= radius; dy++) {
        for (let dx = -radius; dx <= radius; dx++) {
          const xx = x + dx;
          const yy = y + dy;
          if (xx >= 0 && yy >= 0 && xx < width && yy < height) out[yy * width + xx] = 1;
        }
      }
    }
  }
  return out;
}

/** Difference of luma (Rec. 601), the part of a picture a 4:2:0 codec keeps at full resolution. */
function lumaDiff(a: ArrayLike<number>, b: ArrayLike<number>, p: number): number {
  const k = 4 * p;
  return Math.abs(0.299 * (a[k] - b[k]) + 0.587 * (a[k + 1] - b[k + 1]) + 0.114 * (a[k + 2] - b[k + 2]));
}

function pixelDiff(a: ArrayLike<number>, b: ArrayLike<number>, p: number): number {
  const k = 4 * p;
  return Math.max(Math.abs(a[k] - b[k]), Math.abs(a[k + 1] - b[k + 1]), Math.abs(a[k + 2] - b[k + 2]));
}

async function run(video: Blob, seed: number, stopAfter = Infinity): Promise<{ frames: OfflineFrame[]; result: OfflineResult; progress: number[]; cancelled: boolean }> {
  const frames: OfflineFrame[] = [];
  const progress: number[] = [];
  const cancel = new AbortController();
  const options: OfflineRenderOptions = {
    input: video,
    // heavy rain on a parked car: many drops, some running; no micro-droplet haze, so only drops change pixels
    scene: { preset: 'default', seed, params: { rainRate: 40, carSpeed: 0 }, look: { mist: false }, fov: 40 },
    width: OUT_W,
    height: OUT_H,
    warmup: 1.5,
    bitrate: 8e6,
    groundTruth: true,
    microDropletUrl: null,
    onFrame: (frame) => {
      frames.push(frame);
      if (frames.length >= stopAfter) cancel.abort();
    },
    signal: cancel.signal,
    onProgress: (p) => progress.push(p.done),
  };
  try {
    return { frames, result: await renderOffline(options), progress, cancelled: false };
  } catch (error) {
    if ((error as Error).name !== 'AbortError') throw error;
    return { frames, result: null as unknown as OfflineResult, progress, cancelled: true };
  }
}

describe('offline rendering', () => {
  it('renders every frame at the chosen size, frame-exact, changing only drop pixels, with ground truth that repeats for a seed', async () => {
    const video = await makeFixtureVideo(IN_W, IN_H, FRAMES, FPS);
    const input = await decodeAll(video);
    expect(input.length).toBe(FRAMES);

    const a = await run(video, 7);
    const { result } = a;
    expect(result.frames).toBe(FRAMES);
    expect(result.width).toBe(OUT_W);
    expect(result.height).toBe(OUT_H);
    expect(a.progress).toEqual(Array.from({ length: FRAMES }, (_, i) => i + 1));
    expect(result.timestamps).toEqual(input.map((f) => f.t));

    // the file: the input's frame count and frame times, at the output size
    const output = await decodeAll(result.video!);
    expect(output.length).toBe(FRAMES);
    for (let i = 0; i < FRAMES; i++) {
      expect(output[i].t).toBeCloseTo(input[i].t, 3);
      expect(output[i].width).toBe(OUT_W);
      expect(output[i].height).toBe(OUT_H);
    }

    let dropPixels = 0;
    let checkedDrops = 0;
    for (let i = 0; i < FRAMES; i++) {
      const truth = a.frames[i].groundTruth!;
      expect(a.frames[i].index).toBe(i);
      expect(a.frames[i].timestamp).toBe(input[i].t);
      const n = OUT_W * OUT_H;
      expect(truth.coverage.length).toBe(n);
      expect(truth.thickness.length).toBe(n);
      expect(truth.normal.length).toBe(2 * n);
      const near = dilate(truth.coverage, OUT_W, OUT_H, 0, 2);
      const solid = truth.coverage.map((c) => (c > 0.9 ? 1 : 0));
      // before encoding: outside the mask (and its antialiased rim) the rained frame is the dry frame
      let outside = 0;
      let outsideChanged = 0;
      let insideSum = 0;
      let inside = 0;
      for (let p = 0; p < n; p++) {
        if (!near[p]) {
          outside++;
          if (pixelDiff(truth.rained, truth.clean, p) > 2) outsideChanged++;
        } else if (solid[p]) {
          inside++;
          insideSum += pixelDiff(truth.rained, truth.clean, p);
          expect(truth.thickness[p]).toBeGreaterThan(0);
        }
      }
      expect(outsideChanged).toBe(0);
      expect(inside).toBeGreaterThan(50); // drops cover a fair share of the frame
      expect(insideSum / inside).toBeGreaterThan(8); // and the drops change what they cover
      dropPixels += inside;

      // after encoding: the same, beyond the codec's noise (blocks spill a few pixels past edges; 4:2:0
      // chroma blurs colour edges, so luma is compared)
      const wide = dilate(truth.coverage, OUT_W, OUT_H, 0, 6);
      let far = 0;
      let farNoisy = 0;
      let encodedInside = 0;
      let encodedInsideSum = 0;
      for (let p = 0; p < n; p++) {
        if (!wide[p]) {
          far++;
          if (lumaDiff(output[i].pixels, truth.clean, p) > 16) farNoisy++;
        } else if (solid[p]) {
          encodedInside++;
          encodedInsideSum += lumaDiff(output[i].pixels, truth.clean, p);
        }
      }
      expect(farNoisy / far).toBeLessThan(0.002);
      expect(encodedInsideSum / encodedInside).toBeGreaterThan(6);

      // the drop list: every drop of a pixel or more has its centre inside the mask; a drop whose
      // centre is out of the frame is listed because part of it shows in the instance image
      for (const drop of truth.drops) {
        expect(drop.radiusMm).toBeGreaterThan(0);
        if (drop.x < 0 || drop.y < 0 || drop.x >= OUT_W || drop.y >= OUT_H) {
          expect(truth.instance.includes(drop.instance), `drop ${drop.id} centred out of the frame at (${drop.x}, ${drop.y})`).toBe(true);
          continue;
        }
        if (drop.radiusPx < 1) continue;
        const p = Math.floor(drop.y) * OUT_W + Math.floor(drop.x);
        // a moving drop is smeared over the exposure (half the frame: the look's shutterAngle 180°):
        // its centre is covered for the share of it its radius makes of its way
        const way = Math.hypot(...drop.velocityPx) * (0.5 / FPS);
        const share = Math.min(1, drop.radiusPx / Math.max(way, 1e-9));
        expect(truth.coverage[p], `drop ${drop.id} at (${drop.x}, ${drop.y}), ${drop.radiusPx} px, way ${way.toFixed(1)} px`).toBeGreaterThan(0.35 * share); // (its edge antialiased over a pixel)
        checkedDrops++;
      }
    }
    expect(dropPixels).toBeGreaterThan(0);
    expect(checkedDrops).toBeGreaterThan(FRAMES * 5);
    // the dry frames follow the input's motion
    const c0 = a.frames[0].groundTruth!.clean;
    const cLast = a.frames[FRAMES - 1].groundTruth!.clean;
    let moved = 0;
    for (let p = 0; p < OUT_W * OUT_H; p++) if (pixelDiff(c0, cLast, p) > 40) moved++;
    expect(moved).toBeGreaterThan(500);

    // the same seed: identical masks, drop lists and frames; another seed: other drops
    const b = await run(video, 7);
    for (let i = 0; i < FRAMES; i++) {
      const ta = a.frames[i].groundTruth!;
      const tb = b.frames[i].groundTruth!;
      expect(tb.coverage).toEqual(ta.coverage);
      expect(JSON.stringify(tb.drops)).toBe(JSON.stringify(ta.drops));
      expect(tb.rained).toEqual(ta.rained);
    }
    const c = await run(video, 8, 1);
    expect(c.cancelled).toBe(true); // cancelled after its first frame: rejects with an AbortError
    expect(c.frames.length).toBe(1);
    expect(JSON.stringify(c.frames[0].groundTruth!.drops)).not.toBe(JSON.stringify(a.frames[0].groundTruth!.drops));
  }, 400_000);

  it('renders to MP4 too: the streamed file (its index at the end) decodes with the input\'s frame times', async () => {
    const video = await makeFixtureVideo(IN_W, IN_H, 4, FPS);
    const result = await renderOffline({ input: video, scene: { seed: 3 }, width: OUT_W, height: OUT_H, warmup: 0.2, format: 'mp4', microDropletUrl: null });
    expect(result.mimeType).toContain('video/mp4');
    const frames = await decodeAll(result.video!);
    expect(frames.length).toBe(4);
    frames.forEach((f, k) => expect(f.t).toBeCloseTo(result.timestamps[k], 3));
    expect(frames[0].width).toBe(OUT_W);
  });

  it('says what is wrong with a bad input or size', async () => {
    await expect(renderOffline({ input: new Blob([new Uint8Array(1000)]) })).rejects.toThrow(/could not be read as a video|no video track/);
    // a WebM of no frames declares no track: the same message, nothing rendered
    await expect(renderOffline({ input: await makeFixtureVideo(64, 36, 0, 10) })).rejects.toThrow('The input has no video track');
    const video = await makeFixtureVideo(64, 36, 2, 10);
    await expect(renderOffline({ input: video, width: 101, height: 50 })).rejects.toThrow('width 101 must be an even whole number of pixels in [16, 4096]');
    const controller = new AbortController();
    controller.abort();
    await expect(renderOffline({ input: video, signal: controller.signal })).rejects.toThrow('cancelled');
  });
});
