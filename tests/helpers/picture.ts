// What the renderer tests measure in a rendered picture: its luma, the drops' footprint in the
// 'drops' debug view, where a point of the glass lands on screen, and the bright picture behind
// the glass that several of them use.
import { DataTexture, DataUtils, HalfFloatType, LinearFilter, LinearMipmapLinearFilter, LinearSRGBColorSpace, RGBAFormat, SRGBColorSpace, UnsignedByteType, Vector3, type WebGLRenderer } from 'three';
import type { WindshieldRenderer } from '../../src/render';
import { surfacePoint, type GlassShape } from '../../src/sim';
import { readCanvas } from './renderHelpers';

/**
 * A bright grey picture with a faint checker (4 texels a square): sRGB `from` at the bottom row
 * rising to `to` at the top, the checker's light squares `checker` levels above that.
 */
export function brightPicture({ from, to, checker, width = 128, height = 72 }: { from: number; to: number; checker: number; width?: number; height?: number }): DataTexture {
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const k = 4 * (y * width + x);
      const v = from + (to - from) * (y / (height - 1)) + checker * (((x >> 2) + (y >> 2)) & 1);
      data[k] = data[k + 1] = data[k + 2] = Math.round(v);
      data[k + 3] = 255;
    }
  }
  const texture = new DataTexture(data, width, height, RGBAFormat, UnsignedByteType);
  texture.colorSpace = SRGBColorSpace;
  texture.needsUpdate = true;
  return texture;
}

/** Luma (Rec. 709 weights on the stored sRGB bytes, 0–255) of pixel `pixel` of RGBA8 `pixels`: the pixel's index, not its byte offset. */
export function lumaAt(pixels: Uint8Array, pixel: number): number {
  return 0.2126 * pixels[4 * pixel] + 0.7152 * pixels[4 * pixel + 1] + 0.0722 * pixels[4 * pixel + 2];
}

/** Standard deviation of the luma over the picture, 0–255: a broken frame is often one flat colour. */
export function lumaDeviation(pixels: Uint8Array): number {
  let sum = 0;
  let squares = 0;
  const n = pixels.length / 4;
  for (let k = 0; k < n; k++) {
    const y = lumaAt(pixels, k);
    sum += y;
    squares += y * y;
  }
  return Math.sqrt(Math.max(squares / n - (sum / n) ** 2, 0));
}

/**
 * Pixels the 'drops' debug view (`debugDrops`, as readCanvas() returns it) shows covered by a
 * drop, 1 a pixel: coverage × (½ + ½ normal, thickness), black where there is none (the dark grey
 * around the glass is ~26).
 */
export function dropMask(debugDrops: Uint8Array): Uint8Array {
  const mask = new Uint8Array(debugDrops.length / 4);
  for (let k = 0; k < mask.length; k++) mask[k] = Math.max(debugDrops[4 * k], debugDrops[4 * k + 1], debugDrops[4 * k + 2]) > 60 ? 1 : 0;
  return mask;
}

/** Draws the 'drops' debug view of the glass as it is now, and its dropMask(); the view is left showing the picture again. */
export function renderDropMask(view: WindshieldRenderer, renderer: WebGLRenderer): Uint8Array {
  view.settings.debugView = 'drops';
  view.render(0);
  const pixels = readCanvas(renderer);
  view.settings.debugView = 'none';
  return dropMask(pixels);
}

const point = new Vector3();

/**
 * Where surface point (u, v) of `glass` lands on a `width` × `height` screen through the view's
 * camera as it was last drawn: x and y in pixels from the bottom-left corner (pixel (i, j) spans
 * i … i + 1), and the point's distance from the eye (m).
 */
export function screenPixel(view: WindshieldRenderer, glass: GlassShape, u: number, v: number, width: number, height: number): { x: number; y: number; distance: number } {
  surfacePoint(glass, u, v, point);
  const distance = point.distanceTo(view.camera.position);
  point.project(view.camera);
  return { x: (point.x * 0.5 + 0.5) * width, y: (point.y * 0.5 + 0.5) * height, distance };
}

/** A flat sRGB grey picture of `level`, `width` × `height` texels. */
export function flatPicture(level: number, width = 64, height = 36): DataTexture {
  const data = new Uint8Array(width * height * 4).fill(level);
  for (let k = 3; k < data.length; k += 4) data[k] = 255;
  const texture = new DataTexture(data, width, height, RGBAFormat, UnsignedByteType);
  texture.colorSpace = SRGBColorSpace;
  texture.needsUpdate = true;
  return texture;
}

/**
 * A dark HDR picture (linear half floats, 0.01) with one light of 40 (a disc of 2 texels' radius)
 * at (lx, ly), rows bottom up, mipmapped as the night road is.
 */
export function pointOfLight(width: number, height: number, lx: number, ly: number): DataTexture {
  const data = new Uint16Array(width * height * 4);
  const [dark, light, one] = [0.01, 40, 1].map((v) => DataUtils.toHalfFloat(v));
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const k = 4 * (y * width + x);
      data[k] = data[k + 1] = data[k + 2] = (x + 0.5 - lx) ** 2 + (y + 0.5 - ly) ** 2 <= 4 ? light : dark;
      data[k + 3] = one;
    }
  }
  const texture = new DataTexture(data, width, height, RGBAFormat, HalfFloatType);
  texture.colorSpace = LinearSRGBColorSpace;
  texture.generateMipmaps = true;
  texture.minFilter = LinearMipmapLinearFilter;
  texture.magFilter = LinearFilter;
  texture.needsUpdate = true;
  return texture;
}

/**
 * Where a light shows on a `width` × `height` canvas (readCanvas pixels, rows from the bottom): the
 * centroid of the pixels at least `level` in luma, and how many there are.
 */
export function lightOnScreen(pixels: Uint8Array, width: number, height: number, level = 200): { x: number; y: number; pixels: number } {
  let [sx, sy, n] = [0, 0, 0];
  for (let k = 0; k < width * height; k++) {
    if (lumaAt(pixels, k) < level) continue;
    sx += (k % width) + 0.5;
    sy += Math.floor(k / width) + 0.5;
    n++;
  }
  return { x: sx / n, y: sy / n, pixels: n };
}
