/**
 * Where a player's frames go: its canvas (each frame is drawn with the page's one WebGL renderer,
 * sharedRenderer.ts, and copied onto the canvas's 2D context), its seat at that renderer and the
 * renderer's context events, the canvas's size, and the glasses' renderers drawn there (views.ts).
 */
import type { WebGLRenderer } from 'three';
import type { BackgroundSource } from '../background';
import type { RoadSize } from './backdrop';
import type { Simulation } from '../sim';
import { acquireRenderer, fitRenderer, releaseRenderer } from './sharedRenderer';
import { SplitViews, type ViewOptions } from './views';

/**
 * Animation frames a lost context may go without its webglcontextlost event before it is taken
 * for dead (a canvas whose document went away, such as a removed iframe's) and replaced.
 */
const DEAD_CONTEXT_FRAMES = 30;

/** What a player does when the page's renderer loses its context or gets it back, and where the screen's messages go. */
export interface ScreenEvents {
  /** The context was lost: draw nothing until restored(). */
  lost(): void;
  /** The context is back, or every windshield moved to a fresh renderer: rebuild what was on the GPU. */
  restored(): void;
  say(text: string): void;
}

export class Screen {
  /** The canvas the frames are shown on (null while none is attached). */
  canvas: HTMLCanvasElement | null = null;
  /** The page's WebGL renderer (null while no canvas is attached). */
  renderer: WebGLRenderer | null = null;
  /** The glasses' renderers (null while none are built). */
  views: SplitViews | null = null;
  /** Drawing-buffer pixels per CSS pixel of this canvas (devicePixelRatio, capped). */
  pixelRatio = 1;
  /** CSS pixels. */
  width = 1;
  height = 1;
  /** The canvas's 2D context: each frame is copied there from the shared renderer. */
  private surface: CanvasRenderingContext2D | null = null;
  private lostFrames = 0;
  // a map that does not load is said once (its message names the address), not once per renderer or rebuild
  private mapFailureSaid = '';

  constructor(private readonly events: ScreenEvents) {}

  /**
   * Takes `canvas`'s 2D context and a seat at the page's renderer, and listens to its context
   * events. Throws where there is no WebGL2 or no 2D context (close() undoes what was done).
   */
  open(canvas: HTMLCanvasElement, maxPixelRatio: number): WebGLRenderer {
    const surface = canvas.getContext('2d', { alpha: false });
    if (surface === null) throw new Error('the canvas gives no 2D context to show the WebGL picture in; it may hold another context already');
    this.canvas = canvas;
    this.surface = surface;
    this.pixelRatio = Math.min(globalThis.devicePixelRatio || 1, maxPixelRatio);
    const renderer = acquireRenderer(this, this.onReplaced);
    this.renderer = renderer;
    this.listen(renderer);
    return renderer;
  }

  /** Leaves the page's renderer (the last one to leave frees it and its context) and the canvas. disposeViews() first. */
  close(): void {
    const renderer = this.renderer;
    if (renderer !== null) {
      this.unlisten(renderer);
      releaseRenderer(this);
    }
    this.renderer = null;
    this.canvas = null;
    this.surface = null;
  }

  /** Builds the glasses' renderers anew, at this screen's size, over `background`. */
  buildViews(sim: Simulation, twin: () => Simulation, options: Omit<ViewOptions, 'onMapError'>, split: boolean, background: BackgroundSource | null): SplitViews {
    this.disposeViews();
    const onMapError = (text: string): void => {
      if (text === this.mapFailureSaid) return;
      this.mapFailureSaid = text;
      this.events.say(text);
    };
    this.views = new SplitViews(this.renderer!, sim, twin, { ...options, onMapError }, split, background, this.width, this.height);
    return this.views;
  }

  disposeViews(): void {
    this.views?.dispose();
    this.views = null;
  }

  /** Sizes the canvas's drawing buffer, the renderer's and the screen-space targets: `width` × `height` CSS pixels. */
  setSize(width: number, height: number): void {
    this.width = width;
    this.height = height;
    const canvas = this.canvas;
    if (canvas !== null) {
      const w = Math.floor(width * this.pixelRatio);
      const h = Math.floor(height * this.pixelRatio);
      if (canvas.width !== w || canvas.height !== h) {
        canvas.width = w;
        canvas.height = h;
      }
    }
    if (this.renderer !== null) fitRenderer(this.renderer, width, height, this.pixelRatio);
    this.views?.setSize(width, height);
  }

  /** True when a frame can be drawn: a canvas, the renderer with its context, the views. */
  get drawable(): boolean {
    return this.renderer !== null && this.views !== null && this.surface !== null && !this.renderer.getContext().isContextLost();
  }

  /** The road scene's target for this canvas, at most `maxWidth` wide: the fitted field of view magnifies the picture about 1.5×, so it is rendered that much finer. */
  roadSize(maxWidth: number): RoadSize {
    const width = Math.min(maxWidth, Math.max(256, Math.ceil((1.5 * this.width * this.pixelRatio) / 64) * 64));
    return { width, height: width / 2, samples: width > 512 ? 4 : 2 };
  }

  /** Sizes the page's renderer to this canvas (the widgets draw in turn, each at its own size). */
  fit(): void {
    fitRenderer(this.renderer!, this.width, this.height, this.pixelRatio);
  }

  /** Copies the renderer's frame onto the canvas, in the task that drew it (the drawing buffer is only whole until then). */
  show(): void {
    this.surface!.drawImage(this.renderer!.domElement, 0, 0);
  }

  /**
   * Counts a frame of the canvas's 2D context lost without its event (`contextBlocked`: the page's
   * context is lost, and that is why): 'lost' for DEAD_CONTEXT_FRAMES − 1 such frames in a row,
   * then 'dead' (the canvas never gets its context back; the count starts again); 'alive' when not lost.
   */
  lostFrame(contextBlocked: boolean): 'alive' | 'lost' | 'dead' {
    const surface = this.surface as (CanvasRenderingContext2D & { isContextLost?: () => boolean }) | null;
    if (this.canvas === null || surface === null || contextBlocked || surface.isContextLost?.() !== true) {
      this.lostFrames = 0;
      return 'alive';
    }
    if (++this.lostFrames < DEAD_CONTEXT_FRAMES) return 'lost';
    this.lostFrames = 0;
    return 'dead';
  }

  private listen(renderer: WebGLRenderer): void {
    renderer.domElement.addEventListener('webglcontextlost', this.onLost);
    renderer.domElement.addEventListener('webglcontextrestored', this.onRestored);
  }

  private unlisten(renderer: WebGLRenderer): void {
    renderer.domElement.removeEventListener('webglcontextlost', this.onLost);
    renderer.domElement.removeEventListener('webglcontextrestored', this.onRestored);
  }

  private readonly onLost = (event: Event): void => {
    // keep the canvas restorable; the loop stops, and the simulation with it, until it is back
    event.preventDefault();
    this.events.lost();
  };

  private readonly onRestored = (): void => this.events.restored();

  /** The page's context was lost and every windshield moves to a fresh renderer: rebuild here. */
  private readonly onReplaced = (renderer: WebGLRenderer): void => {
    const old = this.renderer;
    if (old === null) return;
    this.unlisten(old);
    this.renderer = renderer;
    this.listen(renderer);
    this.events.restored();
  };
}
