import {
  GLSL3,
  HalfFloatType,
  LinearFilter,
  NoBlending,
  RGBAFormat,
  ShaderMaterial,
  Vector2,
  WebGLRenderTarget,
  type Texture,
  type WebGLRenderer,
} from 'three';
import type { FullScreenTriangle } from './fullScreenTriangle';
import fullscreenVert from './fullscreen.vert?raw';
import downsampleFrag from './downsample.frag?raw';

/**
 * A heavily blurred copy of the background, what a pixel of unresolved micro-droplets sees: each
 * of the many tiny lenses under it refracts a different direction (up to ~25°), so together they
 * average the scene around the view direction. Two box-filtered reductions, 128 and 32 texels wide.
 */
export class BackgroundBlur {
  /** HalfFloat RGBA in background UV: RGB = background (linear) averaged over ~1/128 of its width, A = 1. */
  readonly fine: WebGLRenderTarget;
  /** HalfFloat RGBA in background UV: RGB = background averaged over ~1/32 of its width, A = 1. */
  readonly coarse: WebGLRenderTarget;
  private readonly quad: FullScreenTriangle;
  private readonly material: ShaderMaterial;
  private readonly uSource = { value: null as Texture | null };
  private readonly uTargetTexel = { value: new Vector2() };
  private aspect = 0;

  constructor(quad: FullScreenTriangle) {
    this.quad = quad;
    const options = { type: HalfFloatType, format: RGBAFormat, minFilter: LinearFilter, magFilter: LinearFilter, depthBuffer: false, generateMipmaps: false };
    this.fine = new WebGLRenderTarget(128, 72, options);
    this.coarse = new WebGLRenderTarget(32, 18, options);
    this.fine.texture.name = 'backgroundBlurFine';
    this.coarse.texture.name = 'backgroundBlurCoarse';
    this.material = new ShaderMaterial({
      name: 'BackgroundDownsample',
      glslVersion: GLSL3,
      vertexShader: fullscreenVert,
      fragmentShader: downsampleFrag,
      uniforms: { uSource: this.uSource, uTargetTexel: this.uTargetTexel },
      blending: NoBlending,
      depthTest: false,
      depthWrite: false,
    });
  }

  /** Reduces `source` (picture aspect `aspect`). Changes the render target: the caller saves state. */
  update(renderer: WebGLRenderer, source: Texture, aspect: number): void {
    if (Math.abs(aspect - this.aspect) > 1e-3) {
      // keep the texels square in the picture
      this.aspect = aspect;
      this.fine.setSize(128, Math.max(2, Math.round(128 / Math.max(aspect, 0.05))));
      this.coarse.setSize(32, Math.max(2, Math.round(32 / Math.max(aspect, 0.05))));
    }
    this.pass(renderer, source, this.fine);
    this.pass(renderer, this.fine.texture, this.coarse);
  }

  private pass(renderer: WebGLRenderer, source: Texture, target: WebGLRenderTarget): void {
    this.uSource.value = source;
    this.uTargetTexel.value.set(1 / target.width, 1 / target.height);
    renderer.setRenderTarget(target);
    this.quad.render(renderer, this.material);
  }

  dispose(): void {
    this.fine.dispose();
    this.coarse.dispose();
    this.material.dispose();
  }
}
