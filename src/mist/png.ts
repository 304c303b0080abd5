/**
 * A minimal PNG encoder for 8-bit RGBA images. The zlib stream is made by a `deflate` function the
 * caller passes in (node:zlib `deflateSync` in scripts/, CompressionStream('deflate') or a library
 * in a browser), so this module imports nothing platform-specific.
 *
 * Each row gets the filter (None, Sub, Up, Average, Paeth) with the smallest sum of absolute
 * filtered bytes, the usual heuristic of libpng.
 */

/** Compress bytes into a zlib (RFC 1950) stream, e.g. `(data) => zlib.deflateSync(data, { level: 9 })`. */
export type Deflate = (data: Uint8Array) => Uint8Array;

const SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

/** CRC-32 (ISO 3309, polynomial 0xEDB88320), table-driven. */
const CRC_TABLE = (() => {
  const table = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
})();

/** CRC-32 of `bytes` (as PNG chunks use it). */
export function crc32(bytes: Uint8Array, crc = 0): number {
  let c = ~crc >>> 0;
  for (let i = 0; i < bytes.length; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return ~c >>> 0;
}

/** Encode a width × height RGBA8 image (rows from the top, 4 bytes a pixel) as a PNG file. */
export function encodePng(width: number, height: number, rgba: Uint8Array, deflate: Deflate): Uint8Array {
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1) {
    throw new RangeError(`png: bad size ${width}×${height}`);
  }
  if (rgba.length !== width * height * 4) throw new RangeError(`png: expected ${width * height * 4} bytes, got ${rgba.length}`);

  const header = new Uint8Array(13);
  const view = new DataView(header.buffer);
  view.setUint32(0, width);
  view.setUint32(4, height);
  header[8] = 8; // bit depth
  header[9] = 6; // colour type: RGBA
  header[10] = 0; // compression: deflate
  header[11] = 0; // filter method 0 (five adaptive filters)
  header[12] = 0; // no interlace

  const idat = deflate(filterRows(width, height, rgba));
  const chunks = [chunk('IHDR', header), chunk('IDAT', idat), chunk('IEND', new Uint8Array(0))];
  const file = new Uint8Array(SIGNATURE.length + chunks.reduce((n, c) => n + c.length, 0));
  file.set(SIGNATURE, 0);
  let offset = SIGNATURE.length;
  for (const c of chunks) {
    file.set(c, offset);
    offset += c.length;
  }
  return file;
}

/** A PNG chunk: length, type, data, CRC(type + data). */
export function chunk(type: string, data: Uint8Array): Uint8Array {
  const out = new Uint8Array(12 + data.length);
  const view = new DataView(out.buffer);
  view.setUint32(0, data.length);
  for (let i = 0; i < 4; i++) out[4 + i] = type.charCodeAt(i);
  out.set(data, 8);
  view.setUint32(8 + data.length, crc32(out.subarray(4, 8 + data.length)));
  return out;
}

/** Raw IDAT payload: per row one filter-type byte then the filtered row. */
function filterRows(width: number, height: number, rgba: Uint8Array): Uint8Array {
  const stride = width * 4;
  const out = new Uint8Array(height * (stride + 1));
  const candidate = new Uint8Array(stride);
  const best = new Uint8Array(stride);
  const zeroRow = new Uint8Array(stride);
  for (let y = 0; y < height; y++) {
    const row = rgba.subarray(y * stride, (y + 1) * stride);
    const up = y > 0 ? rgba.subarray((y - 1) * stride, y * stride) : zeroRow;
    let bestType = 0;
    let bestCost = Infinity;
    for (let type = 0; type < 5; type++) {
      let cost = 0;
      for (let i = 0; i < stride; i++) {
        const left = i >= 4 ? row[i - 4] : 0;
        const above = up[i];
        const upperLeft = i >= 4 ? up[i - 4] : 0;
        let predicted = 0;
        if (type === 1) predicted = left;
        else if (type === 2) predicted = above;
        else if (type === 3) predicted = (left + above) >> 1;
        else if (type === 4) predicted = paeth(left, above, upperLeft);
        const value = (row[i] - predicted) & 0xff;
        candidate[i] = value;
        cost += value < 128 ? value : 256 - value; // as a signed byte
      }
      if (cost < bestCost) {
        bestCost = cost;
        bestType = type;
        best.set(candidate);
      }
    }
    out[y * (stride + 1)] = bestType;
    out.set(best, y * (stride + 1) + 1);
  }
  return out;
}

/** The Paeth predictor of PNG: whichever of left, above, upper-left is closest to left + above − upper-left. */
export function paeth(left: number, above: number, upperLeft: number): number {
  const p = left + above - upperLeft;
  const pa = Math.abs(p - left);
  const pb = Math.abs(p - above);
  const pc = Math.abs(p - upperLeft);
  if (pa <= pb && pa <= pc) return left;
  if (pb <= pc) return above;
  return upperLeft;
}
