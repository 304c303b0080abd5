/**
 * The windshield on one canvas, shared by the demo page and the <windshield-rain> element: the
 * simulation (and its untreated twin for the split view), the WebGL renderer, the background, the
 * requestAnimationFrame loop and its statistics, and the lifecycle: GPU resources come and go with
 * attach()/release(), observers with connect()/disconnect(), so the simulation outlives both.
 */
import { RoadSceneSource, createBackground, type BackgroundSource, type BackgroundSpec, type FallbackSwitch } from '../background';
import { backgroundSpecProblem } from '../background/fallback';
import { WindshieldRenderer, defaultWindshieldSettings, followCanvasSize, type WindshieldSettings } from '../render';
import type { DebugView, DropPass } from '../render';
import {
  GLASS_PRESETS,
  PARAM_NAMES,
  PARAM_SPECS,
  createSimulation,
  type GlassPresetName,
  type ParamName,
  type SetResult,
  type SimParams,
  type Simulation,
  type WaterBudget,
} from '../sim';
import { Vector2, WebGLRenderer, type Texture } from 'three';
import { backgroundFromUrl } from './backgroundUrl';
import { errorText, notANumber, show } from './describe';
import { glassLabel, glassParams, glassPresetOf } from './params';

/** The look settings a controller accepts by name, besides the simulation parameters. */
export const LOOK_SETTINGS = ['refractionContrast', 'brightness', 'mist', 'specular', 'debugView'] as const;
export type LookSetting = (typeof LOOK_SETTINGS)[number];
export const DEBUG_VIEWS: readonly DebugView[] = ['none', 'drops', 'trail', 'mist'];
/** Ranges of the numeric look settings (GUI sliders, validation). */
export const LOOK_RANGES = { refractionContrast: [0, 3], brightness: [0, 3] } as const;

// Parameters that differ between the two halves of the split view; everything else is mirrored.
const GLASS_ONLY = new Set<string>(['advancingAngle', 'recedingAngle', 'dropShape']);

const DEFAULT_CAPACITY = 16384;
/** Largest pool a player accepts (two of them: the glass and its twin). */
const MAX_CAPACITY = 1 << 20;
/** Most fixed steps one step() or advance() call takes (10 simulated minutes at 1/240 s). */
const MAX_STEPS_PER_CALL = 240 * 600;
/** A simulation warning that recurs while time runs is repeated at most this often, ms. */
const REPEAT_MS = 10_000;

const hasOwn = (object: object, key: string): boolean => Object.prototype.hasOwnProperty.call(object, key);
const isLook = (name: string): name is LookSetting => (LOOK_SETTINGS as readonly string[]).includes(name);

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
  /** How the renderer draws drops: 'lenses' (default) or 'normal-map' (see WindshieldRenderer's DropPass). */
  dropPass?: DropPass;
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
  /** Called after each drawn frame (overlays, stats readouts). An exception it throws is logged once; the loop goes on. */
  onFrame: ((player: WindshieldPlayer) => void) | null = null;
  /** Called on any change of a parameter, setting, split or pause state. An exception it throws is logged once. */
  onChange: ((name: string) => void) | null = null;

  private readonly message: (text: string) => void;
  private quiet = false;
  // the options, checked (a bad one is reported and its default used)
  private readonly pixelRatioCap: number;
  private readonly roadMaxWidth: number;
  private readonly fovOption: number | 'fit';
  private readonly dropPass: DropPass;
  private readonly microDropletUrl: string | null | undefined;
  // the last look settings known good: a field set directly to a bad value reverts to it
  private readonly goodSettings: WindshieldSettings;
  private handlerFailed = false;
  private callbackReported = false;
  // > 0 while the loop, step() or advance() moves the simulation on; when each warning was said then
  private stepping = 0;
  private readonly repeated = new Map<string, number>();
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
    if (typeof options !== 'object' || options === null) options = {};
    const handler = options.onMessage;
    // a handler that throws must not take set(), a fallback or the loop down with it
    this.message = (text) => {
      if (typeof handler !== 'function') {
        console.warn(`[windshield] ${text}`);
        return;
      }
      try {
        handler(text);
      } catch (error) {
        if (!this.handlerFailed) {
          this.handlerFailed = true;
          console.error('[windshield] the onMessage handler threw (logged once); its message was:', text, error);
        }
      }
    };
    if (handler !== undefined && typeof handler !== 'function') this.message(`onMessage: ${show(handler)} is not a function; messages go to the console.`);
    const warn = (text: string): void => {
      if (this.quiet) return;
      if (this.stepping > 0) {
        // while time runs, a warning that recurs every step (the same text, numbers aside) is
        // said once per REPEAT_MS, not 24 times a frame
        const key = text.replace(/-?\d+(?:\.\d+)?(?:e[-+]?\d+)?/gi, '#');
        const now = performance.now();
        const last = this.repeated.get(key);
        if (last !== undefined && now - last < REPEAT_MS) return;
        if (this.repeated.size >= 64) this.repeated.clear();
        this.repeated.set(key, now);
      }
      this.message(text);
    };

    const capacity = this.option('capacity', options.capacity, DEFAULT_CAPACITY, (v) => Number.isInteger(v) && (v as number) >= 1 && (v as number) <= MAX_CAPACITY, `a whole number of drops in [1, ${MAX_CAPACITY}]`);
    this.pixelRatioCap = this.option('maxPixelRatio', options.maxPixelRatio, 2, (v) => typeof v === 'number' && v > 0 && v <= 8, 'a number in (0, 8]');
    this.roadMaxWidth = this.option('roadMaxWidth', options.roadMaxWidth, 1024, (v) => typeof v === 'number' && v >= 16 && v <= 8192, 'a width in [16, 8192] px');
    this.fovOption = this.option<number | 'fit'>('fov', options.fov, 'fit', (v) => v === 'fit' || (typeof v === 'number' && v >= 1 && v <= 179), "'fit' or degrees in [1, 179]");
    this.dropPass = this.option<DropPass>('dropPass', options.dropPass, 'lenses', (v) => v === 'lenses' || v === 'normal-map', "'lenses' or 'normal-map'");
    this.microDropletUrl = this.option<string | null | undefined>('microDropletUrl', options.microDropletUrl, undefined, (v) => v === null || typeof v === 'string', 'an address or null');

    this.sim = createSimulation({}, { capacity, onWarning: warn });
    this.twin = createSimulation({}, { capacity, onWarning: () => {} });
    if (options.params !== undefined) this.applyParams(options.params);
    this.twin.setParams(glassParams('untreated'));
    this.settings = defaultWindshieldSettings();
    if (options.settings !== undefined) {
      if (typeof options.settings !== 'object' || options.settings === null) this.message(`settings: ${show(options.settings)} is not an object of look settings; using the defaults.`);
      else {
        for (const [name, value] of Object.entries(options.settings)) {
          if (!isLook(name)) this.message(`settings: unknown look setting ${show(name)} (use ${LOOK_SETTINGS.join(', ')}).`);
          else {
            const result = this.setLook(name, value);
            if (!result.ok) this.message(result.message);
          }
        }
      }
    }
    this.goodSettings = { ...this.settings };
    this.isSplit = this.option('split', options.split, false, (v) => typeof v === 'boolean', 'true or false');
    this.isPaused = this.option('paused', options.paused, false, (v) => typeof v === 'boolean', 'true or false');
    this.backgroundSpec = options.background === undefined ? { kind: 'road' } : this.checkBackground(options.background);
  }

  /** An option's value, or `fallback` (reported) when `valid` rejects it; undefined gives `fallback` quietly. */
  private option<T>(name: string, value: unknown, fallback: T, valid: (value: unknown) => boolean, expected: string): T {
    if (value === undefined) return fallback;
    if ((typeof value !== 'number' || Number.isFinite(value)) && valid(value)) return value as T;
    this.message(`${name}: ${show(value)} is not ${expected}; using ${show(fallback)}.`);
    return fallback;
  }

  /** Reports `text` to the user through onMessage (or the console): what the player itself says. */
  report(text: string): void {
    this.message(text);
  }

  /**
   * Runs `fn` with the rejections of set() held back (a panel's intermediate keystrokes: only the
   * value finally entered deserves a message).
   */
  quietly<T>(fn: () => T): T {
    const was = this.quiet;
    this.quiet = true;
    try {
      return fn();
    } finally {
      this.quiet = was;
    }
  }

  private say(text: string): void {
    if (!this.quiet) this.message(text);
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
    if (typeof name !== 'string') {
      result = { ok: false, message: `set: the name must be a string, not ${show(name)}` };
      this.say(result.message);
      return result;
    }
    if (name === 'glass' || isLook(name)) {
      result = name === 'glass' ? this.setGlass(value) : this.setLook(name, value);
      if (!result.ok) this.say(result.message);
    } else {
      const problem = this.paramProblem(name, value);
      if (problem !== null) {
        this.say(problem);
        return { ok: false, message: problem };
      }
      result = this.sim.set(name, value);
      if (result.ok && !GLASS_ONLY.has(name)) this.twin.set(name, value);
    }
    if (result.ok) {
      if (isLook(name)) (this.goodSettings as unknown as Record<string, unknown>)[name] = value;
      this.dirty = true;
      this.changed(name);
    }
    return result;
  }

  /**
   * What the simulation would misreport about `value` for `name`: an unknown name (with the name
   * meant, when only the case differs), or a value of the wrong type (the simulation prints
   * String(value), so "12" would read as 12). Null when the simulation can judge it.
   */
  private paramProblem(name: string, value: unknown): string | null {
    if (!hasOwn(PARAM_SPECS, name)) {
      const lower = name.toLowerCase();
      const meant = [...PARAM_NAMES, ...LOOK_SETTINGS, 'glass'].find((known) => known.toLowerCase() === lower);
      return meant !== undefined
        ? `${name}: unknown setting (did you mean "${meant}"?)`
        : `${show(name)} is not a setting: use a parameter name (rainRate, carSpeed, crosswind, wiperMode, …), glass, or ${LOOK_SETTINGS.join(', ')}`;
    }
    const spec = PARAM_SPECS[name as ParamName];
    const keeping = `keeping ${JSON.stringify(this.sim.params[name as ParamName])}`;
    if (spec.kind === 'number' && typeof value !== 'number') return `${name}: ${notANumber(value)}; ${keeping}`;
    if (spec.kind === 'choice' && typeof value !== 'string') return `${name}: ${show(value)} is not one of ${spec.options.join(', ')}; ${keeping}`;
    return null;
  }

  /** onChange, which must not break the setter that calls it. */
  private changed(name: string): void {
    try {
      this.onChange?.(name);
    } catch (error) {
      this.reportCallback('onChange', error);
    }
  }

  private reportCallback(name: string, error: unknown): void {
    if (this.callbackReported) return;
    this.callbackReported = true;
    console.error(`[windshield] the ${name} callback threw (logged once)`, error);
  }

  /** Sets several simulation parameters whatever order the cross rules need; returns each result. */
  applyParams(values: Partial<SimParams> | Record<string, unknown>): Record<string, SetResult> {
    if (typeof values !== 'object' || values === null || Array.isArray(values)) {
      this.message(`setParams: expected an object of parameter values such as { rainRate: 20 }, not ${show(values)}; nothing changed`);
      return {};
    }
    const results: Record<string, SetResult> = {};
    const checked: Record<string, unknown> = {};
    for (const name of Object.keys(values)) {
      const value = (values as Record<string, unknown>)[name];
      const problem = this.paramProblem(name, value);
      if (problem === null) checked[name] = value;
      else {
        results[name] = { ok: false, message: problem };
        this.message(problem);
      }
    }
    Object.assign(results, this.sim.setParams(checked));
    const mirrored: Record<string, unknown> = {};
    for (const name of Object.keys(results)) {
      if (results[name].ok && !GLASS_ONLY.has(name)) mirrored[name] = this.sim.params[name as keyof SimParams];
    }
    this.twin.setParams(mirrored);
    this.dirty = true;
    this.changed('params');
    return results;
  }

  /** A parameter or look setting by name (undefined for an unknown name). */
  get(name: string): unknown {
    if (typeof name !== 'string') return undefined;
    if (isLook(name)) return this.settings[name];
    if (name === 'glass') return glassPresetOf(this.sim.params) ?? 'custom';
    return hasOwn(PARAM_SPECS, name) ? this.sim.params[name as ParamName] : undefined;
  }

  /** A glass preset by name, in any case and with spaces around it ("FAS", " ods "). */
  private setGlass(value: unknown): SetResult {
    const key = typeof value === 'string' ? value.trim().toLowerCase() : '';
    if (!hasOwn(GLASS_PRESETS, key)) {
      const current = glassPresetOf(this.sim.params) ?? 'the custom angles';
      return { ok: false, message: `glass: ${show(value)} is not one of ${Object.keys(GLASS_PRESETS).join(', ')}; keeping ${current}` };
    }
    const results = this.sim.setParams(glassParams(key as GlassPresetName));
    const failed = Object.values(results).find((r) => !r.ok);
    return failed ?? { ok: true };
  }

  private setLook(name: LookSetting, value: unknown): SetResult {
    const s = this.settings;
    switch (name) {
      case 'mist':
      case 'specular':
        if (typeof value !== 'boolean') return { ok: false, message: `${name}: ${show(value)} is not true or false; keeping ${s[name]}` };
        s[name] = value;
        return { ok: true };
      case 'debugView':
        if (typeof value !== 'string' || !(DEBUG_VIEWS as readonly string[]).includes(value)) {
          return { ok: false, message: `debugView: ${show(value)} is not one of ${DEBUG_VIEWS.join(', ')}; keeping ${show(s.debugView)}` };
        }
        s.debugView = value as DebugView;
        return { ok: true };
      default: {
        const [min, max] = LOOK_RANGES[name];
        const keeping = `keeping ${s[name]}`;
        if (typeof value !== 'number') return { ok: false, message: `${name}: ${notANumber(value)}; ${keeping}` };
        if (!Number.isFinite(value)) return { ok: false, message: `${name}: ${value} is not a finite number; ${keeping}` };
        if (value < min || value > max) return { ok: false, message: `${name}: ${value} is outside [${min}, ${max}]; ${keeping}` };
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
    if (typeof paused !== 'boolean') {
      this.message(`paused: ${show(paused)} is not true or false; keeping ${this.isPaused}`);
      return;
    }
    if (paused === this.isPaused) return;
    this.isPaused = paused;
    this.lastTime = -1;
    this.dirty = true;
    this.syncVideo();
    this.changed('paused');
  }

  pause(): void {
    this.paused = true;
  }

  resume(): void {
    this.paused = false;
  }

  /** Advances `count` fixed steps at once (both halves in the split view), paused or not. */
  step(count = 1): void {
    const n = this.stepCount('step', count);
    this.stepping++;
    try {
      for (let i = 0; i < n; i++) {
        this.sim.step();
        if (this.isSplit) this.twin.step();
      }
    } finally {
      this.stepping--;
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
    if (typeof split !== 'boolean') {
      this.message(`split: ${show(split)} is not true or false; keeping ${this.isSplit}`);
      return;
    }
    if (split === this.isSplit) return;
    this.isSplit = split;
    if (split) {
      const mirrored: Record<string, unknown> = {};
      for (const name of PARAM_NAMES) if (!GLASS_ONLY.has(name)) mirrored[name] = this.sim.params[name];
      this.twin.setParams(mirrored);
      this.reset();
    }
    if (this.renderer !== null) this.buildViews();
    this.dirty = true;
    this.changed('split');
  }

  /**
   * Shows a video, image, webcam or canvas behind the glass (a string is read as by
   * backgroundFromUrl); a malformed spec or a failure falls back to the road, with a message.
   */
  setBackground(spec: BackgroundSpec | string): void {
    const request = this.checkBackground(spec);
    this.backgroundSpec = request;
    if (this.background !== null) {
      this.background.show(request);
      this.fitRoad();
      this.syncVideo();
    }
    this.dirty = true;
    this.changed('background');
  }

  /** `spec` if it can be tried; else the road scene, with a message. */
  private checkBackground(spec: unknown): BackgroundSpec {
    const request = typeof spec === 'string' ? backgroundFromUrl(spec) : spec;
    const problem = backgroundSpecProblem(request);
    if (problem === null) return request as BackgroundSpec;
    this.message(`${problem} Showing the road scene instead.`);
    return { kind: 'road' };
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
    if (!(canvas instanceof HTMLCanvasElement)) {
      this.message(`attach: ${show(canvas)} is not a canvas element; nothing is drawn.`);
      return;
    }
    try {
      this.canvas = canvas;
      const renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false, powerPreference: 'high-performance' });
      renderer.setPixelRatio(Math.min(globalThis.devicePixelRatio || 1, this.pixelRatioCap));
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
    } catch (error) {
      // no WebGL2 (or a GPU that fails us): undo what was made; the simulation stays as it is
      if (this.renderer !== null) this.release();
      this.canvas = null;
      this.message(`The windshield cannot be drawn here: WebGL2 is unavailable or failed (${errorText(error)}).`);
      return;
    }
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
    this.stopResize = followCanvasSize(canvas, renderer, this, { maxPixelRatio: this.pixelRatioCap });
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
    if (typeof frameSeconds !== 'number' || !Number.isFinite(frameSeconds) || frameSeconds <= 0) {
      this.message(`advance: the frame length ${show(frameSeconds)} is not a positive number of seconds; nothing done`);
      return;
    }
    if (typeof seconds !== 'number' || !Number.isFinite(seconds) || seconds < 0) {
      this.message(`advance: ${show(seconds)} is not a finite number of seconds ≥ 0; nothing done`);
      return;
    }
    const perFrame = Math.max(1, Math.round(frameSeconds / dt));
    let remaining = this.stepCount('advance', Math.round(seconds / dt));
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
    if (typeof dt !== 'number' || !Number.isFinite(dt) || dt < 0) {
      this.message(`renderNow: ${show(dt)} is not a finite number of seconds ≥ 0; drawing the same instant`);
      dt = 0;
    }
    this.draw(dt);
  }

  /** A count of fixed steps from a caller: a whole number, at most MAX_STEPS_PER_CALL; 0 (reported) if unusable. */
  private stepCount(what: string, count: unknown): number {
    if (typeof count !== 'number' || !Number.isFinite(count) || count < 0) {
      this.message(`${what}: ${show(count)} is not a finite number of steps ≥ 0; nothing done`);
      return 0;
    }
    const n = Math.floor(count);
    if (n > MAX_STEPS_PER_CALL) {
      this.message(`${what}: ${n} steps is more than ${MAX_STEPS_PER_CALL} at once; taking ${MAX_STEPS_PER_CALL}`);
      return MAX_STEPS_PER_CALL;
    }
    return n;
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
      let steps = 0;
      this.stepping++;
      try {
        steps = this.sim.update(dt);
        if (this.isSplit) this.twin.update(dt);
      } finally {
        this.stepping--;
      }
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
    if (this.onFrame !== null) {
      try {
        this.onFrame(this);
      } catch (error) {
        this.reportCallback('onFrame', error);
      }
    }
  }

  /** Renders both halves (or the one) after `dt` simulated seconds. */
  private draw(dt: number): void {
    const renderer = this.renderer;
    const main = this.main;
    if (renderer === null || main === null || this.blockers.has('context') || renderer.getContext().isContextLost()) return;
    const t0 = performance.now();
    this.checkSettings();
    this.copySettings(main);
    try {
      // a failing video or image falls back to the road inside; should the road itself fail, the
      // glass is still drawn (over its last picture) and the error reported once
      this.background?.update(renderer, dt, this.sim.params.carSpeed / 3.6);
    } catch (error) {
      this.reportError(error);
    }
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

  /**
   * `settings` may be changed directly (a GUI bound to it, a script): a field set to a bad value
   * since the last frame reverts to the last good one, with one message. Compares only, no
   * allocation, while nothing changed.
   */
  private checkSettings(): void {
    const s = this.settings;
    const good = this.goodSettings;
    if (s.refractionContrast !== good.refractionContrast) this.checkSetting('refractionContrast');
    if (s.brightness !== good.brightness) this.checkSetting('brightness');
    if (s.mist !== good.mist) this.checkSetting('mist');
    if (s.specular !== good.specular) this.checkSetting('specular');
    if (s.debugView !== good.debugView) this.checkSetting('debugView');
  }

  private checkSetting(name: LookSetting): void {
    const s = this.settings as unknown as Record<string, unknown>;
    const good = this.goodSettings as unknown as Record<string, unknown>;
    const value = s[name];
    s[name] = good[name];
    const result = this.setLook(name, value);
    if (result.ok) good[name] = value;
    else this.message(result.message);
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
    this.message(`Rendering failed: ${errorText(error)}.`);
  }

  // --- GPU resources ------------------------------------------------------------------------

  private buildViews(): void {
    const renderer = this.renderer!;
    this.disposeViews();
    const url = this.microDropletUrl;
    const microDroplets = url === undefined ? {} : { url };
    this.main = new WindshieldRenderer(renderer, this.sim, { settings: this.settings, microDroplets, dropPass: this.dropPass });
    this.main.setBackground(this.shared);
    if (this.isSplit) {
      this.untreated = new WindshieldRenderer(renderer, this.twin, { settings: this.settings, microDroplets, dropPass: this.dropPass });
      this.untreated.setBackground(this.shared);
    }
    this.main.setSize(this.width, this.height);
    this.untreated?.setSize(this.width, this.height);
    this.fitFov();
  }

  private fitFov(): void {
    const fov = this.fovOption;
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
    const max = this.roadMaxWidth;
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
