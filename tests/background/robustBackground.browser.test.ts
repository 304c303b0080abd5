// The backgrounds at their edges: addresses a picture cannot come from, a page where a picture was
// expected, a picture far larger than any canvas, a video that stalls while the simulation runs at
// another pace, a file in a codec no browser plays, and many switches back and forth to the road.
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { WebGLRenderer } from 'three';
import { RoadSceneSource } from '../../src/background/roadScene';
import { VideoSource } from '../../src/background/videoSource';
import { ImageSource, MAX_PICTURE_SIZE } from '../../src/background/imageSource';
import { createBackground } from '../../src/background/fallback';
import roadWebm from '../fixtures/road.webm?url';
import { commands } from 'vitest/browser';
import { createWindshield } from '../../src/widget/controller';

declare module 'vitest/browser' {
  interface BrowserCommands {
    /** The fixtures' folder on another origin whose server sends no CORS header (vitest.config.ts). */
    serveWithoutCors: () => Promise<string>;
  }
}

let renderer: WebGLRenderer;

beforeAll(() => {
  const canvas = document.createElement('canvas');
  canvas.width = 160;
  canvas.height = 90;
  renderer = new WebGLRenderer({ canvas, antialias: false });
});

afterAll(() => {
  renderer.dispose();
});

const sleep = (ms: number): Promise<void> => new Promise((resolve) => setTimeout(resolve, ms));

describe('addresses', () => {
  it('javascript: and about: addresses are refused as such, not reported as a CORS refusal', async () => {
    for (const url of ['javascript:alert(1)', 'about:blank', 'JavaScript:void(0)//.png']) {
      const onError = vi.fn();
      const background = createBackground({ kind: url.endsWith('.png') ? 'image' : 'video', url }, { onError, road: { width: 64, height: 32 } });
      await vi.waitFor(() => expect(onError).toHaveBeenCalledTimes(1));
      const message = onError.mock.calls[0][0] as string;
      expect(message).toMatch(/(javascript|about): addresses cannot hold one/);
      expect(message).not.toMatch(/CORS/);
      expect(background.current).toBeInstanceOf(RoadSceneSource);
      background.dispose();
    }
    // given to a source directly, the diagnosis says the same
    const image = new ImageSource('about:blank');
    await expect(image.loaded).rejects.toThrow(/about: addresses cannot hold an? image/);
    image.dispose();
  });

  it('a web page where a picture was expected is named in plain English ("not an image")', async () => {
    const image = new ImageSource(location.href);
    await expect(image.loaded).rejects.toThrow(/the address returned a web page, not an image \(wrong path\?\)/);
    image.dispose();
  });
});

describe('pictures', () => {
  it('a picture far larger than a canvas can show is scaled down before upload, keeping its shape', async () => {
    // 16384 × 8192 px: 512 MB as RGBA, beyond what most GPUs take as one texture
    const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="16384" height="8192"><rect width="16384" height="8192" fill="#4a6"/><rect width="8192" height="8192" fill="#a64"/></svg>`;
    const image = new ImageSource(`data:image/svg+xml,${encodeURIComponent(svg)}`);
    await image.loaded;
    const uploaded = image.texture.image as { width: number; height: number };
    expect(uploaded.width).toBe(MAX_PICTURE_SIZE);
    expect(uploaded.height).toBe(MAX_PICTURE_SIZE / 2);
    expect(image.aspect).toBe(2);
    image.dispose();
  });

  it('a picture that fits is uploaded as it is', async () => {
    const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="640" height="360"><rect width="640" height="360" fill="#4a6"/></svg>`;
    const image = new ImageSource(`data:image/svg+xml,${encodeURIComponent(svg)}`);
    await image.loaded;
    expect(image.texture.image).toBeInstanceOf(HTMLImageElement);
    expect((image.texture.image as HTMLImageElement).naturalWidth).toBe(640);
    image.dispose();
  });
});

describe('video stalls are timed in real seconds', () => {
  async function playingVideo(timeout: number): Promise<{ source: VideoSource; onError: ReturnType<typeof vi.fn>; freeze: () => void }> {
    const onError = vi.fn();
    const source = new VideoSource(roadWebm, { timeout, onError });
    await source.loaded;
    const video = source.video;
    await video.play().catch(() => {});
    // a buffering stall: playing, yet the picture does not move on
    const freeze = (): void => {
      const at = video.currentTime;
      Object.defineProperty(video, 'currentTime', { configurable: true, get: () => at });
      Object.defineProperty(video, 'paused', { configurable: true, get: () => false });
    };
    return { source, onError, freeze };
  }

  it('at time scale 0 (the simulation advances 0 s a frame) a stall is still noticed', async () => {
    const { source, onError, freeze } = await playingVideo(400);
    freeze();
    const until = performance.now() + 1500;
    while (performance.now() < until && onError.mock.calls.length === 0) {
      source.update(renderer, 0, 0);
      await sleep(16);
    }
    expect(onError).toHaveBeenCalledTimes(1);
    expect(onError.mock.calls[0][0]).toMatch(/stalled: no new frame for/);
    source.dispose();
  });

  it('at time scale 10 a short stall is not taken for a dead video', async () => {
    const { source, onError, freeze } = await playingVideo(2000);
    freeze();
    // 40 frames of 10 simulated seconds each, in well under the 2 s timeout of real time
    for (let i = 0; i < 40; i++) {
      source.update(renderer, 10 / 60, 0);
      await sleep(10);
    }
    expect(onError).not.toHaveBeenCalled();
    expect(source.error).toBeNull();
    source.dispose();
  });
});

describe('videos that cannot be shown', () => {
  it('a file in a codec the browser does not play is named, and the road shown instead', async () => {
    const onError = vi.fn();
    const background = createBackground({ kind: 'video', file: new File([matroskaWithUnknownCodec()], 'clip.mkv', { type: 'video/x-matroska' }) }, { onError, road: { width: 64, height: 32 } });
    await vi.waitFor(() => expect(onError).toHaveBeenCalledTimes(1), { timeout: 8000 });
    expect(onError.mock.calls[0][0]).toMatch(/Video "clip\.mkv" is missing or in a format this browser cannot play\..*Showing the road scene instead\./);
    expect(background.current).toBeInstanceOf(RoadSceneSource);
    background.dispose();
  });
});

describe('a video from a server that does not allow cross-origin use', () => {
  it('is refused with a message naming CORS, the road shown, and no tainted-canvas error in the loop', async () => {
    const url = `${await commands.serveWithoutCors()}road.webm`;
    // the server does answer (no CORS header): the refusal is the browser's, not a missing file
    expect(new URL(url).origin).not.toBe(location.origin);
    const box = document.createElement('div');
    box.style.cssText = 'width: 96px; height: 48px';
    document.body.append(box);
    const messages: string[] = [];
    const errors = vi.spyOn(console, 'error');
    const windshield = createWindshield(box, { background: { kind: 'video', url }, settle: 0, onMessage: (m) => messages.push(m) });
    try {
      await vi.waitFor(() => expect(messages).toHaveLength(1), { timeout: 20_000 });
      expect(messages[0]).toBe('Video "road.webm" could not be loaded: the server is unreachable or does not allow cross-origin use (CORS). Showing the road scene instead.');
      const source = windshield.player.backgroundSource!;
      expect(source.fellBack).toBe(true);
      expect(source.current).toBeInstanceOf(RoadSceneSource);
      // the loop draws on over the road, and nothing of the video ever reached a texture upload
      const frames = windshield.stats().frames;
      await vi.waitFor(() => expect(windshield.stats().frames).toBeGreaterThan(frames + 2), { timeout: 30_000 });
      expect(messages).toHaveLength(1);
      expect(errors).not.toHaveBeenCalled();
    } finally {
      windshield.dispose();
      box.remove();
    }
  });
});

describe('switching to the road', () => {
  it('reuses one road scene however often the background changes, instead of rebuilding it', async () => {
    const onError = vi.fn();
    const background = createBackground({ kind: 'road' }, { onError, road: { width: 64, height: 32 } });
    const road = background.current;
    expect(road).toBeInstanceOf(RoadSceneSource);
    for (let i = 0; i < 20; i++) {
      background.show({ kind: 'image', url: `data:image/svg+xml,${encodeURIComponent('<svg xmlns="http://www.w3.org/2000/svg" width="8" height="4"/>')}` });
      expect(background.current).not.toBe(road);
      background.show({ kind: 'road' });
      expect(background.current).toBe(road);
    }
    // a failure falls back to the same road too
    background.show({ kind: 'video', url: '/does-not-exist.webm' });
    await vi.waitFor(() => expect(onError).toHaveBeenCalledTimes(1), { timeout: 8000 });
    expect(background.current).toBe(road);
    background.update(renderer, 1 / 60, 10);
    expect(background.ready).toBe(true);
    background.dispose();
  });
});

/**
 * A minimal Matroska file whose one video track has a codec no browser implements
 * ("V_WINDSHIELD/NONE"): the container parses, the codec does not.
 */
function matroskaWithUnknownCodec(): Uint8Array<ArrayBuffer> {
  const element = (id: number[], ...payload: Uint8Array[]): Uint8Array => {
    const body = concat(payload);
    return concat([new Uint8Array(id), size(body.length), body]);
  };
  const size = (n: number): Uint8Array => new Uint8Array([0x01, 0, 0, 0, (n >>> 24) & 255, (n >>> 16) & 255, (n >>> 8) & 255, n & 255]);
  const uint = (n: number): Uint8Array => new Uint8Array([n]);
  const text = (s: string): Uint8Array => new TextEncoder().encode(s);
  const ebml = element(
    [0x1a, 0x45, 0xdf, 0xa3],
    element([0x42, 0x86], uint(1)), // EBMLVersion
    element([0x42, 0xf7], uint(1)), // EBMLReadVersion
    element([0x42, 0xf2], uint(4)), // EBMLMaxIDLength
    element([0x42, 0xf3], uint(8)), // EBMLMaxSizeLength
    element([0x42, 0x82], text('matroska')), // DocType
    element([0x42, 0x87], uint(4)), // DocTypeVersion
    element([0x42, 0x85], uint(2)), // DocTypeReadVersion
  );
  const info = element([0x15, 0x49, 0xa9, 0x66], element([0x2a, 0xd7, 0xb1], new Uint8Array([0x0f, 0x42, 0x40]))); // TimecodeScale 1 ms
  const track = element(
    [0xae],
    element([0xd7], uint(1)), // TrackNumber
    element([0x73, 0xc5], uint(1)), // TrackUID
    element([0x83], uint(1)), // TrackType: video
    element([0x86], text('V_WINDSHIELD/NONE')), // CodecID
    element([0xe0], element([0xb0], uint(64)), element([0xba], uint(36))), // Video: 64 × 36
  );
  const tracks = element([0x16, 0x54, 0xae, 0x6b], track);
  const block = element([0xa3], new Uint8Array([0x81, 0, 0, 0x80, 1, 2, 3, 4])); // SimpleBlock, track 1, keyframe
  const cluster = element([0x1f, 0x43, 0xb6, 0x75], element([0xe7], uint(0)), block);
  const segment = element([0x18, 0x53, 0x80, 0x67], info, tracks, cluster);
  return concat([ebml, segment]);
}

function concat(parts: Uint8Array[]): Uint8Array<ArrayBuffer> {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const part of parts) {
    out.set(part, at);
    at += part.length;
  }
  return out;
}
