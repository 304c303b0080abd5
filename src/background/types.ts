import type { Texture, WebGLRenderer } from 'three';

/**
 * Anything that yields a background texture each frame: a video, an image, a canvas, a webcam,
 * or a three.js scene rendered into a target. The renderer refracts it through the drops.
 * The source owns its texture (and any render target) and frees them in dispose().
 */
export interface BackgroundSource {
  /** The texture to sample this frame (sRGB colour). */
  readonly texture: Texture;
  /** Width / height of the picture, for aspect-correct mapping (1 until known). */
  readonly aspect: number;
  /** True once the texture holds a picture. */
  readonly ready: boolean;
  /**
   * Advances the source by dt seconds (a procedural scene moves at `speed`, m/s) and refreshes the
   * texture. Must not allocate.
   */
  update(renderer: WebGLRenderer, dt: number, speed: number): void;
  dispose(): void;
}
