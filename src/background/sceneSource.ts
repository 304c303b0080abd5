import {
  Color,
  LinearFilter,
  LinearMipmapLinearFilter,
  PerspectiveCamera,
  SRGBColorSpace,
  Vector2,
  WebGLRenderTarget,
  type Camera,
  type Object3D,
  type Texture,
  type WebGLRenderer,
} from 'three';
import { RendererStateGuard } from '../render/renderState';
import type { BackgroundSource } from '../render/types';

/** Options of {@link SceneSource}. */
export interface SceneSourceOptions {
  /**
   * Render target size in pixels. Left out, the target follows the renderer's drawing buffer times
   * `resolutionScale` (so the dry glass shows the scene at screen sharpness).
   */
  width?: number;
  height?: number;
  /** Target size over the drawing buffer's when `width`/`height` are left out. Default 1. */
  resolutionScale?: number;
  /** MSAA samples of the render target (0 = none). Default 4. */
  samples?: number;
  /** Mipmaps, so drops that minify the picture do not alias (one mip generation per frame). Default true. */
  mipmaps?: boolean;
  /** Clear colour behind the scene (when `scene.background` is not set). Default black. */
  clearColor?: Color | string | number;
  /** A PerspectiveCamera's aspect is set to the target's when it changes. Default true. */
  fitCameraAspect?: boolean;
  /**
   * Called at the start of every update() with the frame's seconds and the car's speed (m/s): move
   * your camera or animate your world here. An exception it throws is reported once (console) and
   * the frame goes on.
   */
  onUpdate?: (dt: number, speed: number) => void;
}

const scratchSize = new Vector2();

/**
 * A three.js scene of yours — the road, the city, the driving simulator's world — rendered with
 * your camera into a render target every frame and refracted through the drops. Use it with a
 * {@link WindshieldRenderer} on the same WebGLRenderer as the scene, and call update() once per
 * frame before the renderer draws (the renderer only samples the texture). It owns only its
 * render target: the scene, its camera and their resources stay yours.
 *
 * Colour: three.js renders into targets in linear space and applies `renderer.toneMapping` only
 * on the canvas, so the scene arrives untone-mapped; an HDR scene is clipped at 1 (tone-map it in
 * its materials, or hand a tone-mapped texture of your own pipeline to {@link TextureSource}).
 */
export class SceneSource implements BackgroundSource {
  readonly scene: Object3D;
  readonly camera: Camera;
  private readonly target: WebGLRenderTarget;
  private readonly options: SceneSourceOptions;
  private readonly clearColor: Color;
  private readonly state = new RendererStateGuard();
  private rendered = false;
  private disposed = false;
  private warned = false;
  private warnedSize = false;

  constructor(scene: Object3D, camera: Camera, options: SceneSourceOptions = {}) {
    this.scene = scene;
    this.camera = camera;
    this.options = { ...options }; // a copy: setSize() changes it, never the caller's object
    this.clearColor = new Color(options.clearColor ?? 0x000000);
    const mipmaps = options.mipmaps ?? true;
    this.target = new WebGLRenderTarget(1, 1, {
      samples: Number.isFinite(options.samples) ? Math.max(0, Math.floor(options.samples!)) : 4,
      depthBuffer: true,
      generateMipmaps: mipmaps,
      minFilter: mipmaps ? LinearMipmapLinearFilter : LinearFilter,
      magFilter: LinearFilter,
      colorSpace: SRGBColorSpace,
    });
    this.target.texture.name = 'sceneSource';
  }

  get texture(): Texture {
    return this.target.texture;
  }

  get aspect(): number {
    return this.target.width / Math.max(this.target.height, 1);
  }

  /** True once the scene has been drawn. */
  get ready(): boolean {
    return this.rendered && !this.disposed;
  }

  /** Fixes the target's size (pixels); the drawing buffer is no longer followed. */
  setSize(width: number, height: number): void {
    this.options.width = width;
    this.options.height = height;
  }

  update(renderer: WebGLRenderer, dt: number, speed: number): void {
    if (this.disposed) return;
    if (this.options.onUpdate) {
      try {
        this.options.onUpdate(dt, speed);
      } catch (error) {
        if (!this.warned) console.warn('windshield-rain: SceneSource onUpdate threw; the frame goes on', error);
        this.warned = true;
      }
    }
    this.fitSize(renderer);

    this.state.save(renderer);
    renderer.xr.enabled = false;
    renderer.autoClear = true;
    renderer.setClearColor(this.clearColor, 1);
    renderer.setRenderTarget(this.target);
    renderer.render(this.scene, this.camera);
    this.rendered = true;
    this.state.restore(renderer);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.target.dispose();
  }

  private fitSize(renderer: WebGLRenderer): void {
    const { width: fixedWidth, height: fixedHeight } = this.options;
    const max = renderer.capabilities.maxTextureSize;
    let width: number;
    let height: number;
    if (isSize(fixedWidth) && isSize(fixedHeight)) {
      width = Math.min(Math.round(fixedWidth), max);
      height = Math.min(Math.round(fixedHeight), max);
    } else {
      if ((fixedWidth !== undefined || fixedHeight !== undefined) && !this.warnedSize) {
        console.warn(`windshield-rain: SceneSource size ${String(fixedWidth)} × ${String(fixedHeight)} is not two sizes ≥ 1 px; it follows the canvas`);
        this.warnedSize = true;
      }
      const size = renderer.getDrawingBufferSize(scratchSize);
      const s = this.options.resolutionScale;
      const scale = s !== undefined && Number.isFinite(s) && s > 0 ? Math.min(s, 2) : 1;
      width = Math.min(Math.max(1, Math.round(size.x * scale)), max);
      height = Math.min(Math.max(1, Math.round(size.y * scale)), max);
    }
    if (width !== this.target.width || height !== this.target.height) this.target.setSize(width, height);
    if ((this.options.fitCameraAspect ?? true) && this.camera instanceof PerspectiveCamera) {
      const aspect = width / height;
      if (this.camera.aspect !== aspect) {
        this.camera.aspect = aspect;
        this.camera.updateProjectionMatrix();
      }
    }
  }
}

/** Options of {@link TextureSource}. */
export interface TextureSourceOptions {
  /** Width / height of the picture; left out, read from the texture's image (1 if unknown). */
  aspect?: number;
}

/**
 * Any texture you keep up to date yourself — the output of your post-processing chain, a render
 * target of your own, a texture from another library on the same WebGLRenderer. It is shown as is
 * (an sRGB texture is decoded by the sampler; set its colorSpace). Not owned: dispose() lets go of
 * it and frees nothing.
 */
export class TextureSource implements BackgroundSource {
  texture: Texture;
  private readonly fixedAspect: number | undefined;
  private disposed = false;

  constructor(texture: Texture, options: TextureSourceOptions = {}) {
    this.texture = texture;
    const aspect = options.aspect;
    this.fixedAspect = aspect !== undefined && Number.isFinite(aspect) && aspect > 0 ? aspect : undefined;
    if (aspect !== undefined && this.fixedAspect === undefined) {
      console.warn(`windshield-rain: TextureSource aspect ${String(aspect)} is not a positive number; the texture's own is used`);
    }
  }

  get aspect(): number {
    if (this.fixedAspect !== undefined) return this.fixedAspect;
    const image = this.texture.image as { width?: number; height?: number; videoWidth?: number; videoHeight?: number } | null;
    const width = image?.videoWidth || image?.width || 0;
    const height = image?.videoHeight || image?.height || 0;
    return width > 0 && height > 0 ? width / height : 1;
  }

  get ready(): boolean {
    return !this.disposed;
  }

  update(): void {}

  dispose(): void {
    this.disposed = true;
  }
}

function isSize(value: number | undefined): value is number {
  return typeof value === 'number' && Number.isFinite(value) && value >= 1;
}
