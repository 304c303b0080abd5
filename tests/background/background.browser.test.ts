import { afterAll, afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { page } from 'vitest/browser';
import {
  Color,
  Mesh,
  MeshBasicMaterial,
  InstancedMesh,
  Matrix4,
  OrthographicCamera,
  PlaneGeometry,
  Scene,
  SRGBColorSpace,
  Vector3,
  WebGLRenderer,
  WebGLRenderTarget,
  type Texture,
} from 'three';
import { RoadSceneSource } from '../../src/background/roadScene';
import { VideoSource, WebcamSource } from '../../src/background/videoSource';
import { CanvasSource, ImageSource } from '../../src/background/imageSource';
import { createBackground } from '../../src/background/fallback';
import roadWebm from '../fixtures/road.webm?url';
import { lumaAt, lumaDeviation } from '../helpers/picture';

let renderer: WebGLRenderer;

// A 32×18 probe that draws any texture full-frame, to read back what a source shows.
const probeTarget = new WebGLRenderTarget(32, 18, { colorSpace: SRGBColorSpace });
const probeMaterial = new MeshBasicMaterial();
const probeScene = new Scene().add(new Mesh(new PlaneGeometry(2, 2), probeMaterial));
const probeCamera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);

beforeAll(() => {
  const canvas = document.createElement('canvas');
  canvas.width = 160;
  canvas.height = 90;
  renderer = new WebGLRenderer({ canvas, antialias: false });
  // upload the probe once so the memory baselines below already include it
  sample(null);
});

afterAll(() => {
  probeTarget.dispose();
  probeMaterial.dispose();
  renderer.dispose();
});

afterEach(() => {
  vi.restoreAllMocks();
});

/** Reads a render target into RGBA bytes, bottom row first (GL order). */
function readTarget(target: WebGLRenderTarget): Uint8Array {
  const pixels = new Uint8Array(target.width * target.height * 4);
  renderer.readRenderTargetPixels(target, 0, 0, target.width, target.height, pixels);
  return pixels;
}

/** Draws `texture` over the probe and returns its pixels (bottom row first). */
function sample(texture: Texture | null): Uint8Array {
  probeMaterial.map = texture;
  probeMaterial.needsUpdate = true;
  renderer.setRenderTarget(probeTarget);
  renderer.render(probeScene, probeCamera);
  renderer.setRenderTarget(null);
  return readTarget(probeTarget);
}

/** RGB of the probe pixel at (u, v), v = 1 being the top of the picture. */
function probeAt(pixels: Uint8Array, u: number, v: number): [number, number, number] {
  const x = Math.min(31, Math.floor(u * 32));
  const y = Math.min(17, Math.floor(v * 18));
  const i = (y * 32 + x) * 4;
  return [pixels[i], pixels[i + 1], pixels[i + 2]];
}

/** Mean luma of rows [from, to) counted from the top of the picture. */
function meanLuma(pixels: Uint8Array, width: number, height: number, from: number, to: number): number {
  let sum = 0;
  for (let row = from; row < to; row++) {
    const y = height - 1 - row;
    for (let x = 0; x < width; x++) sum += lumaAt(pixels, y * width + x);
  }
  return sum / ((to - from) * width);
}

/** Mean absolute difference per channel, 0–255. */
function difference(a: Uint8Array, b: Uint8Array): number {
  let sum = 0;
  for (let i = 0; i < a.length; i++) sum += Math.abs(a[i] - b[i]);
  return sum / a.length;
}

function memory(): { geometries: number; textures: number } {
  return { ...renderer.info.memory };
}

/** Draws target pixels onto a visible 2D canvas (flipped to top-first). */
function showPixels(pixels: Uint8Array, width: number, height: number): HTMLCanvasElement {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  canvas.style.display = 'block';
  const image = new ImageData(width, height);
  for (let y = 0; y < height; y++) {
    image.data.set(pixels.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
  }
  canvas.getContext('2d')!.putImageData(image, 0, 0);
  document.body.style.margin = '0';
  document.body.appendChild(canvas);
  return canvas;
}

/** A canvas painted red over its top half and blue over its bottom half. */
function redOverBlue(width = 64, height = 32): HTMLCanvasElement {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const context = canvas.getContext('2d')!;
  context.fillStyle = '#ff0000';
  context.fillRect(0, 0, width, height / 2);
  context.fillStyle = '#0000ff';
  context.fillRect(0, height / 2, width, height / 2);
  return canvas;
}

/**
 * Seeks and resolves once the frame there has been presented: three.js's VideoTexture takes a new
 * frame on the video's frame callback, and under load `seeked` alone can come before it (the
 * texture then still held the old frame). A frame that never comes is waited for 2 s.
 */
function seek(video: HTMLVideoElement, time: number): Promise<void> {
  const seeked = new Promise<void>((resolve) => video.addEventListener('seeked', () => resolve(), { once: true }));
  const presented = new Promise<void>((resolve) => {
    video.requestVideoFrameCallback(() => resolve());
    setTimeout(resolve, 2000);
  });
  video.currentTime = time;
  return Promise.all([seeked, presented]).then(() => undefined);
}

describe('RoadSceneSource', () => {
  it('draws an overcast sky above a darker road with bright lane markings and red tail lights', () => {
    const road = new RoadSceneSource({ width: 160, height: 90 });
    expect(road.ready).toBe(false);
    road.update(renderer, 1 / 60, 25);
    expect(road.ready).toBe(true);
    expect(road.aspect).toBeCloseTo(160 / 90);
    const pixels = readTarget(road.readbackTarget());

    const sky = meanLuma(pixels, 160, 90, 0, 15);
    const roadSurface = meanLuma(pixels, 160, 90, 70, 90);
    expect(sky).toBeGreaterThan(roadSurface + 30);

    // lane paint: somewhere in the lower rows a pixel far brighter than the asphalt around it
    let brightest = 0;
    for (let row = 60; row < 90; row++) {
      for (let x = 0; x < 160; x++) brightest = Math.max(brightest, lumaAt(pixels, (89 - row) * 160 + x));
    }
    expect(brightest).toBeGreaterThan(roadSurface + 45);

    let redPixels = 0;
    for (let i = 0; i < pixels.length; i += 4) {
      if (pixels[i] > 150 && pixels[i] > 2.5 * pixels[i + 1]) redPixels++;
    }
    expect(redPixels).toBeGreaterThan(0);
    road.dispose();
  });

  it('moves with the car: speed changes the picture, standing still keeps it identical', () => {
    const road = new RoadSceneSource({ width: 160, height: 90 });
    road.update(renderer, 1 / 30, 0);
    const first = readTarget(road.readbackTarget());
    road.invalidate(); // redraw, not just skip: the picture itself must not change
    road.update(renderer, 1 / 30, 0);
    const still = readTarget(road.readbackTarget());
    expect(difference(first, still)).toBe(0);

    road.update(renderer, 1 / 30, 30); // 1 m further
    const moved = readTarget(road.readbackTarget());
    expect(road.travel).toBeCloseTo(1);
    expect(difference(first, moved)).toBeGreaterThan(0.5);

    // twice the speed covers twice the distance per frame
    road.update(renderer, 0.5, 60);
    expect(road.travel).toBeCloseTo(31);
    road.dispose();
  });

  it('scrolls seamlessly over long distances', () => {
    const road = new RoadSceneSource({ width: 160, height: 90 });
    road.travel = 7200; // a multiple of every pattern period: the same picture as at 0
    road.update(renderer, 0, 0);
    const far = readTarget(road.readbackTarget());
    road.travel = 0;
    road.update(renderer, 0, 0);
    const start = readTarget(road.readbackTarget());
    expect(difference(far, start)).toBeLessThan(0.5);
    road.dispose();
  });

  it('restores the render target and clear colour it found', () => {
    const road = new RoadSceneSource({ width: 160, height: 90 });
    renderer.setRenderTarget(probeTarget);
    renderer.setClearColor(0x123456, 0.5);
    road.update(renderer, 1 / 60, 10);
    expect(renderer.getRenderTarget()).toBe(probeTarget);
    expect(renderer.getClearColor(new Color()).getHex()).toBe(0x123456);
    expect(renderer.getClearAlpha()).toBe(0.5);
    renderer.setRenderTarget(null);
    renderer.setClearColor(0x000000, 1);
    road.dispose();
  });

  it('resizes its target', () => {
    const road = new RoadSceneSource({ width: 160, height: 90 });
    road.update(renderer, 0, 0);
    road.setSize(128, 32);
    expect(road.aspect).toBe(4);
    road.update(renderer, 0, 0);
    expect(road.readbackTarget().width).toBe(128);
    expect(road.ready).toBe(true);
    road.dispose();
  });

  it('frees every geometry and texture it created', () => {
    const baseline = memory();
    const road = new RoadSceneSource({ width: 160, height: 90 });
    road.update(renderer, 1 / 60, 20);
    expect(memory().geometries).toBeGreaterThan(baseline.geometries);
    road.dispose();
    expect(memory()).toEqual(baseline);
  });

  it('fades the tail-light halos with the fog density it was given', () => {
    // The halos are drawn over the fog (additive, unfogged): each must keep the fraction of its
    // colour that three's FogExp2 leaves at its depth, exp(−(density · depth)²), for any density.
    for (const fogDensity of [0.0075, 0.02, 0.05]) {
      const road = new RoadSceneSource({ width: 32, height: 16, fogDensity });
      road.update(renderer, 1 / 60, 25);
      const halos = (road as unknown as { traffic: { halos: InstancedMesh } }).traffic.halos;
      const matrix = new Matrix4();
      const position = new Vector3();
      const colour = new Color();
      for (let lamp = 0; lamp < halos.count; lamp++) {
        halos.getMatrixAt(lamp, matrix);
        halos.getColorAt(lamp, colour);
        const depth = -position.setFromMatrixPosition(matrix).z; // the camera at z = 0 looks along −z
        expect(colour.r, `lamp ${lamp}, density ${fogDensity}`).toBeCloseTo(Math.exp(-((fogDensity * depth) ** 2)), 3);
      }
      road.dispose();
    }
  });

  it('looks like a rainy road from the driver seat (test-results/screenshots/road.png)', async () => {
    const errors = vi.spyOn(console, 'error');
    const road = new RoadSceneSource({ width: 1024, height: 512 });
    road.update(renderer, 1 / 60, 25);
    const pixels = readTarget(road.readbackTarget());
    road.dispose();
    // a picture, not a flat colour: sky above the horizon brighter than the road, detail in both
    const sky = meanLuma(pixels, 1024, 512, 0, 80);
    const roadSurface = meanLuma(pixels, 1024, 512, 400, 512);
    expect(sky).toBeGreaterThan(roadSurface + 30);
    expect(lumaDeviation(pixels)).toBeGreaterThan(15);
    expect(errors).not.toHaveBeenCalled();
    await page.viewport(1024, 512);
    const canvas = showPixels(pixels, 1024, 512);
    await page.elementLocator(canvas).screenshot({ path: '../../test-results/screenshots/road.png' });
    canvas.remove();
  });
});

describe('VideoSource', () => {
  it('plays the fixture and shows a different frame after seeking', async () => {
    const baseline = memory();
    const video = new VideoSource(roadWebm);
    await video.loaded;
    expect(video.ready).toBe(true);
    expect(video.aspect).toBeCloseTo(160 / 90);
    expect(video.video.muted).toBe(true);
    expect(video.video.loop).toBe(true);
    expect(video.video.crossOrigin).toBe('anonymous');

    video.video.pause();
    await seek(video.video, 0.25);
    video.update(renderer, 1 / 60, 0);
    const early = sample(video.texture);
    await seek(video.video, 1.45);
    video.update(renderer, 1 / 60, 0);
    const late = sample(video.texture);
    expect(difference(early, late)).toBeGreaterThan(5);
    // not a blank texture
    expect(meanLuma(early, 32, 18, 0, 18)).toBeGreaterThan(10);

    video.dispose();
    expect(memory()).toEqual(baseline);
  });

  it('plays a File through an object URL, revoked on dispose', async () => {
    const blob = await (await fetch(roadWebm)).blob();
    const revoke = vi.spyOn(URL, 'revokeObjectURL');
    const video = new VideoSource(new File([blob], 'road.webm', { type: 'video/webm' }));
    await video.loaded;
    expect(video.video.src.startsWith('blob:')).toBe(true);
    const url = video.video.src;
    video.dispose();
    expect(revoke).toHaveBeenCalledWith(url);
  });

  it('borrows an existing video element and leaves it playing on dispose', async () => {
    const element = document.createElement('video');
    element.muted = true;
    element.src = roadWebm;
    const video = new VideoSource(element);
    await video.loaded;
    video.dispose();
    expect(element.src).toContain('road.webm');
  });

  it('rejects `loaded` with a clear message for a missing file, and update() does not throw', async () => {
    const onError = vi.fn();
    const started = performance.now();
    const video = new VideoSource('/does-not-exist.webm', { onError });
    video.update(renderer, 1 / 60, 0);
    await expect(video.loaded).rejects.toThrow(/does-not-exist\.webm/);
    expect(performance.now() - started).toBeLessThan(5000);
    expect(onError).toHaveBeenCalledTimes(1);
    const message = onError.mock.calls[0][0] as string;
    // a plain server answers 404; a dev server with an index.html answers that page instead
    expect([
      'Video "does-not-exist.webm" was not found (HTTP 404).',
      'Video "does-not-exist.webm" could not be loaded: the address returned a web page, not a video (wrong path?).',
    ]).toContain(message);
    expect(video.error).toBe(message);
    expect(video.ready).toBe(false);
    expect(() => video.update(renderer, 1 / 60, 0)).not.toThrow();
    video.dispose();
  });

  it('gives up when no frame arrives within the timeout', async () => {
    // an element with nothing to play never presents a frame
    const element = document.createElement('video');
    const video = new VideoSource(element, { timeout: 300 });
    await expect(video.loaded).rejects.toThrow(/did not deliver a frame within/);
    video.dispose();
  });
});

describe('WebcamSource', () => {
  it('explains a denied permission', async () => {
    vi.spyOn(navigator.mediaDevices, 'getUserMedia').mockRejectedValue(
      new DOMException('Permission denied', 'NotAllowedError'),
    );
    const camera = new WebcamSource();
    await expect(camera.loaded).rejects.toThrow(/Camera access was denied/);
    camera.dispose();
  });

  it('explains a missing camera', async () => {
    vi.spyOn(navigator.mediaDevices, 'getUserMedia').mockRejectedValue(
      new DOMException('Requested device not found', 'NotFoundError'),
    );
    const camera = new WebcamSource();
    await expect(camera.loaded).rejects.toThrow(/No camera was found/);
    camera.dispose();
  });

  it('shows a camera stream and stops it on dispose', async () => {
    const canvas = redOverBlue(64, 36);
    const stream = canvas.captureStream(10);
    const track = stream.getVideoTracks()[0];
    vi.spyOn(navigator.mediaDevices, 'getUserMedia').mockResolvedValue(stream);
    const camera = new WebcamSource();
    // a captured canvas only produces frames while it is drawn into
    const painter = setInterval(() => canvas.getContext('2d')!.fillRect(0, 35, 1, 1), 50);
    await camera.loaded;
    clearInterval(painter);
    expect(camera.ready).toBe(true);
    camera.dispose();
    expect(track.readyState).toBe('ended');
  });
});

describe('ImageSource and CanvasSource', () => {
  it('loads a data URL, upright', async () => {
    const baseline = memory();
    const image = new ImageSource(redOverBlue().toDataURL('image/png'));
    await image.loaded;
    expect(image.ready).toBe(true);
    expect(image.aspect).toBe(2);
    const pixels = sample(image.texture);
    expect(probeAt(pixels, 0.5, 0.9)).toEqual([255, 0, 0]);
    expect(probeAt(pixels, 0.5, 0.1)).toEqual([0, 0, 255]);
    image.dispose();
    expect(memory()).toEqual(baseline);
  });

  it('uploads an ImageBitmap the same way up', async () => {
    const bitmap = await createImageBitmap(redOverBlue());
    const image = new ImageSource(bitmap);
    await image.loaded;
    const pixels = sample(image.texture);
    expect(probeAt(pixels, 0.5, 0.9)).toEqual([255, 0, 0]);
    expect(probeAt(pixels, 0.5, 0.1)).toEqual([0, 0, 255]);
    image.dispose();
    expect(bitmap.width).toBe(64); // the caller's bitmap is not closed
  });

  it('rejects a missing image with a clear message', async () => {
    const image = new ImageSource('/does-not-exist.png');
    await expect(image.loaded).rejects.toThrow(/does-not-exist\.png/);
    image.dispose();
  });

  it('re-uploads a canvas each update, also after it is resized', () => {
    const baseline = memory();
    const canvas = redOverBlue();
    const source = new CanvasSource(canvas);
    expect(source.ready).toBe(true);
    source.update(renderer, 1 / 60, 0);
    expect(probeAt(sample(source.texture), 0.5, 0.9)).toEqual([255, 0, 0]);

    canvas.width = 40;
    canvas.height = 40;
    const context = canvas.getContext('2d')!;
    context.fillStyle = '#00ff00';
    context.fillRect(0, 0, 40, 40);
    source.update(renderer, 1 / 60, 0);
    expect(source.aspect).toBe(1);
    expect(probeAt(sample(source.texture), 0.5, 0.9)).toEqual([0, 255, 0]);
    source.dispose();
    expect(memory()).toEqual(baseline);
  });
});

describe('createBackground', () => {
  it('makes the road scene by default', () => {
    const background = createBackground({ kind: 'road' }, { road: { width: 160, height: 90 } });
    expect(background.current).toBeInstanceOf(RoadSceneSource);
    background.update(renderer, 1 / 60, 20);
    expect(background.ready).toBe(true);
    expect(background.texture).toBe(background.current.texture);
    background.dispose();
  });

  it('falls back to the road scene when a video is missing, and says so', async () => {
    const baseline = memory();
    const onError = vi.fn();
    const background = createBackground(
      { kind: 'video', url: '/does-not-exist.webm' },
      { onError, road: { width: 160, height: 90 } },
    );
    expect(background.current).toBeInstanceOf(VideoSource);
    background.update(renderer, 1 / 60, 20);
    await vi.waitFor(() => expect(onError).toHaveBeenCalledTimes(1), { timeout: 5000 });
    expect(onError.mock.calls[0][0]).toMatch(/does-not-exist\.webm.*Showing the road scene instead\./);
    expect(background.current).toBeInstanceOf(RoadSceneSource);
    expect(background.fellBack).toBe(true);
    background.update(renderer, 1 / 60, 20);
    expect(background.ready).toBe(true);
    background.dispose();
    expect(memory()).toEqual(baseline);
  });

  it('falls back when the camera is denied, or a spec lacks its input', async () => {
    vi.spyOn(navigator.mediaDevices, 'getUserMedia').mockRejectedValue(
      new DOMException('Permission denied', 'NotAllowedError'),
    );
    const onError = vi.fn();
    const camera = createBackground({ kind: 'webcam' }, { onError, road: { width: 160, height: 90 } });
    await vi.waitFor(() => expect(onError).toHaveBeenCalledTimes(1));
    expect(camera.current).toBeInstanceOf(RoadSceneSource);
    camera.dispose();

    const noFile = createBackground({ kind: 'image' }, { onError, road: { width: 160, height: 90 } });
    await vi.waitFor(() => expect(onError).toHaveBeenCalledTimes(2));
    expect(onError.mock.calls[1][0]).toMatch(/No image file or address was given/);
    expect(noFile.current).toBeInstanceOf(RoadSceneSource);
    noFile.dispose();
  });

  it('switches to a working video and ignores late failures of replaced sources', async () => {
    const onError = vi.fn();
    const background = createBackground(
      { kind: 'video', url: '/does-not-exist.webm' },
      { onError, road: { width: 160, height: 90 } },
    );
    background.show({ kind: 'video', url: roadWebm });
    await (background.current as VideoSource).loaded;
    await new Promise((resolve) => setTimeout(resolve, 300));
    expect(onError).not.toHaveBeenCalled();
    expect(background.current).toBeInstanceOf(VideoSource);
    expect(background.aspect).toBeCloseTo(160 / 90);
    background.dispose();
  });
});

describe('bad input to the sources and the switch', () => {
  it('a source that throws in update() is replaced by the road at once, with one message', () => {
    const onError = vi.fn();
    const background = createBackground({ kind: 'canvas', canvas: redOverBlue() }, { onError, road: { width: 160, height: 90 } });
    const source = background.current as CanvasSource;
    const update = vi.spyOn(source, 'update').mockImplementation(() => {
      throw new Error('the canvas broke');
    });
    expect(() => background.update(renderer, 1 / 60, 0)).not.toThrow();
    expect(background.current).toBeInstanceOf(RoadSceneSource);
    expect(background.fellBack).toBe(true);
    expect(onError).toHaveBeenCalledTimes(1);
    expect(onError.mock.calls[0][0]).toBe('The background failed while drawing: the canvas broke. Showing the road scene instead.');
    background.update(renderer, 1 / 60, 0);
    expect(update).toHaveBeenCalledTimes(1);
    expect(background.ready).toBe(true);
    background.dispose();
  });

  it('a malformed spec never throws from createBackground() or show(): a message and the road', async () => {
    const onError = vi.fn();
    const background = createBackground({ kind: 'road' }, { onError, road: { width: 160, height: 90 } });
    const cases: Array<[unknown, RegExp]> = [
      [null, /null is not a background/],
      [42, /A number is not a background/],
      [{}, /Unknown background kind \(none given\)/],
      [{ kind: 'VIDEO', url: '/x.webm' }, /Unknown background kind "VIDEO"/],
      [{ kind: 'video', url: 42 }, /The video address is not text/],
      [{ kind: 'image', url: '  ' }, /No image file or address was given/],
      [{ kind: 'video', file: 'clip.mp4' }, /The video file given is not a file/],
      [{ kind: 'canvas', canvas: { width: 10, height: 10 } }, /The canvas given is not a canvas/],
    ];
    for (const [spec, message] of cases) {
      onError.mockClear();
      expect(() => background.show(spec as never)).not.toThrow();
      await vi.waitFor(() => expect(onError).toHaveBeenCalledTimes(1));
      expect(onError.mock.calls[0][0]).toMatch(message);
      expect(onError.mock.calls[0][0]).toMatch(/Showing the road scene instead\.$/);
      expect(background.current).toBeInstanceOf(RoadSceneSource);
    }
    background.dispose();
    expect(() => createBackground(undefined as never, { onError }).dispose()).not.toThrow();
  });

  it('a video or image source given something that is not one rejects clearly instead of throwing', async () => {
    const video = new VideoSource(42 as never);
    await expect(video.loaded).rejects.toThrow('The video given is neither an address, a file nor a video element.');
    video.dispose();
    const image = new ImageSource({} as never);
    await expect(image.loaded).rejects.toThrow('The picture given is neither an address, a file, an image element nor an ImageBitmap.');
    image.dispose();
  });

  it('a non-finite timeout means the default, not an immediate failure', async () => {
    const video = new VideoSource(document.createElement('video'), { timeout: NaN });
    const image = new ImageSource(new Image(), { timeout: -1 });
    await new Promise((resolve) => setTimeout(resolve, 300));
    expect(video.error).toBeNull();
    expect(image.error).toBeNull();
    video.dispose();
    image.dispose();
  });

  it('names a file that is not a video, and an address that is not valid', async () => {
    const text = new File(['just some notes'], 'notes.txt', { type: 'text/plain' });
    const video = new VideoSource(text);
    await expect(video.loaded).rejects.toThrow('Video "notes.txt" is missing or in a format this browser cannot play.');
    video.dispose();
    const image = new ImageSource('http://[not-an-address/picture.png');
    await expect(image.loaded).rejects.toThrow(/could not be loaded: it is not a valid address\./);
    image.dispose();
  });
});
