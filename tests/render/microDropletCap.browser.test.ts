// The micro-droplet map is decoded off the main thread and capped like the backgrounds (issue 27,
// item 7): a map wider than MAX_MAP_SIZE (4096 px, the backgrounds' MAX_PICTURE_SIZE) is scaled
// down before upload, and the decoded data is the map's own (no premultiplied alpha, the rows as an
// image element's upload gives them).
import { describe, expect, it } from 'vitest';
import { MAX_PICTURE_SIZE } from '../../src/background/imageSource';
import { MAX_MAP_SIZE, MicroDropletMap, defaultMicroDropletUrl, loadMicroDropletTexture } from '../../src/render/microDroplets';

/** A `width` × `height` opaque PNG as an object URL. */
async function pictureUrl(width: number, height: number): Promise<string> {
  const canvas = new OffscreenCanvas(width, height);
  const context = canvas.getContext('2d')!;
  context.fillStyle = 'rgb(128, 140, 60)';
  context.fillRect(0, 0, width, height);
  return URL.createObjectURL(await canvas.convertToBlob({ type: 'image/png' }));
}

/** The RGBA8 texels WebGL2 holds after uploading `source` with the given unpack state. */
function uploaded(source: TexImageSource, flipY: boolean): Uint8Array {
  const canvas = new OffscreenCanvas(1, 1);
  const gl = canvas.getContext('webgl2')!;
  const { width, height } = source as { width: number; height: number };
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, flipY);
  gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
  gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, source);
  const framebuffer = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  const pixels = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return pixels;
}

describe('the micro-droplet map cap', () => {
  it('is the backgrounds’ cap', () => {
    expect(MAX_MAP_SIZE).toBe(MAX_PICTURE_SIZE);
  });

  it('a map wider than 4096 px is scaled down to 4096, decoded as a bitmap (off the main thread)', async () => {
    const url = await pictureUrl(MAX_MAP_SIZE + 1, 2);
    const errors: string[] = [];
    const map = new MicroDropletMap({ url, onError: (text) => errors.push(text) });
    await expect.poll(() => map.texelsPerTile !== 1 || errors.length > 0, { timeout: 30_000 }).toBe(true);
    expect(errors).toEqual([]);
    expect(map.texelsPerTile).toBe(MAX_MAP_SIZE);
    expect(map.texture.image).toBeInstanceOf(ImageBitmap);
    map.dispose();
    URL.revokeObjectURL(url);
  });

  it('maxSize lowers the cap; a map within it is kept at its size', async () => {
    const url = await pictureUrl(64, 64);
    const small = new MicroDropletMap({ url, maxSize: 16 });
    const kept = new MicroDropletMap({ url });
    await expect.poll(() => [small.texelsPerTile, kept.texelsPerTile], { timeout: 30_000 }).toEqual([16, 64]);
    small.dispose();
    kept.dispose();
    URL.revokeObjectURL(url);
  });

  it('the shipped map decodes to the texels an image element uploads (raw alpha, same rows)', async () => {
    const texture = await loadMicroDropletTexture(defaultMicroDropletUrl());
    const bitmap = texture.image as ImageBitmap;
    expect(texture.flipY).toBe(false);
    const image = new Image();
    image.src = defaultMicroDropletUrl();
    await image.decode();
    const fromBitmap = uploaded(bitmap, false);
    const fromImage = uploaded(image, true);
    expect(fromBitmap.length).toBe(fromImage.length);
    let differing = 0;
    for (let i = 0; i < fromImage.length; i++) if (fromBitmap[i] !== fromImage[i]) differing++;
    expect(differing).toBe(0);
    texture.dispose();
    expect(bitmap.width).toBe(0); // disposing the texture closed its bitmap
  });
});
