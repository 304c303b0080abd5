import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import { WebGLRenderer, type WebGLRenderTarget } from 'three';
import { RoadSceneSource } from '../../src/background/roadScene';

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

/** Reads a render target into RGBA bytes, bottom row first (GL order). */
function readTarget(target: WebGLRenderTarget): Uint8Array {
  const pixels = new Uint8Array(target.width * target.height * 4);
  renderer.readRenderTargetPixels(target, 0, 0, target.width, target.height, pixels);
  return pixels;
}

/** Mean luma of rows [from, to) counted from the top of the picture. */
function meanLuma(pixels: Uint8Array, width: number, height: number, from: number, to: number): number {
  let sum = 0;
  for (let row = from; row < to; row++) {
    const y = height - 1 - row;
    for (let x = 0; x < width; x++) {
      const i = (y * width + x) * 4;
      sum += 0.2126 * pixels[i] + 0.7152 * pixels[i + 1] + 0.0722 * pixels[i + 2];
    }
  }
  return sum / ((to - from) * width);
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

describe('RoadSceneSource', () => {
  it('renders a screenshot of the road at driver view', async () => {
    const road = new RoadSceneSource({ width: 1024, height: 512 });
    road.update(renderer, 1 / 60, 25);
    const pixels = readTarget(road.renderTarget);
    await page.viewport(1024, 512);
    const canvas = showPixels(pixels, 1024, 512);
    await page.elementLocator(canvas).screenshot({ path: '../../test-results/screenshots/road.png' });
    canvas.remove();
    road.dispose();
  });
});
