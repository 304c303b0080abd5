import { Color, type WebGLRenderTarget, type WebGLRenderer } from 'three';

/**
 * Saves and restores what offscreen passes change on the renderer: the render target, the clear
 * colour and alpha, and autoClear (three.js `GPUComputationRenderer.doRenderTarget`).
 */
export class RendererStateGuard {
  private target: WebGLRenderTarget | null = null;
  private readonly clearColor = new Color();
  private clearAlpha = 1;
  private autoClear = true;

  save(renderer: WebGLRenderer): void {
    this.target = renderer.getRenderTarget();
    renderer.getClearColor(this.clearColor);
    this.clearAlpha = renderer.getClearAlpha();
    this.autoClear = renderer.autoClear;
  }

  restore(renderer: WebGLRenderer): void {
    renderer.setRenderTarget(this.target);
    renderer.setClearColor(this.clearColor, this.clearAlpha);
    renderer.autoClear = this.autoClear;
    this.target = null;
  }
}
