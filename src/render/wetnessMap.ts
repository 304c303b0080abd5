import { DataTexture, LinearFilter, RedFormat, UnsignedByteType, type WebGLRenderer } from 'three';
import type { WetnessView } from './types';

/**
 * The simulation's wet film (src/sim/wetness.ts) as a texture for the glass: one texel per cell,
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

  /** texSubImage2D of the whole grid; through three (a full upload) until the texture is on the GPU. */
  private upload(renderer: WebGLRenderer | undefined): void {
    const gpu = renderer ? (renderer.properties.get(this.texture) as { __webglTexture?: WebGLTexture; __version?: number }) : undefined;
    const handle = gpu?.__webglTexture;
    if (renderer === undefined || handle === undefined || gpu!.__version !== this.texture.version) {
      this.texture.needsUpdate = true;
      return;
    }
    const gl = renderer.getContext() as WebGL2RenderingContext;
    const state = renderer.state;
    state.bindTexture(gl.TEXTURE_2D, handle);
    // (as DropBuffer.update: three's cache of the unpack state where it keeps one)
    if (typeof state.pixelStorei === 'function') {
      state.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
      state.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
      state.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
      state.pixelStorei(gl.UNPACK_ROW_LENGTH, 0);
      state.pixelStorei(gl.UNPACK_SKIP_PIXELS, 0);
      state.pixelStorei(gl.UNPACK_SKIP_ROWS, 0);
    } else {
      gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
      gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
      gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
      gl.pixelStorei(gl.UNPACK_ROW_LENGTH, 0);
      gl.pixelStorei(gl.UNPACK_SKIP_PIXELS, 0);
      gl.pixelStorei(gl.UNPACK_SKIP_ROWS, 0);
    }
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, this.texture.image.width, this.texture.image.height, gl.RED, gl.UNSIGNED_BYTE, this.data, 0);
  }

  dispose(): void {
    this.texture.dispose();
  }
}
