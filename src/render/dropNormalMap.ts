import {
  GLSL3,
  HalfFloatType,
  LessEqualDepth,
  Mesh,
  NearestFilter,
  NoBlending,
  RGBAFormat,
  ShaderMaterial,
  WebGLRenderTarget,
  type PerspectiveCamera,
  type Texture,
  type WebGLRenderer,
} from 'three';
import type { DropBuffer } from './dropBuffer';
import type { GlassUniforms } from './glassUniforms';
import { resolveIncludes } from './shaderIncludes';
import vertexShader from './dropNormal.vert?raw';
import fragmentShader from './dropNormal.frag?raw';

/**
 * The drop normal map, in screen space (drawn for the 'drops' debug view; the frame itself shades
 * each drop in place, DropLenses) (one texel per drawing-buffer pixel, so the composite reads
 * it with texelFetch at gl_FragCoord and drops are resolved exactly at the screen's resolution).
 * All drops go in one draw call (see DropBuffer); each is a hemisphere stretched along its velocity.
 */
export class DropNormalMap {
  /** HalfFloat RGBA, screen space: RG = normal along the glass tangents (u, v), B = thickness mm, A = coverage. */
  readonly target: WebGLRenderTarget;
  private readonly material: ShaderMaterial;
  /** The same drops, each writing its place in the drop buffer (renderIds). */
  private readonly idMaterial: ShaderMaterial;
  private idTarget: WebGLRenderTarget | null = null;
  private readonly mesh: Mesh;
  /** Radians per pixel at the image centre (dropQuad.glsl); shared with DropLenses. */
  readonly uPixelAngle = { value: 0.001 };

  constructor(drops: DropBuffer, glass: GlassUniforms, width = 1, height = 1) {
    this.target = new WebGLRenderTarget(width, height, {
      type: HalfFloatType,
      format: RGBAFormat,
      minFilter: NearestFilter,
      magFilter: NearestFilter,
      depthBuffer: true,
      generateMipmaps: false,
    });
    this.target.texture.name = 'dropNormalMap';
    this.material = new ShaderMaterial({
      name: 'DropNormalMap',
      glslVersion: GLSL3,
      vertexShader: resolveIncludes(vertexShader, 'dropNormal.vert'),
      fragmentShader: resolveIncludes(fragmentShader, 'dropNormal.frag'),
      uniforms: { ...drops.uniforms, uGlassShape: glass.uGlassShape, uGlassSize: glass.uGlassSize, uPixelAngle: this.uPixelAngle },
      blending: NoBlending,
      depthTest: true,
      depthWrite: true,
      depthFunc: LessEqualDepth,
    });
    this.idMaterial = this.material.clone();
    this.idMaterial.name = 'DropIds';
    this.idMaterial.defines = { DROP_ID: '' };
    this.idMaterial.uniforms = this.material.uniforms;
    this.mesh = new Mesh(drops.geometry, this.material);
    this.mesh.frustumCulled = false;
    this.mesh.matrixAutoUpdate = false;
  }

  get texture(): Texture {
    return this.target.texture;
  }

  /** Follows the drawing buffer (device pixels). */
  setSize(width: number, height: number): void {
    this.target.setSize(Math.max(1, width), Math.max(1, height));
  }

  /** Sets uPixelAngle for `camera` at this map's (the drawing buffer's) height. */
  updatePixelAngle(camera: PerspectiveCamera): void {
    const angle = (2 * Math.tan((camera.fov * Math.PI) / 360)) / (this.target.height * camera.zoom);
    if (this.uPixelAngle.value !== angle) this.uPixelAngle.value = angle; // (a float store boxes: only on change)
  }

  /** Draws every drop with `camera`. Changes the render target, clear colour and autoClear: the caller saves state. */
  render(renderer: WebGLRenderer, camera: PerspectiveCamera): void {
    this.updatePixelAngle(camera);
    renderer.autoClear = false;
    renderer.setRenderTarget(this.target);
    renderer.setClearColor(0x000000, 0);
    renderer.clear(true, true, false);
    renderer.render(this.mesh, camera);
  }

  /**
   * Draws every drop's place in the drop buffer + 1 (RGB bytes, little end first; 0 where no drop)
   * into a target of this map's size, the same fragments winning as in the normal map (the same
   * depth): which drop each texel of the normal map belongs to. Returns the target (made on first
   * use); the caller reads it and saves state.
   */
  renderIds(renderer: WebGLRenderer, camera: PerspectiveCamera): WebGLRenderTarget {
    const { width, height } = this.target;
    this.idTarget ??= new WebGLRenderTarget(width, height, { minFilter: NearestFilter, magFilter: NearestFilter, depthBuffer: true, generateMipmaps: false });
    if (this.idTarget.width !== width || this.idTarget.height !== height) this.idTarget.setSize(width, height);
    this.updatePixelAngle(camera);
    renderer.autoClear = false;
    renderer.setRenderTarget(this.idTarget);
    renderer.setClearColor(0x000000, 0);
    renderer.clear(true, true, false);
    this.mesh.material = this.idMaterial;
    renderer.render(this.mesh, camera);
    this.mesh.material = this.material;
    return this.idTarget;
  }

  dispose(): void {
    this.target.dispose();
    this.idTarget?.dispose();
    this.idMaterial.dispose();
    this.material.dispose();
  }
}
