import { BufferAttribute, BufferGeometry, DataTexture, FloatType, NearestFilter, RGBAFormat, type WebGLRenderer } from 'three';
import type { DropPool } from '../sim/state/pool';
import dropDataChunk from './dropData.glsl?raw';
import dropShapeChunk from './dropShape.glsl?raw';
import { chunkAlone } from './shaderIncludes';
import { uploadRows } from './textureUpload';

/** At or below this speed, m/s, the drop quad takes its frame at rest (dropQuad.glsl). */
const STILL_SPEED = 1e-4;

/** GLSL of the drop fetch (fetchDrop(), aDrop, aMotion, corner); prepend it to a drop vertex shader. */
export const DROP_DATA_GLSL = dropDataChunk;
/** GLSL of a drop's quad (dropQuad(), uPixelAngle); after GLASS_GLSL and DROP_DATA_GLSL. */
export const DROP_QUAD_GLSL = chunkAlone('dropQuad.glsl');
/** GLSL of a drop's surface at a fragment (dropSurface(), dropDepth()); in drop fragment shaders. */
export const DROP_SHAPE_GLSL = dropShapeChunk;

/** Texels per row of the drop data texture (two per drop). */
const ROW_TEXELS = 1024;

/**
 * The live drops for the GPU, allocated once at the pool's capacity and shared by every pass that
 * draws drops (normal map, trail clearing): a float texture the vertex shader reads ("vertex
 * pulling") and a static index buffer of one quad per drop. A frame copies only the `count` live
 * drops, uploads only the rows they fill, and draws them all in one call (draw range 6·count).
 *
 * Why not InstancedBufferGeometry: software WebGL (SwiftShader, the test and CI renderer) runs an
 * instanced draw as one internal draw per instance, ~10 µs each, which made 10k drops cost
 * ~150 ms a pass; pulling from a texture costs the same on a GPU and nothing extra there.
 */
export class DropBuffer {
  readonly geometry = new BufferGeometry();
  /** RGBA32F, 2 texels per drop i at texel 2i, 2i+1: (u m, v m, radius m, stretch ≥ 1), (vel u m/s, vel v m/s, speed m/s, ±(η + 2 · outline), negative while pinned). */
  readonly texture: DataTexture;
  /** The uniform of dropData.glsl. */
  readonly uniforms: { uDropData: { value: DataTexture }; uShutter: { value: number } };
  readonly capacity: number;
  /** Drops uploaded by the last update() (those the wiper carries are left out). */
  count = 0;
  private readonly data: Float32Array;
  private fastest = 0;

  constructor(capacity: number) {
    this.capacity = Math.max(1, capacity);
    const height = Math.ceil((2 * this.capacity) / ROW_TEXELS);
    this.data = new Float32Array(ROW_TEXELS * height * 4);
    this.texture = new DataTexture(this.data, ROW_TEXELS, height, RGBAFormat, FloatType);
    this.texture.minFilter = this.texture.magFilter = NearestFilter;
    this.texture.generateMipmaps = false;
    this.texture.name = 'dropData';
    this.texture.needsUpdate = true;
    // uShutter (dropQuad.glsl): the exposure, s, that every pass drawing the drops smears them over
    this.uniforms = { uDropData: { value: this.texture }, uShutter: { value: 0 } };

    const index = new Uint32Array(this.capacity * 6);
    for (let i = 0; i < this.capacity; i++) {
      const v = 4 * i;
      index.set([v, v + 1, v + 2, v, v + 2, v + 3], 6 * i);
    }
    this.geometry.setIndex(new BufferAttribute(index, 1));
    this.geometry.setDrawRange(0, 0);
  }

  /** The exposure of this frame, s (0: drops drawn sharp): every pass that draws the drops smears them over the way they go in it. */
  setShutter(seconds: number): void {
    const value = Number.isFinite(seconds) && seconds > 0 ? seconds : 0;
    if (this.uniforms.uShutter.value !== value) this.uniforms.uShutter.value = value; // (a float store boxes: only on change)
  }

  /** The fastest drop's speed at the last update(), m/s (0 with no drops). */
  get maxSpeed(): number {
    return this.fastest;
  }

  /**
   * Copies the live drops of `pool` (at most `capacity`) and uploads the rows they fill. With the
   * `renderer` that draws them, the rows go straight to the texture in one texSubImage2D (three's
   * update ranges allocate a range object each and a sort comparator every frame); without it, or
   * before the texture is on the GPU, three uploads the whole texture at its next use.
   */
  update(pool: DropPool, renderer?: WebGLRenderer): void {
    const n = Math.min(pool.count, this.capacity);
    const d = this.data;
    const { posU, posV, radius, height, stretch, velU, velV, speed, pinned, wiped, shape, peanut, peanutAxis } = pool;
    let fastest = 0;
    let drawn = 0;
    for (let i = 0, k = 0; i < n; i++) {
      // a drop the blade carries is part of the bead of water ahead of it (WiperMesh), not a lens
      if (wiped[i] === 1) continue;
      d[k] = posU[i];
      d[k + 1] = posV[i];
      d[k + 2] = radius[i];
      d[k + 3] = stretch[i];
      d[k + 4] = velU[i];
      d[k + 5] = velV[i];
      d[k + 6] = speed[i];
      if (pinned[i] === 1 && peanut[i] > 0 && speed[i] <= STILL_SPEED) {
        // a pinned merged drop's oval, in its velocity's place (it has none): the outline's second
        // harmonic (a₂ cos 2θ, a₂ sin 2θ) in the drop's frame at rest, x up the glass and y to −u
        // (dropQuad.glsl), where the long axis at φ from +u lies at θ = atan2(−cos φ, sin φ)
        const theta = Math.atan2(-Math.cos(peanutAxis[i]), Math.sin(peanutAxis[i]));
        d[k + 4] = peanut[i] * Math.cos(2 * theta);
        d[k + 5] = peanut[i] * Math.sin(2 * theta);
      }
      // the cap's height over its contact radius (a pool filled without heights: hemispheres)
      // plus twice its outline, negative while pinned (dropData.glsl)
      const eta = height[i] > 0 && radius[i] > 0 ? Math.min(height[i] / radius[i], 1) : 1;
      const packed = eta + 2 * Math.min(shape[i], 2);
      d[k + 7] = pinned[i] === 1 ? -packed : packed;
      if (speed[i] > fastest) fastest = speed[i];
      k += 8;
      drawn++;
    }
    this.fastest = fastest;
    this.count = drawn;
    this.geometry.setDrawRange(0, 6 * drawn);
    if (drawn === 0) return;
    const rows = Math.ceil((2 * drawn) / ROW_TEXELS);
    uploadRows(renderer, this.texture, ROW_TEXELS, rows, WebGL2RenderingContext.RGBA, WebGL2RenderingContext.FLOAT, d, 4);
  }

  dispose(): void {
    this.geometry.dispose();
    this.texture.dispose();
  }
}
