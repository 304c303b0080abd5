import { crc32 as zlibCrc32, deflateSync, inflateSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { crc32, encodePng, paeth } from '../../src/mist/png';

/** A small independent PNG reader (RGBA8, no interlace): chunks, CRCs, inflate, unfilter. */
function decodePng(file: Uint8Array): { width: number; height: number; rgba: Uint8Array; types: string[] } {
  expect(Array.from(file.subarray(0, 8))).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const view = new DataView(file.buffer, file.byteOffset, file.byteLength);
  const types: string[] = [];
  const idat: Uint8Array[] = [];
  let width = 0;
  let height = 0;
  for (let at = 8; at < file.length; ) {
    const length = view.getUint32(at);
    const type = String.fromCharCode(...file.subarray(at + 4, at + 8));
    const data = file.subarray(at + 8, at + 8 + length);
    expect(view.getUint32(at + 8 + length), `CRC of ${type}`).toBe(zlibCrc32(file.subarray(at + 4, at + 8 + length)));
    types.push(type);
    if (type === 'IHDR') {
      width = view.getUint32(at + 8);
      height = view.getUint32(at + 12);
      expect(Array.from(data.subarray(8))).toEqual([8, 6, 0, 0, 0]);
    }
    if (type === 'IDAT') idat.push(data);
    at += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * 4;
  expect(raw.length).toBe(height * (stride + 1));
  const rgba = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    expect(filter).toBeLessThanOrEqual(4);
    for (let i = 0; i < stride; i++) {
      const a = i >= 4 ? rgba[y * stride + i - 4] : 0;
      const b = y > 0 ? rgba[(y - 1) * stride + i] : 0;
      const c = i >= 4 && y > 0 ? rgba[(y - 1) * stride + i - 4] : 0;
      const predicted = [0, a, b, (a + b) >> 1, paeth(a, b, c)][filter];
      rgba[y * stride + i] = (raw[y * (stride + 1) + 1 + i] + predicted) & 0xff;
    }
  }
  return { width, height, rgba, types };
}

const deflate = (data: Uint8Array): Uint8Array => deflateSync(data, { level: 9 });

describe('PNG encoder', () => {
  it('computes the CRC-32 of PNG chunks (matches zlib)', () => {
    const bytes = new TextEncoder().encode('IEND');
    expect(crc32(bytes)).toBe(0xae426082);
    const noise = Uint8Array.from({ length: 1000 }, (_, i) => (i * 2654435761) >>> 24);
    expect(crc32(noise)).toBe(zlibCrc32(noise));
  });

  it('round-trips an image of flat, ramp and noise rows', () => {
    const width = 37;
    const height = 23;
    const rgba = new Uint8Array(width * height * 4);
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const t = (y * width + x) * 4;
        const kind = y % 4;
        // flat rows, horizontal ramps, vertical ramps and hash noise
        rgba[t] = kind === 0 ? 200 : kind === 1 ? x * 7 : kind === 2 ? y * 11 : (x * 2654435761 + y * 40503) >>> 24;
        rgba[t + 1] = (x + y) & 0xff;
        rgba[t + 2] = (x * y) & 0xff;
        rgba[t + 3] = kind === 3 ? 255 - x : 255;
      }
    }
    const png = encodePng(width, height, rgba, deflate);
    const decoded = decodePng(png);
    expect(decoded.types).toEqual(['IHDR', 'IDAT', 'IEND']);
    expect([decoded.width, decoded.height]).toEqual([width, height]);
    expect(Buffer.from(decoded.rgba).equals(Buffer.from(rgba))).toBe(true);
  });

  it('compresses a flat image to almost nothing', () => {
    const rgba = new Uint8Array(256 * 256 * 4).fill(128);
    expect(encodePng(256, 256, rgba, deflate).length).toBeLessThan(1000);
  });

  it('rejects a buffer of the wrong size', () => {
    expect(() => encodePng(4, 4, new Uint8Array(10), deflate)).toThrow(RangeError);
  });
});
