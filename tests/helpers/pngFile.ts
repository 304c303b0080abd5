// PNG files in Node for the tests: decoding any non-interlaced grey, RGB or RGBA file of 8 or
// 16 bits (every filter type), and writing an RGBA one (src/mist/png.ts with zlib).
import { deflateSync, inflateSync } from 'node:zlib';
import { encodePng, paeth } from '../../src/mist/png';

export interface DecodedPng {
  width: number;
  height: number;
  bits: number;
  /** Samples per pixel: 1 grey, 3 RGB, 4 RGBA. */
  channels: number;
  /** Samples, rows from the top (16-bit values as numbers up to 65535). */
  samples: Uint16Array;
}

export function decodePng(bytes: Uint8Array): DecodedPng {
  const signature = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
  if (!signature.every((b, i) => bytes[i] === b)) throw new Error('not a PNG');
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let at = 8;
  let width = 0;
  let height = 0;
  let bits = 0;
  let colour = 0;
  const idat: Uint8Array[] = [];
  while (at < bytes.length) {
    const length = view.getUint32(at);
    const type = String.fromCharCode(...bytes.subarray(at + 4, at + 8));
    const data = bytes.subarray(at + 8, at + 8 + length);
    if (type === 'IHDR') {
      width = view.getUint32(at + 8);
      height = view.getUint32(at + 12);
      bits = data[8];
      colour = data[9];
      if (data[12] !== 0) throw new Error('interlaced PNGs are not read here');
    } else if (type === 'IDAT') idat.push(data);
    else if (type === 'IEND') break;
    at += 12 + length;
  }
  const channels = { 0: 1, 2: 3, 6: 4 }[colour as 0 | 2 | 6];
  if (!channels || (bits !== 8 && bits !== 16)) throw new Error(`colour type ${colour} at ${bits} bits is not read here`);
  const raw = inflateSync(Buffer.concat(idat));
  const bpp = (channels * bits) / 8;
  const stride = width * bpp;
  const rows = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; i++) {
      const left = i >= bpp ? rows[y * stride + i - bpp] : 0;
      const up = y > 0 ? rows[(y - 1) * stride + i] : 0;
      const upLeft = y > 0 && i >= bpp ? rows[(y - 1) * stride + i - bpp] : 0;
      const predictor = [0, left, up, (left + up) >> 1, paeth(left, up, upLeft)][filter];
      rows[y * stride + i] = (line[i] + predictor) & 255;
    }
  }
  const samples = new Uint16Array(width * height * channels);
  for (let i = 0; i < samples.length; i++) samples[i] = bits === 16 ? (rows[2 * i] << 8) | rows[2 * i + 1] : rows[i];
  return { width, height, bits, channels, samples };
}

/** An RGBA8 PNG of `rgba` (rows from the top). */
export function writePng(width: number, height: number, rgba: Uint8Array): Uint8Array {
  return encodePng(width, height, rgba, (data) => new Uint8Array(deflateSync(data)));
}
