import { DataTexture, LinearFilter, LinearMipmapLinearFilter, LinearMipmapNearestFilter, RepeatWrapping, RGBAFormat } from 'three';
import { NOISE_LENGTH, NOISE_WIDTH } from './layout';

/** Deterministic 32-bit PRNG (mulberry32), uniform in [0, 1). */
export function createRandom(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * Tileable value noise, 256² RGBA8: r = fine grain (32 cells), g = large blotches (4 cells),
 * b = medium mottling (12 cells). Each channel sums two octaves.
 */
export function createNoise(random: () => number): Uint8Array {
  const size = 256;
  const data = new Uint8Array(size * size * 4);
  const lattice = new Float32Array(64 * 64);
  const octave = (cells: number, channel: number, weight: number): void => {
    for (let i = 0; i < cells * cells; i++) lattice[i] = random();
    const cellSize = size / cells;
    for (let y = 0; y < size; y++) {
      const gy = y / cellSize;
      const y0 = Math.floor(gy);
      const fy = gy - y0;
      const sy = fy * fy * (3 - 2 * fy);
      const row0 = (y0 % cells) * cells;
      const row1 = ((y0 + 1) % cells) * cells;
      for (let x = 0; x < size; x++) {
        const gx = x / cellSize;
        const x0 = Math.floor(gx);
        const fx = gx - x0;
        const sx = fx * fx * (3 - 2 * fx);
        const c0 = x0 % cells;
        const c1 = (x0 + 1) % cells;
        const top = lattice[row0 + c0] + (lattice[row0 + c1] - lattice[row0 + c0]) * sx;
        const bottom = lattice[row1 + c0] + (lattice[row1 + c1] - lattice[row1 + c0]) * sx;
        const index = (y * size + x) * 4 + channel;
        data[index] = Math.min(255, data[index] + (top + (bottom - top) * sy) * 255 * weight);
      }
    }
  };
  octave(32, 0, 0.6);
  octave(64, 0, 0.4);
  octave(4, 1, 0.7);
  octave(8, 1, 0.3);
  octave(12, 2, 0.65);
  octave(24, 2, 0.35);
  return data;
}

/**
 * The ground's noise as one texture in road coordinates, so that a pixel fetches it once, not
 * three times: NOISE_WIDTH × NOISE_LENGTH m (8 × 24, tiling), 64 texels per m. r = the grain
 * (the 256² noise's r over 4 m tiles, texel for texel), g = the blotches (its g over the whole
 * tile), b = the mottling (its b over 8 × 6 m tiles, so that it tiles the 8 m across).
 */
export function createGroundNoiseTexture(noise: Uint8Array): DataTexture {
  const size = 256;
  const width = NOISE_WIDTH * 64;
  const length = NOISE_LENGTH * 64;
  const data = new Uint8Array(width * length * 4);
  // bilinear, wrapping, of the 256² noise: per column and row, the two texels and the weight
  const taps = (count: number, texelsPerTexel: number): { i0: Int32Array; i1: Int32Array; f: Float32Array } => {
    const i0 = new Int32Array(count);
    const i1 = new Int32Array(count);
    const f = new Float32Array(count);
    for (let i = 0; i < count; i++) {
      const u = (i + 0.5) * texelsPerTexel - 0.5;
      const u0 = Math.floor(u);
      i0[i] = ((u0 % size) + size) % size;
      i1[i] = (i0[i] + 1) % size;
      f[i] = u - u0;
    }
    return { i0, i1, f };
  };
  const across = taps(width, size / (8 * 64)); // blotch and mottle: 8 m across the tile
  const blotchAlong = taps(length, size / (24 * 64));
  const mottleAlong = taps(length, size / (6 * 64));
  for (let j = 0; j < length; j++) {
    const grainRow = (j % size) * size * 4;
    // rows of the blotch (g) and mottle (b) samples, and their weights
    const b0 = blotchAlong.i0[j] * size * 4 + 1;
    const b1 = blotchAlong.i1[j] * size * 4 + 1;
    const bf = blotchAlong.f[j];
    const m0 = mottleAlong.i0[j] * size * 4 + 2;
    const m1 = mottleAlong.i1[j] * size * 4 + 2;
    const mf = mottleAlong.f[j];
    for (let i = 0; i < width; i++) {
      const k = (j * width + i) * 4;
      const a0 = across.i0[i] * 4;
      const a1 = across.i1[i] * 4;
      const fx = across.f[i];
      const bTop = noise[b0 + a0] + (noise[b0 + a1] - noise[b0 + a0]) * fx;
      const bBottom = noise[b1 + a0] + (noise[b1 + a1] - noise[b1 + a0]) * fx;
      const mTop = noise[m0 + a0] + (noise[m0 + a1] - noise[m0 + a0]) * fx;
      const mBottom = noise[m1 + a0] + (noise[m1 + a1] - noise[m1 + a0]) * fx;
      data[k] = noise[grainRow + (i % size) * 4];
      data[k + 1] = Math.round(bTop + (bBottom - bTop) * bf);
      data[k + 2] = Math.round(mTop + (mBottom - mTop) * mf);
      data[k + 3] = 255;
    }
  }
  const texture = new DataTexture(data, width, length, RGBAFormat);
  texture.wrapS = RepeatWrapping;
  texture.wrapT = RepeatWrapping;
  texture.magFilter = LinearFilter;
  // the nearer mip level, not a blend of two: SwiftShader filters half the texels (the ground's
  // noise ~13 of ~25 ms less), for a difference of 0.04/255 on average (the noise is soft and fogged)
  texture.minFilter = LinearMipmapNearestFilter;
  texture.generateMipmaps = true;
  // no anisotropic filtering: SwiftShader takes up to 8 trilinear samples per fetch at the road's
  // grazing angles (~40 ms of ~75 for the ground at 1024×512), for a difference of 0.15/255 on
  // average (the fog hides the far road the extra taps would sharpen)
  texture.needsUpdate = true;
  return texture;
}

/** Radial falloff for light halos and spray, 64² RGBA8 (white, alpha = intensity). */
export function createGlowTexture(): DataTexture {
  const size = 64;
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const dx = (x + 0.5) / size * 2 - 1;
      const dy = (y + 0.5) / size * 2 - 1;
      const r2 = dx * dx + dy * dy;
      const intensity = Math.max(0, Math.exp(-r2 * 4.5) - Math.exp(-4.5)) / (1 - Math.exp(-4.5));
      const index = (y * size + x) * 4;
      data[index] = data[index + 1] = data[index + 2] = 255;
      data[index + 3] = Math.round(intensity * 255);
    }
  }
  const texture = new DataTexture(data, size, size, RGBAFormat);
  texture.magFilter = LinearFilter;
  texture.minFilter = LinearMipmapLinearFilter;
  texture.generateMipmaps = true;
  texture.needsUpdate = true;
  return texture;
}

