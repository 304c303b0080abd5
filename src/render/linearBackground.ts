import { GLSL3, HalfFloatType, LinearFilter, NoBlending, RGBAFormat, ShaderMaterial, UnsignedByteType, WebGLRenderTarget, type Texture, type WebGLRenderer } from 'three';
import type { FullScreenTriangle } from './fullScreenTriangle';
import fullscreenVert from './fullscreen.vert?raw';

const COPY_FRAG = /* glsl */ `
precision highp float;
uniform sampler2D uSource; // the picture (sRGB, decoded by the sampler; its mipmaps filter a reduction)
in vec2 vUv;
out vec4 fragColor;
void main() {
  fragColor = vec4(texture(uSource, vUv).rgb, 1.0);
}`;

/**
 * The background picture as dry glass reads it: decoded to linear once per picture update, into an
 * 8-bit UNORM copy of at most one texel per screen pixel. A filtered fetch of an sRGB texture
 * decodes all four texels it blends on every pixel, which software renderers (SwiftShader) pay
 * for dearly; the copy is decoded once per texel, and only when the picture changes (a still
 * image: once; a video: per video frame; a rendered scene: every frame). 8 bits rather than half
 * floats: SwiftShader filters 8-bit UNORM texels in fixed point, about half the cost of a
 * half-float fetch (of the 1280×720 glass pass, ~5 ms); linear 8 bits lose a little precision in
 * the darkest tones (≤ 3/255 after the sRGB encode, ~0.2/255 on average) but filter exactly,
 * unlike a square-root encoding, which darkens hard edges. A picture with light above 1 (an HDR
 * source, drawn through the renderer's HDR path) is copied into half floats instead (setHdr()).
 */
export class LinearBackground {
  /** RGBA8 (UNORM; half floats after setHdr(true)) in picture UV: RGB = the picture, linear, A = 1. */
  readonly target: WebGLRenderTarget;
  private readonly quad: FullScreenTriangle;
  private readonly material: ShaderMaterial;
  private readonly uSource = { value: null as Texture | null };
  private source: Texture | null = null;
  private sourceVersion = -1;

  constructor(quad: FullScreenTriangle) {
    this.quad = quad;
    this.target = new WebGLRenderTarget(1, 1, {
      type: UnsignedByteType,
      format: RGBAFormat,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
      depthBuffer: false,
      generateMipmaps: false,
    });
    this.target.texture.name = 'linearBackground';
    this.material = new ShaderMaterial({
      name: 'LinearBackground',
      glslVersion: GLSL3,
      vertexShader: fullscreenVert,
      fragmentShader: COPY_FRAG,
      uniforms: { uSource: this.uSource },
      blending: NoBlending,
      depthTest: false,
      depthWrite: false,
    });
  }

  get texture(): Texture {
    return this.target.texture;
  }

  /**
   * Copies `source` (width × height texels) when it changed, at `scale` ≤ 1 of its size (so that a
   * texel is no smaller than a screen pixel). Changes the render target: the caller saves state.
   */
  update(renderer: WebGLRenderer, source: Texture, width: number, height: number, scale: number): void {
    const w = Math.max(1, Math.round(width * Math.min(1, scale)));
    const h = Math.max(1, Math.round(height * Math.min(1, scale)));
    const resized = w !== this.target.width || h !== this.target.height;
    // a render target's texture says nothing when redrawn: copy it every frame
    const changed = source !== this.source || source.version !== this.sourceVersion || source.isRenderTargetTexture;
    if (!resized && !changed) return;
    if (resized) this.target.setSize(w, h);
    this.source = source;
    this.sourceVersion = source.version;
    this.uSource.value = source;
    renderer.setRenderTarget(this.target);
    this.quad.render(renderer, this.material);
  }

  /**
   * Half floats (on: the picture holds light above 1, which 8 bits would clip) or 8 bits (off, the
   * default); a change reallocates the copy on the next update() and copies again.
   */
  setHdr(on: boolean): void {
    const type = on ? HalfFloatType : UnsignedByteType;
    if (this.target.texture.type === type) return;
    this.target.texture.type = type;
    this.target.dispose(); // three allocates it again, with the new type, when next drawn into
    this.invalidate();
  }

  /** Copies again on the next update() (the picture changed without its texture saying so). */
  invalidate(): void {
    this.sourceVersion = -1;
  }

  dispose(): void {
    this.target.dispose();
    this.material.dispose();
    this.source = null;
    this.uSource.value = null;
  }
}
