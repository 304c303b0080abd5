// An offline render takes the scene's look rows as the preset on screen does: the night preset's
// ACES tone mapping and bloom. One small dry frame (no warm-up: no drops, no mist) of a video made
// here, a white disc on a dark road-grey ground, read before encoding.
import { describe, expect, it } from 'vitest';
import { BufferTarget, CanvasSource, Output, WebMOutputFormat } from 'mediabunny';
import { renderOffline } from '../../src/record/offline';
import { resolveScene, type OfflineScene } from '../../src/record/scene';
import { sceneFileText } from '../../src/record/sceneFile';
import { defaultWindshieldSettings } from '../../src/render/settings';
import { presetLook } from '../../src/widget/presets';
import { presetParams } from '../../src/widget/controller';

const W = 128;
const H = 72;
const DISC = { x: 64, y: 36, r: 8 };

async function discVideo(): Promise<Blob> {
  const canvas = new OffscreenCanvas(W, H);
  const ctx = canvas.getContext('2d')!;
  const target = new BufferTarget();
  const output = new Output({ format: new WebMOutputFormat(), target });
  const source = new CanvasSource(canvas, { codec: 'vp9', bitrate: 4e6 });
  output.addVideoTrack(source, { frameRate: 10 });
  await output.start();
  for (let i = 0; i < 2; i++) {
    ctx.fillStyle = '#202020';
    ctx.fillRect(0, 0, W, H);
    ctx.fillStyle = '#ffffff';
    ctx.beginPath();
    ctx.arc(DISC.x, DISC.y, DISC.r, 0, 2 * Math.PI);
    ctx.fill();
    await source.add(i / 10, 1 / 10);
  }
  await output.finalize();
  return new Blob([target.buffer!], { type: 'video/webm' });
}

interface Frame {
  /** The brightest channel value of the frame. */
  brightest: number;
  /** Mean luma on a ring 2…5 px outside the disc's edge, where only the bloom's halo adds light. */
  halo: number;
  look: Record<string, unknown>;
}

async function render(video: Blob, scene: OfflineScene): Promise<Frame> {
  let rained: Uint8Array | null = null;
  const result = await renderOffline({
    input: video,
    scene: { fov: 75, ...scene, look: { specular: false, ...scene.look } },
    width: W,
    height: H,
    warmup: 0,
    maxFrames: 1,
    groundTruth: true,
    microDropletUrl: null,
    onFrame: (frame) => {
      rained = frame.groundTruth!.rained;
    },
  });
  const pixels = rained! as Uint8Array; // rows from the top
  let brightest = 0;
  let sum = 0;
  let n = 0;
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const k = 4 * (y * W + x);
      brightest = Math.max(brightest, pixels[k], pixels[k + 1], pixels[k + 2]);
      const d = Math.hypot(x + 0.5 - DISC.x, y + 0.5 - DISC.y) - DISC.r;
      if (d < 2 || d > 5) continue;
      sum += 0.2126 * pixels[k] + 0.7152 * pixels[k + 1] + 0.0722 * pixels[k + 2];
      n++;
    }
  }
  return { brightest, halo: sum / n, look: { ...result.scene.look } };
}

describe('offline rendering: the scene look', () => {
  it("renders the night preset with its tone mapping and bloom, and a scene's look rows over the preset's", async () => {
    const video = await discVideo();
    const day = await render(video, { preset: 'default' });
    const night = await render(video, { preset: 'night' });
    // a threshold the 8-bit video's white (linear 1) passes, so the bloom shows: with and without it
    const bloom = await render(video, { preset: 'night', look: { bloomThreshold: 0.5 } });
    const noBloom = await render(video, { preset: 'night', look: { bloomThreshold: 0.5, bloomStrength: 0 } });
    const clipped = await render(video, { preset: 'night', look: { toneMapping: 'none', bloomStrength: 0 } });
    console.log(
      `offline look: brightest day ${day.brightest}, night ${night.brightest}, night untoned ${clipped.brightest}; ` +
        `halo (mean luma 2–5 px out) night+threshold 0.5 ${bloom.halo.toFixed(2)}, without bloom ${noBloom.halo.toFixed(2)}`,
    );
    expect(night.look).toMatchObject({ toneMapping: 'aces', bloomStrength: 0.3, bloomThreshold: 2, bloomRadius: 0.04 });
    expect(day.look).toMatchObject({ toneMapping: 'none', bloomStrength: 0 });
    // the 8-bit path clips the white disc at 255; ACES maps linear 1 to about 0.80 (sRGB ≈ 232)
    expect(day.brightest).toBeGreaterThanOrEqual(250);
    expect(night.brightest).toBeLessThan(240);
    expect(night.brightest).toBeGreaterThan(200);
    expect(clipped.brightest).toBeGreaterThanOrEqual(250);
    // the bloom spreads the disc's light around it
    expect(bloom.halo - noBloom.halo).toBeGreaterThan(4);
  }, 300_000);

  it('renders a saved night scene file as the night preset: its tone mapping and bloom come back', async () => {
    const video = await discVideo();
    const look = { ...defaultWindshieldSettings(), ...presetLook('night'), specular: false, bloomThreshold: 0.5 };
    // the file names no preset: everything it renders with comes from the file itself
    const saved = JSON.parse(sceneFileText(presetParams('night'), look, false)) as OfflineScene;
    const fromFile = await render(video, saved);
    const preset = await render(video, { preset: 'night', look: { bloomThreshold: 0.5 } });
    console.log(`offline look: saved night scene brightest ${fromFile.brightest}, halo ${fromFile.halo.toFixed(2)}; night preset ${preset.brightest}, ${preset.halo.toFixed(2)}`);
    expect(fromFile.look).toEqual(look);
    expect(fromFile.brightest).toBe(preset.brightest);
    expect(fromFile.halo).toBeCloseTo(preset.halo, 6);
    expect(fromFile.brightest).toBeLessThan(240); // ACES, not the 8-bit path's clipped 255
  }, 300_000);

  it('reports a bad look row and keeps the preset value', () => {
    const scene = resolveScene({ preset: 'night', look: { toneMapping: 'sepia' as 'aces', bloomStrength: -1, exposure: 1 } });
    expect(scene.look).toMatchObject({ toneMapping: 'aces', bloomStrength: 0.3, exposure: 1 });
    expect(scene.warnings).toEqual([expect.stringMatching(/^look\.toneMapping: .*sepia.* is not one of none, aces, agx; left out$/), expect.stringMatching(/^look\.bloomStrength: -1 is outside/)]);
  });
});
