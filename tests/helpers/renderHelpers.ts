// Shared fixtures of the renderer tests: a small WebGL2 canvas, a hand-filled simulation view and
// a texture background.
import { DataTexture, RGBAFormat, SRGBColorSpace, UnsignedByteType, WebGLRenderer, type Texture } from 'three';
import type { BackgroundSource } from '../../src/background/types';
import { DropPool } from '../../src/sim/state/pool';
import type { WindshieldSim } from '../../src/render/types';
import { MicroDropletMap } from '../../src/render/microDroplets';
import { WindshieldRenderer, type WindshieldRendererOptions } from '../../src/render';

export function createTestRenderer(width: number, height: number): WebGLRenderer {
  const canvas = document.createElement('canvas');
  canvas.style.width = `${width}px`;
  canvas.style.height = `${height}px`;
  document.body.appendChild(canvas);
  const renderer = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  return renderer;
}

export function destroyTestRenderer(renderer: WebGLRenderer): void {
  renderer.dispose();
  renderer.domElement.remove();
}

/** A wiper as the renderer reads it, with the sweep interval the simulation would accumulate. */
export class TestWiper {
  pivotU = 0;
  pivotV = -0.05;
  innerRadius = 0.05;
  outerRadius = 0.55;
  angle = (15 * Math.PI) / 180;
  /** rad/s: the blade's motion blur (the simulation's wiper sets its own each step). */
  angularVelocity = 0;
  sweptFrom = NaN;
  sweptTo = NaN;
  consumeSweep(): void {
    this.sweptFrom = NaN;
    this.sweptTo = NaN;
  }
  /** Moves the blade to `angle`, widening the swept interval. */
  moveTo(angle: number): void {
    const lo = Math.min(angle, this.angle);
    const hi = Math.max(angle, this.angle);
    this.sweptFrom = Number.isNaN(this.sweptFrom) ? lo : Math.min(this.sweptFrom, lo);
    this.sweptTo = Number.isNaN(this.sweptTo) ? hi : Math.max(this.sweptTo, hi);
    this.angle = angle;
  }
}

export interface TestSim extends WindshieldSim {
  readonly pool: DropPool;
  readonly wiper: TestWiper;
  readonly mist: { coverageRate: number };
}

/** The paper's glass (45°, 1 m × 0.5 m, 5 m radius) with an empty pool. */
export function createTestSim(capacity = 256): TestSim {
  return {
    pool: new DropPool(capacity),
    glass: { tilt: Math.PI / 4, width: 1, height: 0.5, curvatureRadius: 5 },
    wiper: new TestWiper(),
    mist: { coverageRate: 0 },
  };
}

/** Appends a drop of hemisphere radius `radius` (m); moving drops get `stretch`. */
export function addDrop(pool: DropPool, u: number, v: number, radius: number, velU = 0, velV = 0, stretch = 1): number {
  const i = pool.push(u, v, velU, velV, (2 / 3) * Math.PI * radius ** 3);
  pool.radius[i] = radius;
  pool.stretch[i] = stretch;
  return i;
}

/** A colourful, detailed sRGB test picture: a sky-to-road gradient with a checkerboard and stripes. */
export function createTestPicture(width = 128, height = 72): DataTexture {
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const k = 4 * (y * width + x);
      const t = y / (height - 1); // 0 bottom row … 1 top row (DataTexture rows go up)
      const checker = ((x >> 3) + (y >> 3)) & 1;
      data[k] = Math.round(40 + 150 * t + 50 * checker);
      data[k + 1] = Math.round(60 + 120 * t * (x / width) + 30 * checker);
      data[k + 2] = Math.round(90 + 160 * t);
      data[k + 3] = 255;
    }
  }
  const texture = new DataTexture(data, width, height, RGBAFormat, UnsignedByteType);
  texture.colorSpace = SRGBColorSpace;
  texture.needsUpdate = true;
  return texture;
}

/** The rig of a renderer test: a canvas, a test glass, its view and the picture behind it. */
export interface RenderRig {
  renderer: WebGLRenderer;
  sim: TestSim;
  view: WindshieldRenderer;
  background: TextureBackground;
}

/**
 * A `width` × `height` canvas, a test glass of `capacity` drops, a view of it with `options` (the
 * micro-droplet layer off unless `mist`) and `picture` (a 16:9 TextureBackground, owned) behind it.
 */
export function createRenderRig(
  width: number,
  height: number,
  { capacity, picture, options, mist = true }: { capacity: number; picture: DataTexture; options: WindshieldRendererOptions; mist?: boolean },
): RenderRig {
  const renderer = createTestRenderer(width, height);
  const sim = createTestSim(capacity);
  const view = new WindshieldRenderer(renderer, sim, options);
  if (!mist) view.settings.mist = false;
  const background = new TextureBackground(picture, 16 / 9);
  view.setBackground(background);
  return { renderer, sim, view, background };
}

/** Frees what createRenderRig() made (the view and background the rig holds now). */
export function disposeRenderRig({ renderer, view, background }: RenderRig): void {
  view.dispose();
  background.dispose();
  destroyTestRenderer(renderer);
}

/** A BackgroundSource around a texture it owns. */
export class TextureBackground implements BackgroundSource {
  readonly ready = true;
  updates = 0;
  constructor(readonly texture: Texture, readonly aspect: number) {}
  update(): void {
    this.updates++;
  }
  dispose(): void {
    this.texture.dispose();
  }
}

/** A TextureBackground that says its texture is HDR (linear half floats, lights above 1). */
export class HdrBackground extends TextureBackground {
  readonly hdr = true;
}

/** The canvas as RGBA8 rows, bottom row first. */
export function readCanvas(renderer: WebGLRenderer): Uint8Array {
  const gl = renderer.getContext();
  const { drawingBufferWidth: w, drawingBufferHeight: h } = gl;
  const pixels = new Uint8Array(w * h * 4);
  renderer.setRenderTarget(null);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  return pixels;
}

/**
 * A stand-in micro-droplet map in the layout of public/textures/microdroplets.png (RG = normal xy
 * × ½ + ½, B = thickness, A = coverage): random non-overlapping-ish hemispherical caps on a
 * periodic tile, `size` texels across.
 */
export function createTestMicroDroplets(size = 256, drops = 1400, seed = 3): DataTexture {
  let s = seed;
  const random = (): number => ((s = (s * 16807) % 2147483647) / 2147483647);
  const data = new Uint8Array(size * size * 4);
  for (let k = 0; k < size * size; k++) {
    data[4 * k] = 128;
    data[4 * k + 1] = 128;
  }
  for (let n = 0; n < drops; n++) {
    const cx = random() * size;
    const cy = random() * size;
    const r = 0.8 + 3.2 * random() ** 2;
    for (let dy = -Math.ceil(r); dy <= Math.ceil(r); dy++) {
      for (let dx = -Math.ceil(r); dx <= Math.ceil(r); dx++) {
        const px = Math.floor(cx) + dx;
        const py = Math.floor(cy) + dy;
        const qx = (px + 0.5 - cx) / r;
        const qy = (py + 0.5 - cy) / r;
        const q2 = qx * qx + qy * qy;
        if (q2 >= 1) continue;
        const k = 4 * (((py + size) % size) * size + ((px + size) % size));
        data[k] = Math.round((qx * 0.5 + 0.5) * 255);
        data[k + 1] = Math.round((qy * 0.5 + 0.5) * 255);
        data[k + 2] = Math.round(Math.sqrt(1 - q2) * (r / 4) * 255);
        data[k + 3] = 255;
      }
    }
  }
  const texture = new DataTexture(data, size, size, RGBAFormat, UnsignedByteType);
  MicroDropletMap.configure(texture);
  return texture;
}
