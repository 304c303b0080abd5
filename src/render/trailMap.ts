import {
  CustomBlending,
  GLSL3,
  HalfFloatType,
  LinearFilter,
  Mesh,
  MinEquation,
  NoBlending,
  OneFactor,
  RGBAFormat,
  ShaderMaterial,
  Vector2,
  Vector4,
  WebGLRenderTarget,
  type Texture,
  type WebGLRenderer,
} from 'three';
import { DROP_DATA_GLSL, type DropBuffer } from './dropBuffer';
import type { FullScreenTriangle } from './fullScreenTriangle';
import { GLASS_GLSL, type GlassUniforms } from './glassUniforms';
import type { WiperView } from './types';
import fullscreenVert from './fullscreen.vert?raw';
import restoreFrag from './trailRestore.frag?raw';
import dropVert from './trailDrop.vert?raw';
import dropFrag from './trailDrop.frag?raw';
import wiperFrag from './trailWiper.frag?raw';

export interface TrailMapOptions {
  /** Texels across the glass width (the height follows the glass aspect). Default 1024. */
  resolution?: number;
  /** Drops slower than this leave no trail, m/s. Default 0.005. */
  minSpeed?: number;
  /** Wiper blade half-width added to the swept sector, m. Default 0.008. */
  bladeHalfWidth?: number;
  /** Seconds between refill passes (rain refills slowly; the clearing runs every frame). Default 1/20. */
  refillInterval?: number;
}

/**
 * The Lotus-effect trail map (paper §4.2, fig. 10): the density of micro-droplets over the glass,
 * accumulated frame by frame in two ping-pong targets. Rain refills it toward 1 (read → write, swap;
 * every `refillInterval` s with the time accumulated since, as refilling is slow), and every frame
 * the moving drops' paths and the wiper's swept sector clear it in place (MIN blending needs no
 * ping-pong). Starts full.
 * Its resolution is fixed (it holds state), independent of the canvas size.
 */
export class TrailMap {
  /** HalfFloat RGBA over glass UV ((u/W)+½, v/H): R = micro-droplet density (1 covered, 0 cleared); G = B = R, A = 1. */
  private read: WebGLRenderTarget;
  private write: WebGLRenderTarget;
  private readonly quad: FullScreenTriangle;
  private readonly restoreMaterial: ShaderMaterial;
  private readonly dropMaterial: ShaderMaterial;
  private readonly wiperMaterial: ShaderMaterial;
  private readonly dropMesh: Mesh;
  private readonly uPrevious = { value: null as Texture | null };
  private readonly uRefill = { value: 0 };
  private readonly uDt = { value: 0 };
  private readonly uTexel = { value: new Vector2() };
  private readonly uWiper = { value: new Vector4() };
  private readonly uSweep = { value: new Vector2() };
  private needsReset = true;
  private readonly refillInterval: number;
  private refillTime = 0;

  constructor(quad: FullScreenTriangle, drops: DropBuffer, glass: GlassUniforms, options: TrailMapOptions = {}) {
    this.quad = quad;
    this.refillInterval = Math.max(0, options.refillInterval ?? 1 / 20);
    const width = Math.max(2, Math.round(options.resolution ?? 1024));
    const aspect = glass.uGlassSize.value.y / glass.uGlassSize.value.x;
    const height = Math.max(2, Math.round(width * aspect));
    this.read = this.createTarget(width, height);
    this.write = this.createTarget(width, height);

    this.restoreMaterial = new ShaderMaterial({
      name: 'TrailRestore',
      glslVersion: GLSL3,
      vertexShader: fullscreenVert,
      fragmentShader: restoreFrag,
      uniforms: { uPrevious: this.uPrevious, uRefill: this.uRefill },
      blending: NoBlending,
      depthTest: false,
      depthWrite: false,
    });
    const minBlend = {
      blending: CustomBlending,
      blendEquation: MinEquation,
      blendEquationAlpha: MinEquation,
      blendSrc: OneFactor,
      blendDst: OneFactor,
      depthTest: false,
      depthWrite: false,
    } as const;
    this.dropMaterial = new ShaderMaterial({
      name: 'TrailDrops',
      glslVersion: GLSL3,
      vertexShader: GLASS_GLSL + DROP_DATA_GLSL + dropVert,
      fragmentShader: dropFrag,
      uniforms: {
        ...drops.uniforms,
        uGlassShape: glass.uGlassShape,
        uGlassSize: glass.uGlassSize,
        uDt: this.uDt,
        uMinSpeed: { value: options.minSpeed ?? 0.005 },
        uTexel: this.uTexel,
      },
      ...minBlend,
    });
    this.wiperMaterial = new ShaderMaterial({
      name: 'TrailWiper',
      glslVersion: GLSL3,
      vertexShader: fullscreenVert,
      fragmentShader: wiperFrag,
      uniforms: {
        uGlassSize: glass.uGlassSize,
        uWiper: this.uWiper,
        uSweep: this.uSweep,
        uBladeHalfWidth: { value: options.bladeHalfWidth ?? 0.008 },
      },
      ...minBlend,
    });
    this.dropMesh = new Mesh(drops.geometry, this.dropMaterial);
    this.dropMesh.frustumCulled = false;
    this.dropMesh.matrixAutoUpdate = false;
  }

  private createTarget(width: number, height: number): WebGLRenderTarget {
    const target = new WebGLRenderTarget(width, height, {
      type: HalfFloatType,
      format: RGBAFormat,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
      depthBuffer: false,
      generateMipmaps: false,
    });
    target.texture.name = 'trailMap';
    return target;
  }

  /** The density after the last update (sample with glass UV). */
  get texture(): Texture {
    return this.read.texture;
  }

  /** The target holding the current density (for readRenderTargetPixels). */
  get target(): WebGLRenderTarget {
    return this.read;
  }

  get width(): number {
    return this.read.width;
  }

  get height(): number {
    return this.read.height;
  }

  /** Fills the glass with micro-droplets again (density 1) on the next update. */
  reset(): void {
    this.needsReset = true;
  }

  /**
   * One frame: refill by rain at `coverageRate` (1/s) × gain when a refill is due, then clear under
   * the drops that moved in the last `dt` seconds and under the wiper's swept sector. Changes the render target
   * clear colour and autoClear: the caller saves state.
   */
  update(renderer: WebGLRenderer, dt: number, coverageRate: number, gain: number, wiper: WiperView | null, glass: GlassUniforms): void {
    renderer.autoClear = false;
    if (this.needsReset) {
      renderer.setClearColor(0xffffff, 1);
      renderer.setRenderTarget(this.read);
      renderer.clear(true, false, false);
      this.needsReset = false;
    }
    const size = glass.uGlassSize.value;
    this.uTexel.value.set(size.x / this.read.width, size.y / this.read.height);
    const step = Math.max(0, dt);
    this.refillTime += step;
    if (this.refillTime >= this.refillInterval && coverageRate > 0) {
      this.uPrevious.value = this.read.texture;
      this.uRefill.value = 1 - Math.exp(-coverageRate * this.refillTime * gain);
      renderer.setRenderTarget(this.write);
      this.quad.render(renderer, this.restoreMaterial);
      const swap = this.read;
      this.read = this.write;
      this.write = swap;
      this.refillTime = 0;
    } else if (coverageRate <= 0) {
      this.refillTime = 0;
    }

    this.uDt.value = step;
    renderer.setRenderTarget(this.read);
    renderer.render(this.dropMesh, this.quad.camera);

    if (wiper && wiper.sweptTo >= wiper.sweptFrom) {
      this.uWiper.value.set(wiper.pivotU, wiper.pivotV, wiper.innerRadius, wiper.outerRadius);
      this.uSweep.value.set(wiper.sweptFrom, wiper.sweptTo);
      this.quad.render(renderer, this.wiperMaterial);
      wiper.consumeSweep();
    }
  }

  dispose(): void {
    this.read.dispose();
    this.write.dispose();
    this.restoreMaterial.dispose();
    this.dropMaterial.dispose();
    this.wiperMaterial.dispose();
  }
}
