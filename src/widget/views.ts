/**
 * The windshield renderers of one player on one WebGL renderer: the glass in force, and in the
 * split view the untreated twin on the left half (scissored). Both sample one background and
 * share one look; the field of view is fitted to the glass and the canvas.
 */
import { Color, Vector2, type WebGLRenderer } from 'three';
import { WindshieldRenderer, type BackgroundSource, type DropPass, type Look } from '../render';
import type { Simulation } from '../sim';

export interface ViewOptions {
  look: Look;
  dropPass: DropPass;
  /** The micro-droplet map's address (null: none; undefined: the renderer's default). */
  microDropletUrl: string | null | undefined;
  /** Vertical field of view, degrees, or 'fit' (see PlayerOptions.fov). */
  fov: number | 'fit';
  /** Told when the micro-droplet map does not load (by each renderer: they share one copy of the page). */
  onMapError: (message: string) => void;
}

const drawingSize = new Vector2();
const clearColor = new Color();
/** The split view's divider: CSS pixels either side of the seam, and its colour (sRGB, the frit's near-black). */
export const SEAM_HALF_WIDTH = 1;
export const SEAM_COLOR = new Color(0x0c0c0c);

export class SplitViews {
  private main: WindshieldRenderer;
  private untreated: WindshieldRenderer | null = null;
  private width = 1;
  private height = 1;

  constructor(
    private readonly renderer: WebGLRenderer,
    private readonly glass: Simulation,
    /** The untreated twin, asked for only when the split view is drawn (SplitTwin makes it then). */
    private readonly twin: () => Simulation,
    private readonly options: ViewOptions,
    split: boolean,
    background: BackgroundSource | null,
    width: number,
    height: number,
  ) {
    this.main = this.view(glass, background);
    if (split) this.untreated = this.view(twin(), background);
    this.setSize(width, height);
  }

  /** Sizes both renderers' targets, CSS pixels. */
  setSize(width: number, height: number): void {
    this.width = width;
    this.height = height;
    this.main.setSize(width, height);
    this.untreated?.setSize(width, height);
  }

  /** Draws the glass (both halves in the split view) after `dt` simulated seconds. */
  render(dt: number): void {
    const untreated = this.untreated;
    if (untreated === null) {
      this.main.render(dt);
      return;
    }
    const renderer = this.renderer;
    renderer.getSize(drawingSize);
    const half = Math.round(drawingSize.x / 2);
    renderer.setScissorTest(true);
    renderer.setScissor(0, 0, half, drawingSize.y);
    untreated.render(dt);
    renderer.setScissor(half, 0, drawingSize.x - half, drawingSize.y);
    this.main.render(dt);
    // the seam: a thin line over the cut, so neither half's drops run into the other's
    renderer.setScissor(half - SEAM_HALF_WIDTH, 0, 2 * SEAM_HALF_WIDTH, drawingSize.y);
    renderer.getClearColor(clearColor);
    const alpha = renderer.getClearAlpha();
    renderer.setClearColor(SEAM_COLOR, 1);
    renderer.clear(true, false, false);
    renderer.setClearColor(clearColor, alpha);
    renderer.setScissorTest(false);
  }

  /** Runs both glasses' trail-map passes for `dt` simulated seconds without drawing (see WindshieldRenderer.updateTrail). */
  updateTrail(dt: number, refillInterval?: number): void {
    this.main.updateTrail(dt, refillInterval);
    this.untreated?.updateTrail(dt, refillInterval);
  }

  /** Samples how fast each glass's moving drops clear its mist (see WindshieldRenderer.sampleSweep). */
  sampleSweep(): void {
    this.main.sampleSweep();
    this.untreated?.sampleSweep();
  }

  /** Starts both trail maps at their scene's steady density (see WindshieldRenderer.primeTrail). */
  primeTrail(): void {
    this.main.primeTrail();
    this.untreated?.primeTrail();
  }

  /** Fills both glasses' trail maps with mist again, as on a fresh glass. */
  resetTrail(): void {
    this.main.trail.reset();
    this.untreated?.trail.reset();
  }

  /** Loads another micro-droplet map into both renderers (see MicroDropletMap.load). */
  setMicroDropletUrl(url: string | null | undefined): void {
    this.options.microDropletUrl = url;
    this.main.microDroplets.load(url);
    this.untreated?.microDroplets.load(url);
  }

  dispose(): void {
    this.main.dispose();
    this.untreated?.dispose();
  }

  private view(sim: Simulation, background: BackgroundSource | null): WindshieldRenderer {
    const url = this.options.microDropletUrl;
    const view = new WindshieldRenderer(this.renderer, sim, {
      look: this.options.look,
      microDroplets: { url, onError: this.options.onMapError },
      dropPass: this.options.dropPass,
      fov: this.options.fov,
    });
    view.setBackground(background);
    return view;
  }
}
