/**
 * Ground truth as files (the formats the README documents): PNGs per frame, aligned pixel for pixel
 * with the output video, and one JSON line of drops per frame. PNGs are written here (the browser's
 * canvas encoder only writes 8-bit RGBA): greyscale 8 or 16 bits, or RGB, deflated by the
 * browser's CompressionStream.
 */
import { chunk } from '../mist/png';
import type { OfflineFrame } from './offline';

async function deflate(data: Uint8Array): Promise<Uint8Array> {
  const stream = new Blob([data as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new CompressionStream('deflate'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

/**
 * A PNG of `channels` (1 grey, 3 RGB) samples of `bits` (8 or 16) per pixel, rows from the top;
 * 16-bit samples big-endian as PNG wants them. Each row gets the Sub filter (neighbouring pixels
 * of these maps are alike).
 */
export async function encodePngSamples(width: number, height: number, channels: 1 | 3, bits: 8 | 16, samples: Uint8Array | Uint16Array): Promise<Uint8Array> {
  const bytesPerPixel = (channels * bits) / 8;
  const stride = width * bytesPerPixel;
  const raw = new Uint8Array(height * (stride + 1));
  const row = new Uint8Array(stride);
  for (let y = 0; y < height; y++) {
    if (bits === 16) {
      for (let i = 0; i < width * channels; i++) {
        const v = samples[y * width * channels + i];
        row[2 * i] = v >> 8;
        row[2 * i + 1] = v & 255;
      }
    } else {
      row.set((samples as Uint8Array).subarray(y * stride, (y + 1) * stride));
    }
    const o = y * (stride + 1);
    raw[o] = 1; // Sub
    for (let i = 0; i < stride; i++) raw[o + 1 + i] = (row[i] - (i >= bytesPerPixel ? row[i - bytesPerPixel] : 0)) & 255;
  }
  const header = new Uint8Array(13);
  const view = new DataView(header.buffer);
  view.setUint32(0, width);
  view.setUint32(4, height);
  header[8] = bits;
  header[9] = channels === 1 ? 0 : 2;
  const parts = [new Uint8Array([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk('IHDR', header), chunk('IDAT', await deflate(raw)), chunk('IEND', new Uint8Array(0))];
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

/** An RGB PNG (8 bits) of RGBA8 pixels, rows from the top. */
export function rgbPng(width: number, height: number, rgba: Uint8Array): Promise<Uint8Array> {
  const n = width * height;
  const rgb = new Uint8Array(3 * n);
  for (let p = 0; p < n; p++) {
    rgb[3 * p] = rgba[4 * p];
    rgb[3 * p + 1] = rgba[4 * p + 1];
    rgb[3 * p + 2] = rgba[4 * p + 2];
  }
  return encodePngSamples(width, height, 3, 8, rgb);
}

/**
 * The PNG files of a frame's ground truth, by file name suffix (`rained.png` (lossless; left out
 * with `rained: false`, where the frames are written on their own), `clean.png`, `mask.png`,
 * `instance.png` (16-bit), …).
 */
export async function groundTruthPngs(frame: OfflineFrame, what: { rained?: boolean } = {}): Promise<Record<string, Uint8Array>> {
  const truth = frame.groundTruth;
  if (truth === null) return {};
  const { width, height } = frame;
  const n = width * height;
  const mask = new Uint8Array(n);
  const density = new Uint8Array(n);
  const thickness = new Uint16Array(n);
  const normal = new Uint8Array(3 * n);
  for (let p = 0; p < n; p++) {
    mask[p] = Math.round(truth.coverage[p] * 255);
    density[p] = Math.round(Math.min(1, Math.max(0, truth.density[p])) * 255);
    thickness[p] = Math.min(65535, Math.round(truth.thickness[p] * 1000)); // µm
    const nu = truth.normal[2 * p];
    const nv = truth.normal[2 * p + 1];
    const nn = Math.sqrt(Math.max(0, 1 - nu * nu - nv * nv));
    normal[3 * p] = Math.round((nu * 0.5 + 0.5) * 255);
    normal[3 * p + 1] = Math.round((nv * 0.5 + 0.5) * 255);
    normal[3 * p + 2] = Math.round((nn * 0.5 + 0.5) * 255);
  }
  const [clean, maskPng, thicknessPng, normalPng, densityPng, instancePng] = await Promise.all([
    rgbPng(width, height, truth.clean),
    encodePngSamples(width, height, 1, 8, mask),
    encodePngSamples(width, height, 1, 16, thickness),
    encodePngSamples(width, height, 3, 8, normal),
    encodePngSamples(width, height, 1, 8, density),
    encodePngSamples(width, height, 1, 16, truth.instance),
  ]);
  const files: Record<string, Uint8Array> = what.rained === false ? {} : { 'rained.png': await rgbPng(width, height, truth.rained) };
  return { ...files, 'clean.png': clean, 'mask.png': maskPng, 'thickness.png': thicknessPng, 'normal.png': normalPng, 'density.png': densityPng, 'instance.png': instancePng };
}

/** One line of drops.jsonl: the frame, its time and its visible drops. */
export function dropsLine(frame: OfflineFrame): string {
  return JSON.stringify({ frame: frame.index, time: frame.timestamp, drops: frame.groundTruth?.drops ?? [] });
}

/** File stem of frame `index`: six digits. */
export function frameStem(index: number): string {
  return String(index).padStart(6, '0');
}
