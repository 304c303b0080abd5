import { Color, type WebGLRenderTarget, type WebGLRenderer } from 'three';

const scratch = new Color();

/**
 * Saves and restores what offscreen passes change on the renderer: the render target (with its
 * cube face and mip level), the clear colour and alpha, the autoClear flags and xr.enabled (three.js
 * `GPUComputationRenderer.doRenderTarget`). The clear colour is set back only when it changed
 * (three's setClearColor spreads its arguments, an allocation per call). Used around every pass
 * that draws into a target of its own: the windshield renderer, the road scene, SceneSource.
 */
export class RendererStateGuard {
  private target: WebGLRenderTarget | null = null;
  private face = 0;
  private mipmap = 0;
  private xr = false;
  private readonly clearColor = new Color();
  private clearAlpha = 1;
  private autoClear = true;
  private autoClearColor = true;
  private autoClearDepth = true;
  private autoClearStencil = true;

  save(renderer: WebGLRenderer): void {
    this.target = renderer.getRenderTarget();
    this.face = renderer.getActiveCubeFace();
    this.mipmap = renderer.getActiveMipmapLevel();
    this.xr = renderer.xr.enabled;
    renderer.getClearColor(this.clearColor);
    this.clearAlpha = renderer.getClearAlpha();
    this.autoClear = renderer.autoClear;
    this.autoClearColor = renderer.autoClearColor;
    this.autoClearDepth = renderer.autoClearDepth;
    this.autoClearStencil = renderer.autoClearStencil;
  }

  restore(renderer: WebGLRenderer): void {
    renderer.setRenderTarget(this.target, this.face, this.mipmap);
    renderer.xr.enabled = this.xr;
    renderer.getClearColor(scratch);
    if (!scratch.equals(this.clearColor) || renderer.getClearAlpha() !== this.clearAlpha) renderer.setClearColor(this.clearColor, this.clearAlpha);
    renderer.autoClear = this.autoClear;
    renderer.autoClearColor = this.autoClearColor;
    renderer.autoClearDepth = this.autoClearDepth;
    renderer.autoClearStencil = this.autoClearStencil;
    this.target = null;
  }
}
