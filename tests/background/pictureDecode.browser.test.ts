// Pictures given as an address or a file are fetched and decoded by createImageBitmap, off the main
// thread (issue 27, item 7): a huge picture no longer blocks the page while it is decoded and scaled.
// The bitmap must hold the rows an image element's upload (flipY) gives, scaled or not.
import { describe, expect, it } from 'vitest';
import { ImageSource, MAX_PICTURE_SIZE } from '../../src/background/imageSource';

/** A `width` × `height` PNG, red above and blue below. */
async function twoTone(width: number, height: number): Promise<Blob> {
  const canvas = new OffscreenCanvas(width, height);
  const context = canvas.getContext('2d')!;
  context.fillStyle = 'rgb(255, 0, 0)';
  context.fillRect(0, 0, width, height / 2);
  context.fillStyle = 'rgb(0, 0, 255)';
  context.fillRect(0, height / 2, width, height / 2);
  return canvas.convertToBlob({ type: 'image/png' });
}

/** The first and last texel rows' red channel WebGL2 holds after uploading `source`. */
function firstAndLastRed(source: TexImageSource, flipY: boolean): [number, number] {
  const canvas = new OffscreenCanvas(1, 1);
  const gl = canvas.getContext('webgl2')!;
  const { width, height } = source as { width: number; height: number };
  gl.bindTexture(gl.TEXTURE_2D, gl.createTexture());
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, flipY);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, source);
  gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer());
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, gl.getParameter(gl.TEXTURE_BINDING_2D), 0);
  const pixel = new Uint8Array(4);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  const first = pixel[0];
  gl.readPixels(0, height - 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  void width;
  return [first, pixel[0]];
}

describe('pictures decoded off the main thread', () => {
  it('a file that fits becomes a bitmap with the rows an image element upload gives', async () => {
    const blob = await twoTone(8, 8);
    const source = new ImageSource(blob);
    await source.loaded;
    expect(source.texture.image).toBeInstanceOf(ImageBitmap);
    expect(source.texture.flipY).toBe(false);
    const image = new Image();
    const url = URL.createObjectURL(blob);
    image.src = url;
    await image.decode();
    // an element uploaded with flipY puts the picture's bottom (blue) in texel row 0
    expect(firstAndLastRed(image, true)).toEqual([0, 255]);
    expect(firstAndLastRed(source.texture.image as ImageBitmap, false)).toEqual([0, 255]);
    URL.revokeObjectURL(url);
    source.dispose();
  });

  it('an address wider than the cap is scaled down to it, keeping its rows and shape', async () => {
    const url = URL.createObjectURL(await twoTone(MAX_PICTURE_SIZE * 2, 8));
    const source = new ImageSource(url);
    await source.loaded;
    const bitmap = source.texture.image as ImageBitmap;
    expect(bitmap).toBeInstanceOf(ImageBitmap);
    expect([bitmap.width, bitmap.height]).toEqual([MAX_PICTURE_SIZE, 4]);
    expect(source.aspect).toBe(MAX_PICTURE_SIZE / 4);
    expect(firstAndLastRed(bitmap, false)).toEqual([0, 255]);
    source.dispose();
    expect(bitmap.width).toBe(0); // disposing the source closed its bitmap
    URL.revokeObjectURL(url);
  });

  it('bytes no browser decodes are named as such', async () => {
    const source = new ImageSource(new Blob([new Uint8Array([1, 2, 3, 4])], { type: 'image/png' }));
    await expect(source.loaded).rejects.toThrow(/not in a format this browser can decode/);
    source.dispose();
  });

  it('an address that answers with a web page is named as such, not as an undecodable picture', async () => {
    // the dev server answers a missing file with its index page
    const source = new ImageSource(new URL('/no-such-picture.png', location.href).href);
    await expect(source.loaded).rejects.toThrow(/"no-such-picture.png" could not be loaded: the address returned a web page, not an image/);
    source.dispose();
  });
});
