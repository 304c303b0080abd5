/**
 * Encodes the micro-droplet map the package ships (src/assets/microdroplets.webp) from the
 * lossless 1024² master that `npm run gen:mist` writes (src/assets/microdroplets-1024.png):
 *
 *   npx tsx scripts/package/encode-map.ts [--master FILE] [--size 512] [--near-lossless 40]
 *
 * The master is box-filtered down to `size` (what the GPU's mip chain does, so every mip level the
 * renderer samples on a canvas up to ~1600 px tall is the master's own), then WebP-encoded
 * losslessly after near-lossless preprocessing (values moved by at most a few steps where that
 * shortens the code). Needs `cwebp` (Debian package `webp`). Prints the file size and the error
 * against the box-filtered master, per channel, at every mip level.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { deflateSync, inflateSync } from 'node:zlib';
import { encodePng, paeth } from '../../src/mist/png';

const root = resolve(import.meta.dirname, '../..');
const argv = process.argv.slice(2);
const option = (name: string, fallback: string): string => {
  const at = argv.indexOf(`--${name}`);
  return at >= 0 && argv[at + 1] !== undefined ? argv[at + 1] : fallback;
};
const master = resolve(root, option('master', 'src/assets/microdroplets-1024.png'));
const size = Number(option('size', '512'));
const nearLossless = Number(option('near-lossless', '40'));
const out = resolve(root, option('out', 'src/assets/microdroplets.webp'));

/** RGBA8 non-interlaced PNG (what src/mist/png.ts writes) → pixels. */
export function decodePng(file: Uint8Array): { width: number; height: number; rgba: Uint8Array } {
  const view = new DataView(file.buffer, file.byteOffset, file.byteLength);
  const idat: Uint8Array[] = [];
  let width = 0;
  let height = 0;
  for (let at = 8; at < file.length; ) {
    const length = view.getUint32(at);
    const type = String.fromCharCode(...file.subarray(at + 4, at + 8));
    if (type === 'IHDR') {
      width = view.getUint32(at + 8);
      height = view.getUint32(at + 12);
      if (file[at + 16] !== 8 || file[at + 17] !== 6 || file[at + 20] !== 0) throw new Error('encode-map: the master must be an RGBA8, non-interlaced PNG');
    }
    if (type === 'IDAT') idat.push(file.subarray(at + 8, at + 8 + length));
    at += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * 4;
  const rgba = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const type = raw[y * (stride + 1)];
    for (let x = 0; x < stride; x++) {
      const byte = raw[y * (stride + 1) + 1 + x];
      const left = x >= 4 ? rgba[y * stride + x - 4] : 0;
      const above = y > 0 ? rgba[(y - 1) * stride + x] : 0;
      const upperLeft = x >= 4 && y > 0 ? rgba[(y - 1) * stride + x - 4] : 0;
      const predicted = [0, left, above, (left + above) >> 1, paeth(left, above, upperLeft)][type];
      rgba[y * stride + x] = (byte + predicted) & 255;
    }
  }
  return { width, height, rgba };
}

/** Halves a square RGBA image by 2×2 box filtering (exact means, not rounded). */
function halve(data: Float64Array, width: number): Float64Array {
  const n = width / 2;
  const result = new Float64Array(n * n * 4);
  for (let y = 0; y < n; y++) {
    for (let x = 0; x < n; x++) {
      for (let c = 0; c < 4; c++) {
        const at = (i: number, j: number): number => data[(j * width + i) * 4 + c];
        result[(y * n + x) * 4 + c] = (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1)) / 4;
      }
    }
  }
  return result;
}

const png = decodePng(readFileSync(master));
if (png.width !== png.height || png.width % size !== 0) throw new Error(`encode-map: a ${png.width}² master cannot be boxed down to ${size}²`);
let reference: Float64Array = Float64Array.from(png.rgba);
for (let w = png.width; w > size; w /= 2) reference = halve(reference, w);
const target = Uint8Array.from(reference, (v) => Math.round(v));

const work = mkdtempSync(join(tmpdir(), 'encode-map-'));
try {
  const input = join(work, 'map.png');
  writeFileSync(input, encodePng(size, size, target, (d) => deflateSync(d, { level: 9 })));
  execFileSync('cwebp', ['-quiet', '-lossless', '-exact', '-z', '9', '-near_lossless', String(nearLossless), input, '-o', out]);
  const decoded = join(work, 'map.pam');
  execFileSync('dwebp', ['-quiet', out, '-pam', '-o', decoded]);
  const pam = readFileSync(decoded);
  const header = pam.toString('latin1', 0, 128);
  let shipped: Float64Array = Float64Array.from(pam.subarray(header.indexOf('ENDHDR\n') + 7));
  let exact: Float64Array = reference;
  const levels: string[] = [];
  for (let w = size, level = 0; w >= 16; w /= 2, level++) {
    const max = [0, 0, 0, 0];
    const sum = [0, 0, 0, 0];
    for (let i = 0; i < w * w * 4; i++) {
      const e = Math.abs(shipped[i] - exact[i]);
      max[i % 4] = Math.max(max[i % 4], e);
      sum[i % 4] += e;
    }
    levels.push(`level ${level} (${w}²): max |error| RGBA ${max.map((v) => v.toFixed(2)).join(' ')}, mean ${sum.map((v) => (v / (w * w)).toFixed(3)).join(' ')} (of 255)`);
    shipped = halve(shipped, w);
    exact = halve(exact, w);
  }
  console.log(`${out}: ${size}² from a ${png.width}² master, ${statSync(out).size} bytes (master ${statSync(master).size} bytes)`);
  for (const line of levels) console.log(`  ${line}`);
} finally {
  rmSync(work, { recursive: true, force: true });
}
