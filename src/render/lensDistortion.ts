import { DataTexture, FloatType, GLSL3, NearestFilter, NoBlending, RGFormat, ShaderMaterial, type Texture, type WebGLRenderer } from 'three';
import type { DistortionMap } from './camera';
import { FullScreenTriangle } from './fullScreenTriangle';
import fullscreenVert from './fullscreen.vert?raw';
import lensDistortionFrag from './lensDistortion.frag?raw';

/**
 * Draws a pinhole render through a camera's lens distortion: a full-screen pass that samples the
 * render (bilinear) where the distortion map says, into the caller's target (the map's size).
 * The map is uploaded once, as texture coordinates in GL's row order.
 */
export class LensDistortion {
  private readonly quad = new FullScreenTriangle();
  private readonly map: DataTexture;
  private readonly material: ShaderMaterial;

  constructor(distortion: DistortionMap) {
    const { width, height, renderWidth, renderHeight, source } = distortion;
    const uv = new Float32Array(2 * width * height);
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const from = 2 * (y * width + x);
        const to = 2 * ((height - 1 - y) * width + x);
        const sx = source[from];
        const sy = source[from + 1];
        const inside = sx >= 0 && sy >= 0 && sx <= renderWidth && sy <= renderHeight;
        uv[to] = inside ? sx / renderWidth : -1;
        uv[to + 1] = inside ? 1 - sy / renderHeight : -1;
      }
    }
    this.map = new DataTexture(uv, width, height, RGFormat, FloatType);
    this.map.minFilter = this.map.magFilter = NearestFilter;
    this.map.needsUpdate = true;
    this.material = new ShaderMaterial({
      name: 'LensDistortion',
      glslVersion: GLSL3,
      vertexShader: fullscreenVert,
      fragmentShader: lensDistortionFrag,
      uniforms: { uSource: { value: null as Texture | null }, uMap: { value: this.map } },
      blending: NoBlending,
      depthTest: false,
      depthWrite: false,
    });
  }

  /** Draws `source` (the pinhole render, linear filtering) distorted into the renderer's current target. */
  render(renderer: WebGLRenderer, source: Texture): void {
    this.material.uniforms.uSource.value = source;
    this.quad.render(renderer, this.material);
  }

  dispose(): void {
    this.map.dispose();
    this.material.dispose();
    this.quad.dispose();
  }
}
