import type { DataTexture, WebGLRenderer } from 'three';

/**
 * Uploads the first `rows` rows (`width` texels each) of `data` into `texture` with one
 * texSubImage2D, instead of three's update ranges (which allocate a range object each and a sort
 * comparator every frame). Until three has the texture on the GPU with no full upload pending (the
 * first use, a new texture after a context loss), or without a renderer, it asks three for a full
 * upload instead. Returns nothing: a per-frame call, no allocation.
 */
export function uploadRows(
  renderer: WebGLRenderer | undefined,
  texture: DataTexture,
  width: number,
  rows: number,
  format: number,
  type: number,
  data: ArrayBufferView,
  alignment: 1 | 4,
): void {
  const gpu = renderer ? (renderer.properties.get(texture) as { __webglTexture?: WebGLTexture; __version?: number }) : undefined;
  const handle = gpu?.__webglTexture;
  if (renderer === undefined || handle === undefined || gpu!.__version !== texture.version) {
    texture.needsUpdate = true;
    return;
  }
  const gl = renderer.getContext() as WebGL2RenderingContext;
  const state = renderer.state;
  state.bindTexture(gl.TEXTURE_2D, handle);
  // through three's cache of the unpack state where it keeps one (recent releases); older ones
  // (0.170, the peer range's low end) cache none and set it before each of their own uploads, so
  // the context's own call is right there
  const unpack: { pixelStorei(name: number, value: number | boolean): void } = typeof state.pixelStorei === 'function' ? state : gl;
  unpack.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  unpack.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
  unpack.pixelStorei(gl.UNPACK_ALIGNMENT, alignment);
  unpack.pixelStorei(gl.UNPACK_ROW_LENGTH, 0);
  unpack.pixelStorei(gl.UNPACK_SKIP_PIXELS, 0);
  unpack.pixelStorei(gl.UNPACK_SKIP_ROWS, 0);
  gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, width, rows, format, type, data, 0);
}
