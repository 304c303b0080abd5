import {
  ClampToEdgeWrapping,
  CustomBlending,
  GLSL3,
  HalfFloatType,
  LinearFilter,
  NoBlending,
  OneFactor,
  RGBAFormat,
  ShaderMaterial,
  Vector2,
  WebGLRenderTarget,
  type Texture,
  type WebGLRenderer,
} from 'three';
import type { FullScreenTriangle } from './fullScreenTriangle';
import fullscreenVert from './fullscreen.vert?raw';
import downsampleFrag from './bloomDownsample.frag?raw';
import upsampleFrag from './bloomUpsample.frag?raw';

/** Halvings of the pyramid at most: level k's texel spans 2^(k+1) pixels (8: 512 px). */
export const BLOOM_MAX_LEVELS = 8;

/** Pyramid levels for a bloom reaching `radiusPixels`: as many halvings as it takes, at least 1. */
export function bloomLevels(radiusPixels: number): number {
  if (!(radiusPixels > 2)) return 1;
  return Math.min(BLOOM_MAX_LEVELS, Math.max(1, Math.round(Math.log2(radiusPixels))));
}

/**
 * The glow of lights above a threshold, as a blur pyramid fitted to this renderer's passes (the
 * structure of three's UnrealBloomPass and of Call of Duty's bloom, Jimenez 2014): the glass pass
 * is halved level by level keeping only what is above the threshold (dual-filter taps, 5 fetches a
 * texel), then doubled back up, each level added onto the next finer, so the finest level (half
 * the view's size) holds the sum of every level's blur. The levels are sized to the view by
 * setSize() (a change of size only), never per frame.
 */
export class Bloom {
  /** HalfFloat RGBA, level k at 1/2^(k+1) of the view: RGB = the light above the threshold, blurred (level 0: all levels summed, after render()). */
  private readonly levels: WebGLRenderTarget[] = [];
  private readonly quad: FullScreenTriangle;
  private readonly prefilter: ShaderMaterial;
  private readonly downsample: ShaderMaterial;
  private readonly upsample: ShaderMaterial;
  private readonly uSource = { value: null as Texture | null };
  private readonly uSourceTexel = { value: new Vector2() };
  private readonly uThreshold = { value: new Vector2(1, 0.5) };
  private width = 0;
  private height = 0;
  /** Levels used by the last render(). */
  private used = 0;

  constructor(quad: FullScreenTriangle) {
    this.quad = quad;
    for (let k = 0; k < BLOOM_MAX_LEVELS; k++) {
      const target = new WebGLRenderTarget(1, 1, {
        type: HalfFloatType,
        format: RGBAFormat,
        minFilter: LinearFilter,
        magFilter: LinearFilter,
        wrapS: ClampToEdgeWrapping,
        wrapT: ClampToEdgeWrapping,
        depthBuffer: false,
        generateMipmaps: false,
      });
      target.texture.name = `bloom${k}`;
      this.levels.push(target);
    }
    const material = (name: string, fragmentShader: string, prefilter: number, additive: boolean): ShaderMaterial =>
      new ShaderMaterial({
        name,
        glslVersion: GLSL3,
        defines: { PREFILTER: prefilter },
        vertexShader: fullscreenVert,
        fragmentShader,
        uniforms: { uSource: this.uSource, uSourceTexel: this.uSourceTexel, uThreshold: this.uThreshold },
        blending: additive ? CustomBlending : NoBlending,
        blendSrc: OneFactor,
        blendDst: OneFactor,
        depthTest: false,
        depthWrite: false,
        toneMapped: false,
      });
    this.prefilter = material('BloomPrefilter', downsampleFrag, 1, false);
    this.downsample = material('BloomDownsample', downsampleFrag, 0, false);
    this.upsample = material('BloomUpsample', upsampleFrag, 0, true);
  }

  /** The bloom of the last render(): the finest level, half the view's size (linear, half floats). */
  get texture(): Texture {
    return this.levels[0].texture;
  }

  /** Levels summed into `texture` by the last render() (the composite divides by it). */
  get levelCount(): number {
    return this.used;
  }

  /** Sizes the pyramid for a view of `width` × `height` pixels (only a change reallocates). */
  setSize(width: number, height: number): void {
    if (width === this.width && height === this.height) return;
    this.width = width;
    this.height = height;
    for (let k = 0; k < BLOOM_MAX_LEVELS; k++) {
      this.levels[k].setSize(Math.max(1, width >> (k + 1)), Math.max(1, height >> (k + 1)));
    }
  }

  /**
   * Blooms `source` (the glass pass, linear) above `threshold` over `radiusPixels`. Changes the
   * render target: the caller saves state.
   */
  render(renderer: WebGLRenderer, source: Texture, sourceWidth: number, sourceHeight: number, threshold: number, radiusPixels: number): void {
    const count = bloomLevels(radiusPixels);
    this.used = count;
    this.uThreshold.value.set(threshold, Math.max(0.5 * threshold, 1e-3));
    this.pass(renderer, this.prefilter, source, 1 / sourceWidth, 1 / sourceHeight, this.levels[0]);
    for (let k = 1; k < count; k++) {
      const from = this.levels[k - 1];
      this.pass(renderer, this.downsample, from.texture, 1 / from.width, 1 / from.height, this.levels[k]);
    }
    for (let k = count - 1; k > 0; k--) {
      const from = this.levels[k];
      this.pass(renderer, this.upsample, from.texture, 1 / from.width, 1 / from.height, this.levels[k - 1]);
    }
  }

  private pass(renderer: WebGLRenderer, material: ShaderMaterial, source: Texture, texelX: number, texelY: number, target: WebGLRenderTarget): void {
    this.uSource.value = source;
    this.uSourceTexel.value.set(texelX, texelY);
    renderer.setRenderTarget(target);
    this.quad.render(renderer, material);
  }

  /** Frees the levels' memory (they are sized again by the next setSize()). */
  release(): void {
    this.setSize(1, 1);
  }

  dispose(): void {
    for (const level of this.levels) level.dispose();
    this.prefilter.dispose();
    this.downsample.dispose();
    this.upsample.dispose();
    this.uSource.value = null;
  }
}
