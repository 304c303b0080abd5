/**
 * Bake a micro-droplet distribution (generate.ts) into a tileable RGBA8 normal map. Pure: no DOM,
 * no three.js.
 *
 * Texture layout: RGBA8, R,G = mean surface normal x,y · 0.5 + 0.5 (flat glass = 128,128; +x to
 * the right, +y up the image, OpenGL/three.js convention), B = mean water thickness / maxHeight,
 * A = fraction of the texel covered by water.
 *
 * Texel (i, j) (column i, row j from the top) covers tile x ∈ [i/S, (i+1)/S), y ∈ [1 − (j+1)/S,
 * 1 − j/S): tile y runs up the image like a texture's v. The image wraps: a drop that crosses an
 * edge appears on the opposite side too. Every value is the average over supersample×supersample
 * sample points of the texel, which anti-aliases the edges and resolves drops smaller than a
 * texel as partial coverage.
 */
import { capShape } from './cap';

/** The drops to bake: centres and silhouette radii in tile units (see generate.ts). */
export interface BakeDrops {
  count: number;
  x: ArrayLike<number>;
  y: ArrayLike<number>;
  radius: ArrayLike<number>;
}

export interface BakeOptions {
  /** Texels a side. */
  size: number;
  /** Sample points per texel along each axis. */
  supersample: number;
  /** Contact angle of the caps, radians (use the generator's). */
  contactAngle: number;
}

export const DEFAULT_BAKE_OPTIONS: Readonly<BakeOptions> = Object.freeze({
  size: 2048,
  supersample: 8,
  contactAngle: (100 * Math.PI) / 180,
});

export interface BakedMist {
  size: number;
  /** size × size × 4 bytes, rows from the top; the layout in the module comment. */
  rgba: Uint8Array;
  /** Thickness that B = 255 stands for: the apex height of the largest drop, tile units. */
  maxHeight: number;
}

/** Rasterise every drop's spherical cap into a periodic size × size normal/thickness/coverage map. */
export function bakeMist(drops: BakeDrops, overrides: Partial<BakeOptions> = {}): BakedMist {
  const options: BakeOptions = { ...DEFAULT_BAKE_OPTIONS, ...overrides };
  const size = options.size;
  const samples = options.supersample;
  if (!Number.isInteger(size) || size < 1) throw new RangeError(`bake: size must be a positive integer, got ${size}`);
  if (!Number.isInteger(samples) || samples < 1) throw new RangeError(`bake: supersample must be a positive integer`);
  const shape = capShape(options.contactAngle);

  let largest = 0;
  for (let i = 0; i < drops.count; i++) largest = Math.max(largest, drops.radius[i]);
  const maxHeight = largest * shape.apexHeightFactor;

  // Per-texel sums over sample points: normal x, normal y, thickness (texels), covered samples.
  // Drops never overlap, so a sample point belongs to at most one drop and the sums are exact.
  const texels = size * size;
  const sums = new Float32Array(texels * 4);
  const step = 1 / samples;
  for (let d = 0; d < drops.count; d++) {
    const r = drops.radius[d] * size; // silhouette radius, texels
    if (!(r > 0)) continue;
    const sphereRadius = r * shape.sphereRadiusFactor;
    const centreHeight = r * shape.centreHeightFactor;
    const cx = drops.x[d] * size; // texel-space centre; rows grow downwards as y falls
    const cy = (1 - drops.y[d]) * size;
    const r2 = r * r;
    const i0 = Math.floor(cx - r);
    const i1 = Math.floor(cx + r);
    const j0 = Math.floor(cy - r);
    const j1 = Math.floor(cy + r);
    for (let j = j0; j <= j1; j++) {
      const row = (((j % size) + size) % size) * size;
      for (let i = i0; i <= i1; i++) {
        // nearest point of the texel square to the centre: skip texels the disc misses
        const nx = Math.max(i, Math.min(cx, i + 1)) - cx;
        const ny = Math.max(j, Math.min(cy, j + 1)) - cy;
        if (nx * nx + ny * ny >= r2) continue;
        let sumX = 0;
        let sumY = 0;
        let sumH = 0;
        let covered = 0;
        for (let b = 0; b < samples; b++) {
          const dy = j + (b + 0.5) * step - cy; // down the image
          for (let a = 0; a < samples; a++) {
            const dx = i + (a + 0.5) * step - cx;
            const rho2 = dx * dx + dy * dy;
            if (rho2 >= r2) continue;
            // upper sphere surface over (dx, dy): normal (dx, dy, z) / R with z = √(R² − ρ²)
            const z = Math.sqrt(sphereRadius * sphereRadius - rho2);
            sumX += dx / sphereRadius;
            sumY -= dy / sphereRadius; // +y is up the image
            sumH += z + centreHeight;
            covered++;
          }
        }
        if (covered === 0) continue;
        const t = (row + (((i % size) + size) % size)) * 4;
        sums[t] += sumX;
        sums[t + 1] += sumY;
        sums[t + 2] += sumH;
        sums[t + 3] += covered;
      }
    }
  }

  const rgba = new Uint8Array(texels * 4);
  const perTexel = 1 / (samples * samples);
  const heightScale = maxHeight > 0 ? 255 / (maxHeight * size) : 0; // thickness texels → byte
  for (let t = 0; t < texels * 4; t += 4) {
    rgba[t] = toByte(127.5 + 127.5 * sums[t] * perTexel);
    rgba[t + 1] = toByte(127.5 + 127.5 * sums[t + 1] * perTexel);
    rgba[t + 2] = toByte(sums[t + 2] * perTexel * heightScale);
    rgba[t + 3] = toByte(255 * sums[t + 3] * perTexel);
  }
  return { size, rgba, maxHeight };
}

function toByte(value: number): number {
  return Math.max(0, Math.min(255, Math.round(value)));
}
