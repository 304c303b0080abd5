import {
  AddEquation,
  Color,
  CustomBlending,
  DataTexture,
  GLSL3,
  HalfFloatType,
  LinearFilter,
  Mesh,
  MinEquation,
  NoBlending,
  OneFactor,
  OneMinusSrcAlphaFactor,
  RGBAFormat,
  ShaderMaterial,
  Vector2,
  Vector4,
  WebGLRenderTarget,
  type Texture,
  type WebGLRenderer,
  UnsignedByteType,
} from 'three';
import type { DropPool } from '../sim/state/pool';
import type { DropBuffer } from './dropBuffer';
import { ImpactSplats, type SplatSource } from './impactSplats';
import type { FullScreenTriangle } from './fullScreenTriangle';
import type { GlassUniforms } from './glassUniforms';
import { resolveIncludes } from './shaderIncludes';
import type { WiperView } from './types';
import fullscreenVert from './fullscreen.vert?raw';
import restoreFrag from './trailRestore.frag?raw';
import dropVert from './trailDrop.vert?raw';
import dropFrag from './trailDrop.frag?raw';
import wiperFrag from './trailWiper.frag?raw';
import splatVert from './trailSplat.vert?raw';
import splatFrag from './trailSplat.frag?raw';
import softFrag from './trailSoft.frag?raw';

/** Rain that refills the map where it lands: the simulation's logs, and the shares of the glass covered per second, 1/s. */
export interface RainRefill {
  readonly logs: SplatSource;
  /** By the mist-sized rain impacts, which the logs list (sim.mist.coverageRate less the spray). */
  readonly loggedCoverageRate: number;
  /** By what no log lists (the traffic's spray): refilled evenly. */
  readonly unloggedCoverageRate: number;
}

/** The micro-droplet map as the trail map reads it (MicroDropletMap satisfies it). */
export interface TrailMistSource {
  /** RGBA, tiled over the glass: A = coverage (mipmapped: its last level is the mean). */
  readonly texture: Texture;
}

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
  /**
   * Two attachments over glass UV ((u/W)+½, v/H), every pass writing both: HalfFloat RGBA (the
   * state) and its RGBA8 copy (what the soft pass reads). R = G = B = micro-droplet density (1
   * covered, 0 cleared), A = 1; clearing writes (d, d, d, 1) with MIN.
   */
  private read: WebGLRenderTarget;
  private write: WebGLRenderTarget;
  private readonly quad: FullScreenTriangle;
  private readonly restoreMaterial: ShaderMaterial;
  private readonly dropMaterial: ShaderMaterial;
  private readonly wiperMaterial: ShaderMaterial;
  private readonly splatMaterial: ShaderMaterial;
  /** Half resolution, RGBA8: what the glass shows (trailSoft.frag), redrawn every update(). */
  private readonly soft: WebGLRenderTarget;
  private readonly softMaterial: ShaderMaterial;
  /** The soft pass's static noise (its NOISE_PASS), drawn on the first update. */
  private readonly noise: WebGLRenderTarget;
  private readonly noiseMaterial: ShaderMaterial;
  private noiseDrawn = false;
  /** The map changed since the soft copy was drawn. */
  private softStale = true;
  private readonly uSoftTexel = { value: new Vector2() };
  private readonly dropMesh: Mesh;
  private readonly splats = new ImpactSplats();
  private readonly splatMesh: Mesh;
  private readonly uSplatGain = { value: 1 };
  private readonly uPrevious = { value: null as Texture | null };
  private readonly uRefill = { value: 0 };
  private readonly uKeep = { value: 1 };
  private readonly uMistMap = { value: null as Texture | null };
  private readonly dryMist: DataTexture;
  private mistTexture: Texture | null = null;
  private mistVersion = -1;
  private readonly uDt = { value: 0 };
  private readonly clearColor = new Color();
  private readonly uTexel = { value: new Vector2() };
  private readonly uWiper = { value: new Vector4() };
  private readonly uSweep = { value: new Vector2() };
  private needsReset = true;
  /** Density the next reset fills with. */
  private resetDensity = 1;
  /** Sum and count of the sampled clearing rates, 1/s (see sampleSweep()). */
  private sweepSum = 0;
  private sweepSamples = 0;
  private readonly refillInterval: number;
  private refillTime = 0;

  private readonly drops: DropBuffer;
  /** Drops slower than this leave no trail, m/s. */
  private readonly minSpeed: number;
  /** The wiper blade's half-width added to its swept sector, m. */
  readonly bladeHalfWidth: number;

  constructor(quad: FullScreenTriangle, drops: DropBuffer, glass: GlassUniforms, options: TrailMapOptions = {}) {
    this.drops = drops;
    this.minSpeed = options.minSpeed ?? 0.005;
    this.bladeHalfWidth = options.bladeHalfWidth ?? 0.008;
    this.quad = quad;
    this.refillInterval = Math.max(0, options.refillInterval ?? 1 / 20);
    const width = Math.max(2, Math.round(options.resolution ?? 1024));
    const aspect = glass.uGlassSize.value.y / glass.uGlassSize.value.x;
    const height = Math.max(2, Math.round(width * aspect));
    this.read = this.createTarget(width, height);
    this.write = this.createTarget(width, height);
    this.soft = new WebGLRenderTarget(Math.max(1, Math.round(width / 2)), Math.max(1, Math.round(height / 2)), {
      type: UnsignedByteType,
      format: RGBAFormat,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
      depthBuffer: false,
      generateMipmaps: false,
    });
    this.soft.texture.name = 'trailMapSoft';
    this.uSoftTexel.value.set(1 / width, 1 / height);
    this.noise = this.soft.clone();
    this.noise.texture.name = 'trailMapNoise';
    const softMaterial = (noisePass: number): ShaderMaterial =>
      new ShaderMaterial({
        name: noisePass ? 'TrailSoftNoise' : 'TrailSoft',
        glslVersion: GLSL3,
        defines: { NOISE_PASS: noisePass },
        vertexShader: fullscreenVert,
        fragmentShader: resolveIncludes(softFrag, 'trailSoft.frag'),
        uniforms: { uTrail: { value: null as Texture | null }, uNoise: { value: this.noise.texture }, uMistMap: this.uMistMap, uTrailTexel: this.uSoftTexel, uGlassSize: glass.uGlassSize, uGlassShape: glass.uGlassShape },
        blending: NoBlending,
        depthTest: false,
        depthWrite: false,
      });
    this.softMaterial = softMaterial(0);
    this.noiseMaterial = softMaterial(1);

    // no micro-droplet map: coverage 0
    this.dryMist = new DataTexture(new Uint8Array([128, 128, 0, 0]), 1, 1);
    this.dryMist.needsUpdate = true;
    this.uMistMap.value = this.dryMist;
    this.restoreMaterial = new ShaderMaterial({
      name: 'TrailRestore',
      glslVersion: GLSL3,
      vertexShader: fullscreenVert,
      fragmentShader: resolveIncludes(restoreFrag, 'trailRestore.frag'),
      uniforms: { uPrevious: this.uPrevious, uRefill: this.uRefill, uKeep: this.uKeep },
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
      vertexShader: resolveIncludes(dropVert, 'trailDrop.vert'),
      fragmentShader: dropFrag,
      uniforms: {
        ...drops.uniforms,
        uGlassShape: glass.uGlassShape,
        uGlassSize: glass.uGlassSize,
        uDt: this.uDt,
        uMinSpeed: { value: this.minSpeed },
        uTexel: this.uTexel,
      },
      ...minBlend,
    });
    this.wiperMaterial = new ShaderMaterial({
      name: 'TrailWiper',
      glslVersion: GLSL3,
      vertexShader: fullscreenVert,
      fragmentShader: resolveIncludes(wiperFrag, 'trailWiper.frag'),
      uniforms: {
        uGlassSize: glass.uGlassSize,
        uWiper: this.uWiper,
        uSweep: this.uSweep,
        uBladeHalfWidth: { value: this.bladeHalfWidth },
      },
      ...minBlend,
    });
    this.splatMaterial = new ShaderMaterial({
      name: 'TrailSplats',
      glslVersion: GLSL3,
      vertexShader: resolveIncludes(splatVert, 'trailSplat.vert'),
      fragmentShader: resolveIncludes(splatFrag, 'trailSplat.frag'),
      uniforms: {
        ...this.splats.uniforms,
        uGlassShape: glass.uGlassShape,
        uGlassSize: glass.uGlassSize,
        uTexel: this.uTexel,
        uSplatGain: this.uSplatGain,
      },
      // density ← c + density (1 − c): the refill law, where the splat's droplets land
      blending: CustomBlending,
      blendEquation: AddEquation,
      blendEquationAlpha: AddEquation,
      blendSrc: OneFactor,
      blendDst: OneMinusSrcAlphaFactor,
      blendSrcAlpha: OneFactor,
      blendDstAlpha: OneMinusSrcAlphaFactor,
      depthTest: false,
      depthWrite: false,
    });
    this.splatMesh = new Mesh(this.splats.geometry, this.splatMaterial);
    this.splatMesh.frustumCulled = false;
    this.splatMesh.matrixAutoUpdate = false;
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
      count: 2,
    });
    target.textures[0].name = 'trailMap';
    // what the glass reads: the same channels in 8-bit UNORM, which a software renderer filters in
    // fixed point at about half the cost of half floats (the state itself needs half floats: a
    // slow refill adds less than 1/255 a pass)
    target.textures[1].type = UnsignedByteType;
    target.textures[1].name = 'trailMapDisplay';
    return target;
  }

  /** The density after the last update (sample with glass UV): the half-float state. */
  get texture(): Texture {
    return this.read.textures[0];
  }

  /** The same channels as `texture`, in 8-bit UNORM (a cheaper fetch). */
  get displayTexture(): Texture {
    return this.read.textures[1];
  }

  /**
   * What the glass shows, at half the resolution, RGBA8 over glass UV: R = the density softened
   * over a few millimetres along a wavering track, G = the share of glass the micro-droplets cover
   * there (density × the map's coverage × a slow patchiness). See trailSoft.frag.
   */
  get softTexture(): Texture {
    return this.soft.texture;
  }

  /** The target holding the current density (for readRenderTargetPixels: attachment 0, the state; 1, the display copy). */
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
    this.resetDensity = 1;
    this.needsReset = true;
  }

  /**
   * One sample of how fast the moving drops clear the mist: the area their contact lines sweep per
   * second (Σ 2 r |v| over the drops this map draws a path for), as a share of the glass per second.
   */
  sampleSweep(pool: DropPool, glassArea: number, rain: SplatSource | null = null): void {
    if (rain) this.splats.measure(rain);
    let swept = 0;
    for (let i = 0; i < pool.count; i++) {
      if (pool.pinned[i] === 1) continue;
      const speed = Math.hypot(pool.velU[i], pool.velV[i]);
      if (speed >= this.minSpeed) swept += 2 * pool.radius[i] * speed;
    }
    this.sweepSum += swept / Math.max(glassArea, 1e-12);
    this.sweepSamples++;
  }

  /**
   * Fills the map on the next update with the steady density that a refill at `refillRate` (1/s,
   * what lands evenly) plus the splats measured with sampleSweep() × `splatGain` (their area a
   * second over `glassArea`, m²) keeps against the sampled clearing rate s, drops landing
   * anywhere: ρ = refill / (refill + s),
   * uniform (the paths of the next updates draw the pattern over it). Without samples it keeps the
   * map as it is. Returns the density (NaN when nothing was sampled) and forgets the samples.
   */
  prime(refillRate: number, glassArea = 1, splatGain = 0): number {
    if (this.sweepSamples === 0) return NaN;
    const sweep = this.sweepSum / this.sweepSamples;
    // the splats' share of the glass a second, measured from the logs since the last prime
    const refill = Math.max(0, refillRate) + (splatGain * this.splats.measuredRate()) / Math.max(glassArea, 1e-12);
    this.sweepSum = 0;
    this.sweepSamples = 0;
    this.resetDensity = refill + sweep > 0 ? refill / (refill + sweep) : 1;
    this.needsReset = true;
    return this.resetDensity;
  }

  /**
   * One frame: refill, then clear under the drops that moved in the last `dt` seconds and under the
   * wiper's swept sector. With `rain` (a simulation's impact and splash logs) the rain refills where
   * it landed: a splat per mist-sized impact and per splash (ImpactSplats) and the unlogged spray
   * evenly, × min(gain, 1), and `coverageRate` (1/s, all of it) × (gain − 1) evenly for gain > 1;
   * without, `coverageRate` × gain evenly. The even refill runs when due. Changes the render target clear
   * colour and autoClear: the caller saves state. `refillInterval` overrides the option's for this
   * update (the even refill is exact for any interval: it adds up the time since the last one).
   */
  /**
   * Once the rain has stopped, the fraction of the micro-droplets that evaporate per second, 1/s
   * (the simulation's `mist.evaporationRate`): the even pass takes them off with the refill's timing.
   */
  evaporationRate = 0;

  update(renderer: WebGLRenderer, dt: number, coverageRate: number, gain: number, wiper: WiperView | null, glass: GlassUniforms, mist: TrailMistSource | null = null, refillInterval = this.refillInterval, rain: RainRefill | null = null): void {
    renderer.autoClear = false;
    // the soft copy holds the map's mean coverage: redrawn when the map or its contents change
    const mistTexture = mist?.texture ?? this.dryMist;
    if (mistTexture !== this.mistTexture || mistTexture.version !== this.mistVersion) this.softStale = true;
    if (this.needsReset) {
      // the target first: three converts the clear colour for the target bound when it is set
      renderer.setRenderTarget(this.read);
      const d = this.resetDensity;
      renderer.setClearColor(this.clearColor.setRGB(d, d, d), 1);
      renderer.clear(true, false, false);
      this.needsReset = false;
      this.softStale = true;
      // what landed before is in the reset density
      if (rain) this.splats.skip(rain.logs);
    }
    this.mistTexture = mistTexture;
    this.mistVersion = mistTexture.version;
    this.uMistMap.value = mistTexture;
    const size = glass.uGlassSize.value;
    this.uTexel.value.set(size.x / this.read.width, size.y / this.read.height);
    const step = Math.max(0, dt);
    const splatGain = Math.min(Math.max(gain, 0), 1);
    let evenRate = Math.max(0, coverageRate) * gain;
    if (rain) {
      // impacts the logs lost (more than a ring holds in one frame) refill evenly
      const lost = this.splats.collect(rain.logs, renderer);
      evenRate = Math.max(0, coverageRate) * Math.max(gain - 1, 0) + Math.max(0, rain.unloggedCoverageRate + rain.loggedCoverageRate * lost) * splatGain;
    }
    this.refillTime += step;
    const evaporation = this.evaporationRate > 0 ? this.evaporationRate : 0;
    const refillDue = this.refillTime >= refillInterval && (evenRate > 0 || evaporation > 0);
    if (refillDue) {
      this.uPrevious.value = this.read.texture;
      this.uRefill.value = 1 - Math.exp(-evenRate * this.refillTime);
      this.uKeep.value = Math.exp(-evaporation * this.refillTime);
      renderer.setRenderTarget(this.write);
      this.quad.render(renderer, this.restoreMaterial);
      const swap = this.read;
      this.read = this.write;
      this.write = swap;
      this.refillTime = 0;
      this.softStale = true;
    }
    if (evenRate <= 0 && evaporation <= 0) {
      this.refillTime = 0;
    }

    if (rain && this.splats.count > 0 && splatGain > 0) {
      if (this.uSplatGain.value !== splatGain) this.uSplatGain.value = splatGain;
      renderer.setRenderTarget(this.read);
      renderer.render(this.splatMesh, this.quad.camera);
      this.softStale = true;
    }

    // clear under the moving drops (none moving: no pass; a float uniform boxes: set on change)
    if (this.drops.count > 0 && this.drops.maxSpeed >= this.minSpeed) {
      if (this.uDt.value !== step) this.uDt.value = step;
      renderer.setRenderTarget(this.read);
      renderer.render(this.dropMesh, this.quad.camera);
      this.softStale = true;
    }

    if (wiper && wiper.sweptTo >= wiper.sweptFrom) {
      this.uWiper.value.set(wiper.pivotU, wiper.pivotV, wiper.innerRadius, wiper.outerRadius);
      this.uSweep.value.set(wiper.sweptFrom, wiper.sweptTo);
      renderer.setRenderTarget(this.read);
      this.quad.render(renderer, this.wiperMaterial);
      wiper.consumeSweep();
      this.softStale = true;
    }

    // the soft copy, when the map changed (a frame in which nothing moved, landed or refilled keeps it)
    if (!this.softStale) return;
    if (!this.noiseDrawn) {
      renderer.setRenderTarget(this.noise);
      this.quad.render(renderer, this.noiseMaterial);
      this.noiseDrawn = true;
    }
    this.softMaterial.uniforms.uTrail.value = this.read.textures[1];
    renderer.setRenderTarget(this.soft);
    this.quad.render(renderer, this.softMaterial);
    this.softStale = false;
  }

  dispose(): void {
    this.read.dispose();
    this.write.dispose();
    this.restoreMaterial.dispose();
    this.dryMist.dispose();
    this.dropMaterial.dispose();
    this.wiperMaterial.dispose();
    this.splatMaterial.dispose();
    this.soft.dispose();
    this.softMaterial.dispose();
    this.noise.dispose();
    this.noiseMaterial.dispose();
    this.splats.dispose();
  }
}
