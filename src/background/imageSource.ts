import { CanvasTexture, SRGBColorSpace, Texture, type WebGLRenderer } from 'three';
import { diagnoseUrl, displayName, LoadStatus, type ErrorHandler, type LoadableSource } from './loadStatus';
import type { BackgroundSource } from '../render/types';
import { validTimeout } from './videoSource';

/** Options of {@link ImageSource}. */
export interface ImageSourceOptions {
  /** Called once, with a short human-readable message, when the image fails to load. */
  onError?: ErrorHandler;
  /** How long to wait for the image, ms. Default 15 000. */
  timeout?: number;
  /**
   * Largest width or height uploaded, px: a bigger picture is scaled down first (off the main
   * thread where the browser can: createImageBitmap with a resize), since the glass shows it at
   * most at the canvas's resolution. Default MAX_PICTURE_SIZE.
   */
  maxSize?: number;
}

/**
 * Largest side of a picture as uploaded, px: a 4K canvas at the fitted view's 1.5× zoom still
 * shows at most about this many of a cover-fitted picture's pixels, and every WebGL2 device takes
 * textures this large.
 */
export const MAX_PICTURE_SIZE = 4096;

/**
 * A still picture as the background: a URL (crossOrigin 'anonymous'), a File/Blob (through an
 * object URL, revoked once decoded or on dispose), an HTMLImageElement or an ImageBitmap (both
 * borrowed: never modified or closed). The texture is mipmapped, since drops minify it.
 */
export class ImageSource implements LoadableSource {
  readonly texture = new Texture();

  private readonly status: LoadStatus;
  private readonly name: string;
  private image: HTMLImageElement | null = null;
  private ownedBitmap: ImageBitmap | null = null;
  private objectUrl: string | null = null;
  private timer: ReturnType<typeof setTimeout> | undefined;
  private width = 0;
  private height = 0;
  private disposed = false;
  private readonly maxSize: number;

  constructor(input: string | Blob | HTMLImageElement | ImageBitmap, options: ImageSourceOptions = {}) {
    this.status = new LoadStatus(options.onError);
    const maxSize = options.maxSize;
    this.maxSize = typeof maxSize === 'number' && maxSize >= 1 && maxSize <= MAX_PICTURE_SIZE ? Math.floor(maxSize) : MAX_PICTURE_SIZE;
    this.texture.colorSpace = SRGBColorSpace;
    const timeoutMs = validTimeout(options.timeout, 15_000);
    this.timer = setTimeout(() => {
      if (!this.status.ready) this.fail(`Image ${this.name} did not load within ${Math.round(timeoutMs / 1000)} s.`);
    }, timeoutMs);

    if (isImageBitmap(input)) {
      this.name = 'the picture';
      void this.adoptBitmap(input);
      return;
    }
    if (input instanceof HTMLImageElement) {
      this.name = displayName(input.currentSrc || input.src || 'the picture');
      this.adoptElement(input, null);
      return;
    }
    if (typeof input !== 'string' && !(input instanceof Blob)) {
      // plain JavaScript can pass anything
      this.name = 'the picture';
      queueMicrotask(() => this.fail('The picture given is neither an address, a file, an image element nor an ImageBitmap.'));
      return;
    }
    this.name = displayName(input);
    if (typeof createImageBitmap === 'function' && typeof fetch === 'function') void this.decodeOffThread(input);
    else this.loadElement(input);
  }

  /** An address or a file through an image element: decoded, and scaled if need be, on the main thread. */
  private loadElement(input: string | Blob): void {
    const image = new Image();
    image.decoding = 'async';
    let url: string;
    if (typeof input === 'string') {
      url = input;
      if (!url.startsWith('data:') && !url.startsWith('blob:')) image.crossOrigin = 'anonymous';
    } else {
      this.objectUrl = URL.createObjectURL(input);
      url = this.objectUrl;
    }
    this.adoptElement(image, typeof input === 'string' ? url : null);
    image.src = url;
  }

  /**
   * An address or a file fetched and decoded by createImageBitmap, off the main thread, then scaled
   * down where it exceeds maxSize: a 16384² picture no longer blocks the page for seconds. What
   * createImageBitmap cannot decode (SVG, in Chromium) goes through an image element instead, which
   * also names the failure when nothing can decode it.
   */
  private async decodeOffThread(input: string | Blob): Promise<void> {
    let blob: Blob;
    if (typeof input === 'string') {
      try {
        // as an image element with crossOrigin 'anonymous' would ask
        const response = await fetch(input, { mode: 'cors', credentials: 'same-origin' });
        if (!response.ok) throw new Error(`HTTP ${response.status}`);
        blob = await response.blob();
      } catch {
        if (!this.disposed) this.fail(await diagnoseUrl(input, 'image'));
        return;
      }
    } else {
      blob = input;
    }
    if (this.disposed) return;
    let bitmap: ImageBitmap;
    try {
      bitmap = await createImageBitmap(blob, { imageOrientation: 'flipY', premultiplyAlpha: 'none' });
    } catch {
      if (!this.disposed) this.loadElement(input);
      return;
    }
    if (this.disposed || this.status.failed) {
      bitmap.close();
      return;
    }
    if (bitmap.width === 0 || bitmap.height === 0) {
      bitmap.close();
      this.fail(`Image ${this.name} is empty or could not be decoded.`);
      return;
    }
    if (Math.max(bitmap.width, bitmap.height) > this.maxSize) {
      // already flipped: the scaled copy keeps these rows
      await this.adoptScaled(bitmap, bitmap.width, bitmap.height, false);
      bitmap.close();
      return;
    }
    this.ownedBitmap = bitmap;
    this.texture.flipY = false;
    this.show(bitmap, bitmap.width, bitmap.height);
  }

  get loaded(): Promise<void> {
    return this.status.loaded;
  }

  get error(): string | null {
    return this.status.error;
  }

  get ready(): boolean {
    return this.status.ready;
  }

  get aspect(): number {
    return this.width > 0 && this.height > 0 ? this.width / this.height : 1;
  }

  /** Nothing to do per frame: the picture was uploaded once. */
  update(_renderer: WebGLRenderer, _dt: number, _speed: number): void {}

  /** Frees the texture, the object URL and the flipped copy of a bitmap, if any. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    clearTimeout(this.timer);
    this.texture.dispose();
    this.revokeUrl();
    this.ownedBitmap?.close();
    this.ownedBitmap = null;
    this.image = null;
  }

  /** `url` is set when a failure should be diagnosed over the network. */
  private adoptElement(image: HTMLImageElement, url: string | null): void {
    this.image = image;
    const loaded = (): void => {
      if (this.disposed) return;
      if (image.naturalWidth === 0) {
        this.fail(`Image ${this.name} is empty or could not be decoded.`);
        return;
      }
      this.revokeUrl();
      if (Math.max(image.naturalWidth, image.naturalHeight) > this.maxSize) void this.adoptScaled(image, image.naturalWidth, image.naturalHeight);
      else this.show(image, image.naturalWidth, image.naturalHeight);
    };
    const failed = (): void => {
      if (this.disposed) return;
      this.revokeUrl();
      if (url === null) this.fail(`Image ${this.name} is not in a format this browser can decode.`);
      else void diagnoseUrl(url, 'image').then((message) => this.fail(message));
    };
    if (image.complete && image.src !== '') {
      // a borrowed element that has already finished (or failed) loading
      queueMicrotask(image.naturalWidth > 0 ? loaded : failed);
      return;
    }
    image.addEventListener('load', loaded, { once: true });
    image.addEventListener('error', failed, { once: true });
  }

  /** WebGL ignores flipY for bitmaps, so upload a flipped copy to match the other sources. */
  private async adoptBitmap(bitmap: ImageBitmap): Promise<void> {
    if (bitmap.width === 0 || bitmap.height === 0) {
      this.fail('The picture is empty (it may have been closed).');
      return;
    }
    if (Math.max(bitmap.width, bitmap.height) > this.maxSize) return this.adoptScaled(bitmap, bitmap.width, bitmap.height);
    try {
      const flipped = await createImageBitmap(bitmap, { imageOrientation: 'flipY' });
      if (this.disposed) {
        flipped.close();
        return;
      }
      this.ownedBitmap = flipped;
      this.texture.flipY = false;
      this.show(flipped, flipped.width, flipped.height);
    } catch {
      this.fail('The picture could not be copied (it may have been closed).');
    }
  }

  /**
   * A picture larger than maxSize, scaled down to fit it (and flipped, as WebGL ignores flipY for
   * bitmaps) before upload: decoding and scaling run off the main thread where the browser can;
   * where createImageBitmap cannot resize, a canvas does it.
   */
  private async adoptScaled(picture: HTMLImageElement | ImageBitmap, width: number, height: number, flip = true): Promise<void> {
    const scale = this.maxSize / Math.max(width, height);
    const w = Math.max(1, Math.round(width * scale));
    const h = Math.max(1, Math.round(height * scale));
    let scaled: ImageBitmap | null = null;
    try {
      scaled = await createImageBitmap(picture, { resizeWidth: w, resizeHeight: h, resizeQuality: 'high', imageOrientation: flip ? 'flipY' : 'from-image' });
      if (scaled.width !== w || scaled.height !== h) {
        scaled.close();
        scaled = null;
      }
    } catch {
      scaled = null;
    }
    if (scaled === null) {
      try {
        const canvas = new OffscreenCanvas(w, h);
        const context = canvas.getContext('2d')!;
        if (flip) {
          context.translate(0, h);
          context.scale(1, -1);
        }
        context.drawImage(picture, 0, 0, w, h);
        scaled = canvas.transferToImageBitmap();
      } catch {
        this.fail(`Image ${this.name} (${width} × ${height} px) is too large to scale down to ${this.maxSize} px here.`);
        return;
      }
    }
    if (this.disposed) {
      scaled.close();
      return;
    }
    this.ownedBitmap = scaled;
    this.texture.flipY = false;
    this.show(scaled, scaled.width, scaled.height);
  }

  private show(image: HTMLImageElement | ImageBitmap, width: number, height: number): void {
    if (this.disposed || this.status.failed) return;
    clearTimeout(this.timer);
    this.width = width;
    this.height = height;
    this.texture.image = image;
    this.texture.needsUpdate = true;
    this.status.succeed();
  }

  private fail(message: string): void {
    if (this.disposed) return;
    clearTimeout(this.timer);
    this.status.fail(message);
  }

  private revokeUrl(): void {
    if (this.objectUrl !== null) URL.revokeObjectURL(this.objectUrl);
    this.objectUrl = null;
  }
}

function isImageBitmap(input: unknown): input is ImageBitmap {
  return typeof ImageBitmap !== 'undefined' && input instanceof ImageBitmap;
}

/** Options of {@link CanvasSource}. */
export interface CanvasSourceOptions {
  /**
   * Re-upload the canvas on every update() (an animated canvas). Default true; with false, call
   * {@link CanvasSource.refresh} after drawing.
   */
  live?: boolean;
}

/**
 * A canvas you draw into (2D, WebGL or offscreen) as the background. It is re-uploaded each
 * update(); a change of canvas size reallocates the texture.
 */
export class CanvasSource implements BackgroundSource {
  readonly canvas: HTMLCanvasElement | OffscreenCanvas;
  readonly texture: CanvasTexture<HTMLCanvasElement | OffscreenCanvas>;

  private readonly live: boolean;
  private width: number;
  private height: number;

  constructor(canvas: HTMLCanvasElement | OffscreenCanvas, options: CanvasSourceOptions = {}) {
    this.canvas = canvas;
    this.live = options.live ?? true;
    this.texture = new CanvasTexture(canvas);
    this.texture.colorSpace = SRGBColorSpace;
    this.width = canvas.width;
    this.height = canvas.height;
  }

  get ready(): boolean {
    return this.canvas.width > 0 && this.canvas.height > 0;
  }

  get aspect(): number {
    return this.ready ? this.canvas.width / this.canvas.height : 1;
  }

  /** Marks the canvas as changed, to be uploaded when next used. */
  refresh(): void {
    if (this.canvas.width !== this.width || this.canvas.height !== this.height) {
      // immutable texture storage cannot change size: free it and let three.js allocate anew
      this.width = this.canvas.width;
      this.height = this.canvas.height;
      this.texture.dispose();
    }
    this.texture.needsUpdate = true;
  }

  update(_renderer: WebGLRenderer, _dt: number, _speed: number): void {
    if (this.live && this.ready) this.refresh();
  }

  /** Frees the texture (the canvas is yours). */
  dispose(): void {
    this.texture.dispose();
  }
}
