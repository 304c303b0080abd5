/**
 * The windshield on one canvas, shared by the demo page and the <windshield-rain> element: the
 * simulation (and its untreated twin for the split view), the WebGL renderer, the background, the
 * requestAnimationFrame loop and its statistics, and the lifecycle: GPU resources come and go with
 * attach()/release(), observers with connect()/disconnect(), so the simulation outlives both.
 */
import { RoadSceneSource, createBackground, type BackgroundSource, type BackgroundSpec, type FallbackSwitch } from '../background';
import { WindshieldRenderer, defaultWindshieldSettings, followCanvasSize, type WindshieldSettings } from '../render';
import type { DebugView } from '../render';
import { GLASS_PRESETS, PARAM_NAMES, createSimulation, type GlassPresetName, type SetResult, type SimParams, type Simulation, type WaterBudget } from '../sim';
import { Vector2, WebGLRenderer, type Texture } from 'three';
import { applyParams, glassLabel, glassParams } from './params';

/** The look settings a controller accepts by name, besides the simulation parameters. */
export const LOOK_SETTINGS = ['refractionContrast', 'brightness', 'mist', 'specular', 'debugView'] as const;
export type LookSetting = (typeof LOOK_SETTINGS)[number];
export const DEBUG_VIEWS: readonly DebugView[] = ['none', 'drops', 'trail', 'mist'];
/** Ranges of the numeric look settings (GUI sliders, validation). */
export const LOOK_RANGES = { refractionContrast: [0, 3], brightness: [0, 3] } as const;

// Parameters that differ between the two halves of the split view; everything else is mirrored.
const GLASS_ONLY = new Set<string>(['advancingAngle', 'recedingAngle', 'dropShape']);

export interface PlayerOptions {
  /** Simulation parameters (anything not given keeps the simulation default). */
  params?: Partial<SimParams>;
  /** Look of the renderer. */
  settings?: Partial<WindshieldSettings>;
  /** What is seen through the glass; default the procedural road. */
  background?: BackgroundSpec;
  /** Start in split view (untreated left, the glass in force right). */
  split?: boolean;
  /** Start paused. */
  paused?: boolean;
  /** Drop pool capacity of each simulation. Default 16384. */
  capacity?: number;
  /** Cap on devicePixelRatio. Default 2. */
  maxPixelRatio?: number;
  /** Largest width of the road scene's render target, px (it follows the canvas up to this). Default 1024. */
  roadMaxWidth?: number;
  /**
   * Vertical field of view, degrees, or 'fit' (default): the widest view that the glass still
   * fills edge to edge at the canvas's aspect, as a driver sees it (the paper's 75° shows the
   * dashboard and roof around a small glass).
   */
  fov?: number | 'fit';
  /** URL of the micro-droplet map (null: none); default the renderer's. */
  microDropletUrl?: string | null;
  /** Receives every message meant for a user: rejected values, background fallbacks, loop errors. */
  onMessage?: (message: string) => void;
}

/** A snapshot of the loop. */
export interface PlayerStats {
  /** Frames per second over the last half second. */
  fps: number;
  /** Drops on the glass (the glass in force). */
  drops: number;
  /** Drops on the untreated half while the split view is on, else 0. */
  twinDrops: number;
  /** CPU ms per frame in the simulation (smoothed). */
  simMs: number;
  /** CPU ms per frame issuing the rendering (smoothed). */
  renderMs: number;
  /** Frames drawn since the player was created. */
  frames: number;
  /** Simulated seconds. */
  time: number;
  /** The water budget of the glass in force (a copy). */
  budget: WaterBudget;
  /** The water budget of the untreated half (a copy). */
  twinBudget: WaterBudget;
}

// Why the loop is not running: any one of these stops it.
type Blocker = 'detached' | 'disconnected' | 'offscreen' | 'hidden' | 'context';

const drawingSize = new Vector2();

/**
 * A passthrough that leaves update() to the player: in the split view both renderers sample one
 * background, which must advance once per frame, not once per renderer.
 */
class SharedBackground implements BackgroundSource {
  constructor(private readonly inner: BackgroundSource) {}
  get texture(): Texture {
    return this.inner.texture;
  }
  get aspect(): number {
    return this.inner.aspect;
  }
  get ready(): boolean {
    return this.inner.ready;
  }
  update(): void {}
  dispose(): void {}
}

/**
 * Runs a windshield on a canvas. Create it, attach() a canvas (creates the WebGL renderer),
 * connect() to start the observers (resize, visibility, off-screen), and release() to free the GPU.
 * The simulations survive release(): attaching again resumes the same drops.
 */
export class WindshieldPlayer {
  /** The simulation of the glass in force (the right half of the split view). */
  readonly sim: Simulation;
  /** The same rain on untreated glass: the left half of the split view (stepped only then). */
  readonly twin: Simulation;
  /** The look; change fields directly, or through set(). */
  readonly settings: WindshieldSettings;
  /** Called after each drawn frame (overlays, stats readouts). Must not throw. */
  onFrame: ((player: WindshieldPlayer) => void) | null = null;
  /** Called on any change of a parameter, setting, split or pause state. */
  onChange: ((name: string) => void) | null = null;

  private readonly options: PlayerOptions;
  private readonly message: (text: string) => void;
  private quiet = false;
  private isSplit: boolean;
  private isPaused: boolean;
  private backgroundSpec: BackgroundSpec;

  private canvas: HTMLCanvasElement | null = null;
  private renderer: WebGLRenderer | null = null;
  private background: FallbackSwitch | null = null;
  private shared: SharedBackground | null = null;
  private main: WindshieldRenderer | null = null;
  private untreated: WindshieldRenderer | null = null;
  private stopResize: (() => void) | null = null;
  private intersection: IntersectionObserver | null = null;
  private readonly blockers = new Set<Blocker>(['detached', 'disconnected']);

  private raf = 0;
  private lastTime = -1;
  private dirty = true;
  private lastTexture: Texture | null = null;
  private lastReady = false;
  private errorReported = false;
  private width = 1;
  private height = 1;

  // statistics (numbers only: the loop must not allocate)
  private frameCount = 0;
  private fpsFrames = 0;
  private fpsSince = -1;
  private fpsValue = 0;
  private simMsValue = 0;
  private renderMsValue = 0;

  constructor(options: PlayerOptions = {}) {
    this.options = options;
    this.message = options.onMessage ?? ((text) => console.warn(`[windshield] ${text}`));
    const warn = (text: string): void => {
      if (!this.quiet) this.message(text);
    };
    const capacity = options.capacity ?? 16384;
    this.sim = createSimulation({}, { capacity, onWarning: warn });
    this.twin = createSimulation({}, { capacity, onWarning: () => {} });
    if (options.params) this.applyParams(options.params);
    applyParams(this.twin, glassParams('untreated'));
    this.settings = { ...defaultWindshieldSettings(), ...options.settings };
    this.isSplit = options.split ?? false;
    this.isPaused = options.paused ?? false;
    this.backgroundSpec = options.background ?? { kind: 'road' };
  }

  // --- parameters ---------------------------------------------------------------------------

  /** The parameters in force. */
  get params(): Readonly<SimParams> {
    return this.sim.params;
  }

  /**
   * Sets a simulation parameter (see PARAM_SPECS), a look setting (refractionContrast, brightness,
   * mist, specular, debugView), or `glass` to a preset name. A rejected value is reported through
   * onMessage and the value in force is kept.
   */
  set(name: string, value: unknown): SetResult {
    let result: SetResult;
    if (name === 'glass') {
      result = this.setGlass(value);
    } else if ((LOOK_SETTINGS as readonly string[]).includes(name)) {
      result = this.setLook(name as LookSetting, value);
    } else {
      result = this.sim.set(name, value);
      if (result.ok && !GLASS_ONLY.has(name)) this.twin.set(name, value);
    }
    if (!result.ok && (name === 'glass' || (LOOK_SETTINGS as readonly string[]).includes(name))) this.message(result.message);
    if (result.ok) {
      this.dirty = true;
      this.onChange?.(name);
    }
    return result;
  }

  /** Sets several simulation parameters whatever order the cross rules need; returns each result. */
  applyParams(values: Partial<SimParams> | Record<string, unknown>): Record<string, SetResult> {
    const results = applyParams(this.sim, values, (on) => (this.quiet = on));
    const mirrored: Record<string, unknown> = {};
    for (const name of Object.keys(results)) {
      if (results[name].ok && !GLASS_ONLY.has(name)) mirrored[name] = this.sim.params[name as keyof SimParams];
    }
    applyParams(this.twin, mirrored);
    this.dirty = true;
    this.onChange?.('params');
    return results;
  }

  /** A parameter or look setting by name (undefined for an unknown name). */
  get(name: string): unknown {
    if ((LOOK_SETTINGS as readonly string[]).includes(name)) return this.settings[name as LookSetting];
    return (this.sim.params as unknown as Record<string, unknown>)[name];
  }

  private setGlass(value: unknown): SetResult {
    if (typeof value !== 'string' || !Object.prototype.hasOwnProperty.call(GLASS_PRESETS, value)) {
      return { ok: false, message: `glass: ${JSON.stringify(value)} is not one of ${Object.keys(GLASS_PRESETS).join(', ')}` };
    }
    const results = applyParams(this.sim, glassParams(value as GlassPresetName), (on) => (this.quiet = on));
    const failed = Object.values(results).find((r) => !r.ok);
    return failed ?? { ok: true };
  }

  private setLook(name: LookSetting, value: unknown): SetResult {
    const s = this.settings;
    switch (name) {
      case 'mist':
      case 'specular':
        if (typeof value !== 'boolean') return { ok: false, message: `${name}: ${JSON.stringify(value)} is not true or false` };
        s[name] = value;
        return { ok: true };
      case 'debugView':
        if (typeof value !== 'string' || !(DEBUG_VIEWS as readonly string[]).includes(value)) {
          return { ok: false, message: `debugView: ${JSON.stringify(value)} is not one of ${DEBUG_VIEWS.join(', ')}` };
        }
        s.debugView = value as DebugView;
        return { ok: true };
      default: {
        const [min, max] = LOOK_RANGES[name];
        if (typeof value !== 'number' || !Number.isFinite(value) || value < min || value > max) {
          return { ok: false, message: `${name}: ${String(value)} is outside [${min}, ${max}]` };
        }
        s[name] = value;
        return { ok: true };
      }
    }
  }

  /** Labels of the two halves of the split view. */
  splitLabels(): { left: string; right: string } {
    return { left: glassLabel(this.twin.params), right: glassLabel(this.sim.params) };
  }

  // --- state --------------------------------------------------------------------------------

  get paused(): boolean {
    return this.isPaused;
  }

  set paused(paused: boolean) {
    if (paused === this.isPaused) return;
    this.isPaused = paused;
    this.lastTime = -1;
    this.dirty = true;
    this.syncVideo();
    this.onChange?.('paused');
  }

  pause(): void {
    this.paused = true;
  }

  resume(): void {
    this.paused = false;
  }

  /** Advances `count` fixed steps at once (both halves in the split view), paused or not. */
  step(count = 1): void {
    const n = Math.max(0, Math.floor(count));
    for (let i = 0; i < n; i++) {
      this.sim.step();
      if (this.isSplit) this.twin.step();
    }
    this.dirty = true;
  }

  /** Empties both glasses and restarts the rain's random stream. */
  reset(): void {
    this.sim.reset();
    this.twin.reset();
    this.dirty = true;
  }

  get split(): boolean {
    return this.isSplit;
  }

  /**
   * Shows untreated glass on the left half and the glass in force on the right, under the same
   * rain and speed. Turning it on resets both glasses so the halves start alike.
   */
  setSplit(split: boolean): void {
    if (split === this.isSplit) return;
    this.isSplit = split;
    if (split) {
      const mirrored: Record<string, unknown> = {};
      for (const name of PARAM_NAMES) if (!GLASS_ONLY.has(name)) mirrored[name] = this.sim.params[name];
      applyParams(this.twin, mirrored);
      this.reset();
    }
    if (this.renderer !== null) this.buildViews();
    this.dirty = true;
    this.onChange?.('split');
  }

  /** Shows a video, image, webcam or canvas behind the glass; a failure falls back to the road. */
  setBackground(spec: BackgroundSpec): void {
    this.backgroundSpec = spec;
    if (this.background !== null) {
      this.background.show(spec);
      this.fitRoad();
      this.syncVideo();
    }
    this.dirty = true;
    this.onChange?.('background');
  }

  /** What was asked to be shown behind the glass (the road may stand in for it after a failure). */
  get backgroundRequest(): BackgroundSpec {
    return this.backgroundSpec;
  }

  /** The background shown (null while no canvas is attached). */
  get backgroundSource(): FallbackSwitch | null {
    return this.background;
  }

  /** The WebGL renderer (null while no canvas is attached). */
  get webgl(): WebGLRenderer | null {
    return this.renderer;
  }

  /** Marks the picture as stale, so a paused player redraws it (after changing `settings` directly). */
  invalidate(): void {
    this.dirty = true;
  }

  stats(): PlayerStats {
    return {
      fps: this.fpsValue,
      drops: this.sim.pool.count,
      twinDrops: this.isSplit ? this.twin.pool.count : 0,
      simMs: this.simMsValue,
      renderMs: this.renderMsValue,
      frames: this.frameCount,
      time: this.sim.time,
      budget: { ...this.sim.budget },
      twinBudget: { ...this.twin.budget },
    };
  }

  /** True while the loop runs (attached, connected, visible, context alive). */
  get running(): boolean {
    return this.blockers.size === 0;
  }

  // --- lifecycle ----------------------------------------------------------------------------

  /** Creates the WebGL renderer, the windshield renderers and the background on `canvas`. */
  attach(canvas: HTMLCanvasElement): void {
    if (this.renderer !== null) {
      if (this.canvas === canvas) return;
      this.release();
    }
    this.canvas = canvas;
    const renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false, powerPreference: 'high-performance' });
    renderer.setPixelRatio(Math.min(globalThis.devicePixelRatio || 1, this.options.maxPixelRatio ?? 2));
    this.renderer = renderer;
    canvas.addEventListener('webglcontextlost', this.onContextLost);
    canvas.addEventListener('webglcontextrestored', this.onContextRestored);
    this.background = createBackground(this.backgroundSpec, {
      onError: (text) => {
        this.dirty = true;
        this.message(text);
      },
      road: this.roadOptions(),
    });
    this.shared = new SharedBackground(this.background);
    this.buildViews();
    this.syncVideo();
    this.dirty = true;
    this.unblock('detached');
  }

  /**
   * Frees every GPU resource and releases the WebGL context (renderer.dispose() then
   * forceContextLoss(), so the browser's context budget gets it back). The simulations stay.
   */
  release(): void {
    this.block('detached');
    const renderer = this.renderer;
    if (renderer === null) return;
    this.disconnect();
    this.disposeViews();
    this.background?.dispose();
    this.background = null;
    this.shared = null;
    const canvas = this.canvas!;
    canvas.removeEventListener('webglcontextlost', this.onContextLost);
    canvas.removeEventListener('webglcontextrestored', this.onContextRestored);
    renderer.dispose();
    renderer.forceContextLoss();
    this.renderer = null;
    this.canvas = null;
    this.blockers.delete('context');
  }

  /**
   * Starts the observers: the canvas follows its box (ResizeObserver), and the loop stops while the
   * canvas is off-screen (IntersectionObserver) or the tab is hidden. attach() first.
   */
  connect(): void {
    const canvas = this.canvas;
    const renderer = this.renderer;
    if (canvas === null || renderer === null || this.stopResize !== null) return;
    this.stopResize = followCanvasSize(canvas, renderer, this, { maxPixelRatio: this.options.maxPixelRatio ?? 2 });
    this.intersection = new IntersectionObserver((entries) => {
      const entry = entries[entries.length - 1];
      if (entry.isIntersecting) this.unblock('offscreen');
      else this.block('offscreen');
    });
    this.intersection.observe(canvas);
    document.addEventListener('visibilitychange', this.onVisibility);
    this.onVisibility();
    this.unblock('disconnected');
  }

  /** Stops the observers and the loop (the GPU resources stay until release()). */
  disconnect(): void {
    this.block('disconnected');
    if (this.stopResize === null) return;
    this.stopResize();
    this.stopResize = null;
    this.intersection?.disconnect();
    this.intersection = null;
    document.removeEventListener('visibilitychange', this.onVisibility);
    this.blockers.delete('offscreen');
    this.blockers.delete('hidden');
  }

  /** release() and stop for good. */
  dispose(): void {
    this.release();
    this.onFrame = null;
    this.onChange = null;
  }

  /** Sizes the drawing buffer and the screen-space targets, CSS pixels (followCanvasSize calls it). */
  setSize(width: number, height: number): void {
    this.width = width;
    this.height = height;
    this.main?.setSize(width, height);
    this.untreated?.setSize(width, height);
    this.fitFov();
    this.fitRoad();
    this.dirty = true;
  }

  /**
   * Runs `seconds` of simulated time now, in frames of `frameSeconds`: each frame takes its fixed
   * steps (both halves in the split view) and is drawn, as the loop would at that frame rate but
   * independent of the real one. Deterministic; for tests, screenshots and offline capture.
   */
  advance(seconds: number, frameSeconds = 1 / 30): void {
    const dt = this.sim.params.timeStep;
    const perFrame = Math.max(1, Math.round(frameSeconds / dt));
    let remaining = Math.max(0, Math.round(seconds / dt));
    while (remaining > 0) {
      const n = Math.min(perFrame, remaining);
      this.step(n);
      this.draw(n * dt);
      remaining -= n;
    }
  }

  /**
   * Draws one frame now, `dt` seconds after the last (0 redraws the same instant), whatever the
   * loop is doing; for tests and screenshots.
   */
  renderNow(dt = 0): void {
    this.draw(dt);
  }

  // --- loop ---------------------------------------------------------------------------------

  private block(reason: Blocker): void {
    this.blockers.add(reason);
    if (this.raf !== 0) {
      cancelAnimationFrame(this.raf);
      this.raf = 0;
    }
  }

  private unblock(reason: Blocker): void {
    this.blockers.delete(reason);
    if (this.blockers.size === 0 && this.raf === 0) {
      this.lastTime = -1;
      this.raf = requestAnimationFrame(this.frame);
    }
  }

  private readonly frame = (time: number): void => {
    this.raf = requestAnimationFrame(this.frame);
    try {
      this.tick(time);
    } catch (error) {
      this.reportError(error);
    }
  };

  private tick(time: number): void {
    const dt = this.lastTime < 0 ? 0 : Math.max(0, (time - this.lastTime) / 1000);
    this.lastTime = time;
    if (this.fpsSince < 0) this.fpsSince = time;
    this.fpsFrames++;
    if (time - this.fpsSince >= 500) {
      this.fpsValue = (1000 * this.fpsFrames) / (time - this.fpsSince);
      this.fpsFrames = 0;
      this.fpsSince = time;
    }

    let simulated = 0;
    if (!this.isPaused) {
      const t0 = performance.now();
      const steps = this.sim.update(dt);
      if (this.isSplit) this.twin.update(dt);
      this.simMsValue += 0.1 * (performance.now() - t0 - this.simMsValue);
      simulated = steps * this.sim.params.timeStep;
      // the road only changes when time moves; a video, webcam or canvas may change any frame
      if (steps > 0 || !(this.background?.current instanceof RoadSceneSource)) this.dirty = true;
    }
    const background = this.background;
    if (background !== null && (background.texture !== this.lastTexture || background.ready !== this.lastReady)) {
      this.lastTexture = background.texture;
      this.lastReady = background.ready;
      this.dirty = true;
    }
    if (!this.dirty) return;
    // the renderer advances by simulated time: trails refill and the road moves at the time scale
    this.draw(simulated);
    this.onFrame?.(this);
  }

  /** Renders both halves (or the one) after `dt` simulated seconds. */
  private draw(dt: number): void {
    const renderer = this.renderer;
    const main = this.main;
    if (renderer === null || main === null || this.blockers.has('context') || renderer.getContext().isContextLost()) return;
    const t0 = performance.now();
    this.copySettings(main);
    this.background?.update(renderer, dt, this.sim.params.carSpeed / 3.6);
    const untreated = this.untreated;
    if (this.isSplit && untreated !== null) {
      this.copySettings(untreated);
      renderer.getSize(drawingSize);
      const half = Math.round(drawingSize.x / 2);
      renderer.setScissorTest(true);
      renderer.setScissor(0, 0, half, drawingSize.y);
      untreated.render(dt);
      renderer.setScissor(half, 0, drawingSize.x - half, drawingSize.y);
      main.render(dt);
      renderer.setScissorTest(false);
    } else {
      main.render(dt);
    }
    this.renderMsValue += 0.1 * (performance.now() - t0 - this.renderMsValue);
    this.frameCount++;
    this.dirty = false;
  }

  private copySettings(view: WindshieldRenderer): void {
    const from = this.settings;
    const to = view.settings;
    to.refractionContrast = from.refractionContrast;
    to.brightness = from.brightness;
    to.mist = from.mist;
    to.specular = from.specular;
    to.debugView = from.debugView;
  }

  private reportError(error: unknown): void {
    if (this.errorReported) return;
    this.errorReported = true;
    console.error('[windshield] a frame failed; the loop goes on, further errors are not reported', error);
    this.message(`Rendering failed: ${error instanceof Error ? error.message : String(error)}`);
  }

  // --- GPU resources ------------------------------------------------------------------------

  private buildViews(): void {
    const renderer = this.renderer!;
    this.disposeViews();
    const url = this.options.microDropletUrl;
    const microDroplets = url === undefined ? {} : { url };
    this.main = new WindshieldRenderer(renderer, this.sim, { settings: this.settings, microDroplets });
    this.main.setBackground(this.shared);
    if (this.isSplit) {
      this.untreated = new WindshieldRenderer(renderer, this.twin, { settings: this.settings, microDroplets });
      this.untreated.setBackground(this.shared);
    }
    this.main.setSize(this.width, this.height);
    this.untreated?.setSize(this.width, this.height);
    this.fitFov();
  }

  private fitFov(): void {
    const fov = this.options.fov ?? 'fit';
    let degrees: number;
    if (fov === 'fit') {
      // the eye sits 0.5 m behind the glass centre (the renderer's default): leave 10 % of the
      // glass beyond each edge of the view, across and up the slope
      const aspect = this.width / Math.max(this.height, 1);
      const g = this.sim.glass;
      const up = (0.9 * 0.5 * g.height) / 0.5;
      const across = (0.9 * 0.5 * g.width) / 0.5;
      degrees = (2 * Math.atan(Math.min(up, across / aspect)) * 180) / Math.PI;
    } else degrees = fov;
    for (const view of [this.main, this.untreated]) if (view !== null && view.fov !== degrees) view.fov = degrees;
  }

  private disposeViews(): void {
    this.main?.dispose();
    this.untreated?.dispose();
    this.main = null;
    this.untreated = null;
  }

  private roadOptions(): { width: number; height: number; samples: number } {
    const ratio = this.renderer?.getPixelRatio() ?? 1;
    const max = this.options.roadMaxWidth ?? 1024;
    // the fitted field of view magnifies the picture about 1.5×: render it that much finer
    const width = Math.min(max, Math.max(256, Math.ceil((1.5 * this.width * ratio) / 64) * 64));
    return { width, height: width / 2, samples: width > 512 ? 4 : 2 };
  }

  private fitRoad(): void {
    const current = this.background?.current;
    if (current instanceof RoadSceneSource) {
      const { width, height } = this.roadOptions();
      current.setSize(width, height);
    }
  }

  /** A video behind the glass pauses with the simulation. */
  private syncVideo(): void {
    const current = this.background?.current as { video?: HTMLVideoElement } | undefined;
    const video = current?.video;
    if (!(video instanceof HTMLVideoElement)) return;
    if (this.isPaused) video.pause();
    else if (video.paused) void video.play().catch(() => {});
  }

  private readonly onVisibility = (): void => {
    if (document.visibilityState === 'hidden') this.block('hidden');
    else this.unblock('hidden');
  };

  private readonly onContextLost = (event: Event): void => {
    // keep the canvas restorable; the loop stops, and the simulation with it, until it is back
    event.preventDefault();
    this.block('context');
  };

  private readonly onContextRestored = (): void => {
    // three.js has re-initialised its state; every texture and target is uploaded again on use.
    // The renderers' own targets (trail map, normals) are rebuilt from scratch, the road redrawn.
    try {
      this.buildViews();
      const current = this.background?.current;
      if (current instanceof RoadSceneSource) current.invalidate();
      this.dirty = true;
    } catch (error) {
      this.reportError(error);
    }
    this.unblock('context');
  };
}
