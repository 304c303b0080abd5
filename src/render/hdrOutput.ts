import {
  GLSL3,
  HalfFloatType,
  NearestFilter,
  NoBlending,
  RGBAFormat,
  ShaderChunk,
  ShaderMaterial,
  Vector2,
  WebGLRenderTarget,
  type Texture,
  type WebGLRenderer,
} from 'three';
import { Bloom } from './bloom';
import type { FullScreenTriangle } from './fullScreenTriangle';
import type { ToneMapping, WindshieldSettings } from './settings';
import fullscreenVert from './fullscreen.vert?raw';
import outputFrag from './hdrOutput.frag?raw';

const TONE_MAPPING_CODES: Record<ToneMapping, number> = { none: 0, aces: 1, agx: 2 };

/**
 * The HDR path of the windshield renderer: the glass pass draws into `target` (half floats, linear
 * light, lights far above 1 kept), then resolve() blooms what is above the threshold and
 * tone-maps the sum to the 8-bit output. Owns the target, the bloom pyramid and the output
 * material; all are sized to the view by setSize() and freed (shrunk) by release() when the look
 * goes back to the 8-bit path.
 */
export class HdrOutput {
  /** HalfFloat RGBA at the view's size, with depth (the drops test theirs): RGB = the glass pass, linear. */
  readonly target: WebGLRenderTarget;
  private readonly bloom: Bloom;
  private readonly quad: FullScreenTriangle;
  private readonly material: ShaderMaterial;
  private readonly uniforms: {
    uGlass: { value: Texture };
    uBloom: { value: Texture };
    uViewSize: { value: Vector2 };
    uBloomWeight: { value: number };
    toneMappingExposure: { value: number };
  };
  private toneMapping = -1;
  private bloomOn = -1;

  constructor(quad: FullScreenTriangle) {
    this.quad = quad;
    this.target = new WebGLRenderTarget(1, 1, {
      type: HalfFloatType,
      format: RGBAFormat,
      minFilter: NearestFilter,
      magFilter: NearestFilter,
      depthBuffer: true,
      generateMipmaps: false,
    });
    this.target.texture.name = 'hdrGlass';
    this.bloom = new Bloom(quad);
    this.uniforms = {
      uGlass: { value: this.target.texture },
      uBloom: { value: this.bloom.texture },
      uViewSize: { value: new Vector2(1, 1) },
      uBloomWeight: { value: 0 },
      toneMappingExposure: { value: 1 },
    };
    this.material = new ShaderMaterial({
      name: 'HdrOutput',
      glslVersion: GLSL3,
      defines: { TONE_MAPPING: 0, BLOOM: 0 },
      vertexShader: fullscreenVert,
      // three's own curves (and its toneMappingExposure uniform); toneMapped: false keeps three
      // from pasting them in a second time
      fragmentShader: outputFrag.replace('out vec4 fragColor;', `out vec4 fragColor;\n${ShaderChunk.tonemapping_pars_fragment}`),
      uniforms: this.uniforms,
      blending: NoBlending,
      depthTest: false,
      depthWrite: false,
      toneMapped: false,
    });
  }

  /** Sizes the glass target and the bloom pyramid for a view of `width` × `height` pixels (a change only). */
  setSize(width: number, height: number): void {
    if (width !== this.target.width || height !== this.target.height) {
      this.target.setSize(width, height);
      this.uniforms.uViewSize.value.set(width, height);
    }
    this.bloom.setSize(width, height);
  }

  /**
   * Blooms and tone-maps `target` into `output` (null: the canvas) with the look `s`: exposure,
   * tone mapping, bloom strength, threshold and radius. Changes the render target: the caller
   * saves state.
   */
  resolve(renderer: WebGLRenderer, output: WebGLRenderTarget | null, s: Readonly<WindshieldSettings>): void {
    const u = this.uniforms;
    const bloomOn = s.bloomStrength > 0 ? 1 : 0;
    if (bloomOn) {
      const { width, height } = this.target;
      this.bloom.render(renderer, this.target.texture, width, height, s.bloomThreshold, s.bloomRadius * height);
      const weight = s.bloomStrength / this.bloom.levelCount;
      if (u.uBloomWeight.value !== weight) u.uBloomWeight.value = weight;
    }
    // (float uniforms are set only when they change: a number stored in `value` is boxed)
    const exposure = 2 ** s.exposure;
    if (u.toneMappingExposure.value !== exposure) u.toneMappingExposure.value = exposure;
    const toneMapping = TONE_MAPPING_CODES[s.toneMapping] ?? 0;
    if (toneMapping !== this.toneMapping || bloomOn !== this.bloomOn) {
      this.toneMapping = toneMapping;
      this.bloomOn = bloomOn;
      this.material.defines.TONE_MAPPING = toneMapping;
      this.material.defines.BLOOM = bloomOn;
      this.material.needsUpdate = true;
    }
    renderer.setRenderTarget(output);
    this.quad.render(renderer, this.material);
  }

  /** Frees the targets' memory while the look draws through the 8-bit path (setSize() sizes them again). */
  release(): void {
    if (this.target.width !== 1 || this.target.height !== 1) this.target.setSize(1, 1);
    this.bloom.release();
  }

  dispose(): void {
    this.target.dispose();
    this.bloom.dispose();
    this.material.dispose();
  }
}
