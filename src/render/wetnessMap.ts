import { DataTexture, LinearFilter, RedFormat, UnsignedByteType, type WebGLRenderer } from 'three';
import type { WetnessView } from './types';
import { uploadRows } from './textureUpload';

/**
 * The simulation's wet film (src/sim/fields/wetness.ts) as a texture for the glass: one texel per cell,
 * R = wetness 0…1 (8 bits, linear filtering), texel (i, j) the cell i across from u = −W/2, j up
 * from v = 0. Refilled from the field and uploaded once per frame while the field is on (into
 * a buffer allocated when the grid changes, never per frame); off, nothing is done.
 */
export class WetnessMap {
  texture: DataTexture;
  /** Glass UV → texture UV: the grid covers cols × cell ≥ W (and rows × cell ≥ H). */
  readonly scale = { x: 1, y: 1 };
  /** Whether the last update() found a field to draw. */
  active = false;
  private data = new Uint8Array(1);

  constructor() {
    this.texture = this.createTexture(1, 1);
  }

  private createTexture(width: number, height: number): DataTexture {
    this.data = new Uint8Array(width * height);
    const texture = new DataTexture(this.data, width, height, RedFormat, UnsignedByteType);
    texture.minFilter = texture.magFilter = LinearFilter;
    texture.generateMipmaps = false;
    texture.unpackAlignment = 1;
    texture.name = 'wetness';
    texture.needsUpdate = true;
    return texture;
  }

  /** Reads the field (glass `width` × `height`, m); `renderer` uploads straight into the texture once it is on the GPU. */
  update(field: WetnessView | undefined, width: number, height: number, renderer?: WebGLRenderer): void {
    this.active = field !== undefined && field.enabled && field.cols > 0 && field.rows > 0;
    if (!this.active) return;
    const cols = field!.cols;
    const rows = field!.rows;
    if (cols !== this.texture.image.width || rows !== this.texture.image.height) {
      this.texture.dispose();
      this.texture = this.createTexture(cols, rows);
    }
    this.scale.x = width / (cols * field!.cell);
    this.scale.y = height / (rows * field!.cell);
    const d = this.data;
    for (let j = 0, k = 0; j < rows; j++) for (let i = 0; i < cols; i++, k++) d[k] = Math.round(255 * field!.cellWetness(i, j));
    this.upload(renderer);
  }

  /** The whole grid, in one texSubImage2D (uploadRows). */
  private upload(renderer: WebGLRenderer | undefined): void {
    const image = this.texture.image as { width: number; height: number };
    uploadRows(renderer, this.texture, image.width, image.height, WebGL2RenderingContext.RED, WebGL2RenderingContext.UNSIGNED_BYTE, this.data, 1);
  }

  dispose(): void {
    this.texture.dispose();
  }
}
