/**
 * The windshield on one canvas, shared by the demo page and the <windshield-rain> element: the
 * requestAnimationFrame loop and its statistics, and the lifecycle: GPU resources come and go with
 * attach()/release(), observers with connect()/disconnect(), so the simulation outlives both.
 * What it runs lives beside it: the two glasses of the split view (twin.ts) and their renderers
 * (views.ts), what a name set goes to (values.ts), the background and its clock (backdrop.ts), the
 * look (render/settings.ts), the options (playerOptions.ts), where messages go (messages.ts), what
 * stops the loop (loopGate.ts) and its figures (frameStats.ts).
 */
import type { WebGLRenderer } from 'three';
import type { BackgroundSpec, FallbackSwitch } from '../background';
import { Look, followCanvasSize, type WindshieldSettings } from '../render';
import type { SetResult, SimParams, Simulation } from '../sim';
import { describeValue, errorText } from '../sim/describe';
import { Backdrop, type RoadSize } from './backdrop';
import { FrameStats, type PlayerStats } from './frameStats';
import { LoopGate } from './loopGate';
import { Messages } from './messages';
import { MAX_SETTLE, checkOptions, messageHandler, type CheckedOptions, type PlayerOptions } from './playerOptions';
import { SceneTraffic } from './sceneTraffic';
import { SplitTwin } from './twin';
import { acquireRenderer, fitRenderer, releaseRenderer } from './sharedRenderer';
import { SceneValues } from './values';
import { SplitViews } from './views';

export type { PlayerOptions } from './playerOptions';
export type { PlayerStats } from './frameStats';

/** Most fixed steps one step() or advance() call takes (10 simulated minutes at 1/240 s). */
const MAX_STEPS_PER_CALL = 240 * 600;
/** Simulated seconds between trail-map passes while settling (the drops' paths are drawn as straight capsules this long). */
const SETTLE_FRAME = 1 / 10;
/** Simulated seconds at the end of settling that run the trail map's passes (several of its memory times in the default scene). */
const SETTLE_TRAIL = 6;
/** Simulated seconds between the trail map's refill passes while settling (full-map passes; the drops' paths still every SETTLE_FRAME). */
const SETTLE_REFILL = 0.5;
/** Wall-clock milliseconds of settling one animation frame may take before it yields to the page. */
const SETTLE_SLICE_MS = 40;
/** Most frames one advance() call draws; more are merged into longer frames (the steps stay the same). */
export const MAX_DRAWS_PER_CALL = 120;
/**
 * Animation frames a lost context may go without its webglcontextlost event before it is taken
 * for dead (a canvas whose document went away, such as a removed iframe's) and replaced.
 */
const DEAD_CONTEXT_FRAMES = 30;

/**
 * Runs a windshield on a canvas. Create it, attach() a canvas (joins the page's one WebGL renderer,
 * see sharedRenderer.ts: each frame is drawn there and copied onto the canvas), connect() to start
 * the observers (resize, visibility, off-screen), and release() to free the GPU resources.
 * The simulations survive release(): attaching again resumes the same drops.
 */
export class WindshieldPlayer {
  /** The simulation of the glass in force (the right half of the split view). */
  readonly sim: Simulation;
  /** The same rain on untreated glass: the left half of the split view (stepped only then). */
  readonly twin: Simulation;
  /** The look; change fields directly (a bad value goes back to the last good one, with a message), or through set(). */
  readonly settings: WindshieldSettings;
  /** Called after each drawn frame (overlays, stats readouts). An exception it throws is logged once; the loop goes on. */
  onFrame: ((player: WindshieldPlayer) => void) | null = null;
  /** Called on any change of a parameter, setting, split or pause state. An exception it throws is logged once. */
  onChange: ((name: string) => void) | null = null;
  /** Called after the player replaced a canvas whose context died without a webglcontextlost event. */
  onCanvasReplaced: ((canvas: HTMLCanvasElement) => void) | null = null;

  private readonly messages: Messages;
  private readonly options: CheckedOptions;
  private readonly glasses: SplitTwin;
  private readonly look: Look;
  private readonly values: SceneValues;
  private readonly backdrop: Backdrop;
  /** The road scene's car ahead as the glasses' traffic spray (sceneTraffic.ts). */
  private readonly traffic = new SceneTraffic();
  private readonly gate: LoopGate;
  private callbackReported = false;
  private isPaused: boolean;
  private disposed = false;
  private lostFrames = 0;

  private canvas: HTMLCanvasElement | null = null;
  /** The canvas's 2D context: each frame is copied there from the shared renderer. */
  private surface: CanvasRenderingContext2D | null = null;
  private renderer: WebGLRenderer | null = null;
  /** Drawing-buffer pixels per CSS pixel of this canvas (devicePixelRatio, capped). */
  private pixelRatio = 1;
  private views: SplitViews | null = null;
  private stopResize: (() => void) | null = null;

  private lastTime = -1;
  private dirty = true;
  /** Fixed steps of settling left (see settle()); -1 while a settle is due but not yet begun. */
  private settleSteps = -1;
  /** Wall-clock time (performance.now(), ms) the settle under way began. */
  private settleBegan = 0;
  private errorReported = false;
  // a map that does not load is said once (its message names the address), not once per renderer or rebuild
  private mapFailureSaid = '';
  private width = 1;
  private height = 1;

  private readonly loopStats = new FrameStats();

  constructor(options: PlayerOptions = {}) {
    this.messages = new Messages(messageHandler(options));
    const say = (text: string): void => this.messages.say(text);
    const checked = checkOptions(options, say);
    this.options = checked;
    this.glasses = new SplitTwin(checked.capacity, (text) => this.messages.warn(text), checked.split);
    this.sim = this.glasses.sim;
    this.twin = this.glasses.twin;
    this.look = new Look(checked.settings as Partial<WindshieldSettings> | undefined, say);
    this.settings = this.look.settings;
    this.values = new SceneValues(this.glasses, this.look, this.messages);
    if (checked.params !== undefined) this.values.setParams(checked.params);
    this.isPaused = checked.paused;
    if (checked.settle <= 0) this.settleSteps = 0;
    this.backdrop = new Backdrop(checked.background, say);
    this.gate = new LoopGate(
      (time) => {
        try {
          this.tick(time);
        } catch (error) {
          this.reportError(error);
        }
      },
      () => (this.lastTime = -1),
    );
  }

  /** Reports `text` to the user through onMessage (or the console): what the player itself says. */
  report(text: string): void {
    this.messages.say(text);
  }

  /**
   * Runs `fn` with the rejections of set() held back (a panel's intermediate keystrokes: only the
   * value finally entered deserves a message).
   */
  quietly<T>(fn: () => T): T {
    return this.messages.quietly(fn);
  }

  // --- parameters ---------------------------------------------------------------------------

  /** The parameters in force. */
  get params(): Readonly<SimParams> {
    return this.sim.params;
  }

  /**
   * Sets a simulation parameter (see PARAM_SPECS), a look setting (see LOOK_SPECS), or `glass`
   * to a preset name. A rejected value is reported through onMessage and the value in force is kept.
   */
  set(name: string, value: unknown): SetResult {
    const result = this.values.set(name, value);
    if (result.ok) this.changedBy(name);
    return result;
  }

  /** Sets several simulation parameters as one batch (the cross rules judge it as a whole); returns each result. */
  applyParams(values: Partial<SimParams> | Record<string, unknown>): Record<string, SetResult> {
    const results = this.values.setParams(values);
    this.changedBy('params');
    return results;
  }

  /** A parameter or look setting by name (undefined for an unknown name). */
  get(name: string): unknown {
    return this.values.get(name);
  }

  private changedBy(name: string): void {
    this.dirty = true;
    this.changed(name);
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

  /** Labels of the two halves of the split view. */
  splitLabels(): { left: string; right: string } {
    return this.glasses.labels();
  }

  // --- state --------------------------------------------------------------------------------

  get paused(): boolean {
    return this.isPaused;
  }

  set paused(paused: boolean) {
    if (typeof paused !== 'boolean') {
      this.messages.say(`paused: ${describeValue(paused)} is not true or false; keeping ${this.isPaused}`);
      return;
    }
    if (paused === this.isPaused) return;
    this.isPaused = paused;
    this.lastTime = -1;
    this.dirty = true;
    this.backdrop.syncVideo(paused);
    this.changed('paused');
  }

  pause(): void {
    this.paused = true;
  }

  resume(): void {
    this.paused = false;
  }

  /**
   * Advances `count` fixed steps at once (both halves in the split view), paused or not. A glass
   * stepped this way before it has settled is taken as the caller's: it is not settled any more.
   */
  step(count = 1): void {
    const n = this.stepCount('step', count);
    this.settleSteps = 0;
    this.messages.beginRun();
    try {
      this.glasses.step(n);
    } finally {
      this.messages.endRun();
    }
    this.dirty = true;
  }

  /** Empties both glasses and restarts the rain's random stream; the next frame shows them settled again. */
  reset(): void {
    this.glasses.reset();
    this.views?.resetTrail();
    this.resettle();
    this.dirty = true;
  }

  /** The `settle` option in force, simulated seconds. */
  get settleSeconds(): number {
    return this.options.settle;
  }

  /**
   * Sets the `settle` option. A settle not yet begun takes the new value, 0 ends one under way
   * (the glass is shown as it is), and the next fresh glass (reset(), preset(), the split view
   * turned on) settles this long. A value that is not seconds in [0, 600] is reported and ignored.
   */
  setSettle(seconds: unknown): void {
    if (typeof seconds !== 'number' || !Number.isFinite(seconds) || seconds < 0 || seconds > MAX_SETTLE) {
      this.messages.say(`settle: ${describeValue(seconds)} is not simulated seconds in [0, ${MAX_SETTLE}]; keeping ${this.options.settle}`);
      return;
    }
    this.options.settle = seconds;
    if (seconds === 0) this.settleSteps = 0;
    else if (this.settleSteps === -1 || (this.settleSteps === 0 && this.sim.time === 0 && this.loopStats.frames === 0)) this.settleSteps = -1;
  }

  /** True until a fresh (or reset) glass has been rained on for the `settle` option's seconds. */
  get settling(): boolean {
    return this.settleSteps !== 0;
  }

  private resettle(): void {
    this.settleSteps = this.options.settle > 0 ? -1 : 0;
  }

  /**
   * Rains on a fresh glass for the `settle` option's simulated seconds before anything of it is
   * shown, without drawing the glass. The trail map forgets its past within a few seconds (rain
   * refills it, drops clear it), so only the last SETTLE_TRAIL seconds run its passes (the running
   * product's own, every SETTLE_FRAME); before them the simulation alone steps, sampling how fast
   * its moving drops clear the mist over the SETTLE_TRAIL seconds before, and the trail map starts
   * from the steady density that gives (TrailMap.prime). Stops after `budgetMs` of wall-clock time
   * (the loop goes on in the next animation frame); returns true once settled. Needs the
   * renderers: false while detached.
   */
  private settle(budgetMs: number): boolean {
    if (this.settleSteps === 0) return true;
    const views = this.views;
    const renderer = this.renderer;
    if (views === null || renderer === null || renderer.getContext().isContextLost()) return false;
    const dt = this.sim.params.timeStep;
    const perFrame = Math.max(1, Math.round(SETTLE_FRAME / dt));
    const trailSteps = Math.round(SETTLE_TRAIL / dt);
    // the glass settles under the spray of the road's car ahead, as it will run (draw() feeds it later)
    this.traffic.feed(this.backdrop.current?.current, this.sim, this.glasses.split ? this.twin : null);
    const t0 = performance.now();
    if (this.settleSteps < 0) {
      this.settleSteps = Math.min(MAX_STEPS_PER_CALL, Math.max(1, Math.round(this.options.settle / dt)));
      this.settleBegan = t0;
    }
    this.messages.beginRun();
    try {
      while (this.settleSteps > 0) {
        const rainOnly = this.settleSteps > trailSteps;
        const n = Math.min(perFrame, rainOnly ? this.settleSteps - trailSteps : this.settleSteps);
        this.glasses.step(n);
        this.settleSteps -= n;
        if (rainOnly) {
          if (this.settleSteps <= 2 * trailSteps) views.sampleSweep();
          if (this.settleSteps === trailSteps) views.primeTrail();
        } else {
          views.updateTrail(n * dt, SETTLE_REFILL);
        }
        if (performance.now() - t0 >= budgetMs) break;
      }
    } finally {
      this.messages.endRun();
    }
    const budget = this.options.settleBudget;
    if (this.settleSteps > 0 && budgetMs !== Infinity && budget > 0 && performance.now() - this.settleBegan >= budget) {
      // out of start-up time (a slow machine): show the glass as it is, its trail map at the
      // steady density of the drops so far rather than fresh mist
      if (this.settleSteps > trailSteps) {
        views.sampleSweep();
        views.primeTrail();
      }
      this.settleSteps = 0;
    }
    this.dirty = true;
    return this.settleSteps === 0;
  }

  get split(): boolean {
    return this.glasses.split;
  }

  /**
   * Shows untreated glass on the left half and the glass in force on the right, under the same
   * rain and speed. Turning it on resets both glasses so the halves start alike.
   */
  setSplit(split: boolean): void {
    if (typeof split !== 'boolean') {
      this.messages.say(`split: ${describeValue(split)} is not true or false; keeping ${this.split}`);
      return;
    }
    if (split === this.split) return;
    this.glasses.setSplit(split);
    if (split) this.resettle(); // turning it on empties both glasses
    if (this.renderer !== null) this.buildViews();
    this.dirty = true;
    this.changed('split');
  }

  /**
   * The micro-droplet map's address (undefined: the map shipped with the package; null: none, the
   * glass has no mist layer). The map in use stays until the new one has loaded; one that does not
   * load is reported once through onMessage.
   */
  setMicroDropletUrl(url: string | null | undefined): void {
    if (url !== undefined && url !== null && typeof url !== 'string') {
      this.messages.say(`microDropletUrl: ${describeValue(url)} is not an address or null; keeping the map in use`);
      return;
    }
    if (url === this.options.microDropletUrl) return;
    this.options.microDropletUrl = url;
    this.views?.setMicroDropletUrl(url);
  }

  /**
   * Shows a video, image, webcam or canvas behind the glass (a string is read as by
   * backgroundFromUrl); a malformed spec or a failure falls back to the road, with a message.
   */
  setBackground(spec: BackgroundSpec | string): void {
    this.backdrop.show(spec, this.roadSize(), this.isPaused);
    this.dirty = true;
    this.changed('background');
  }

  /** What was asked to be shown behind the glass (the road may stand in for it after a failure). */
  get backgroundRequest(): BackgroundSpec {
    return this.backdrop.request;
  }

  /** The background shown (null while no canvas is attached). */
  get backgroundSource(): FallbackSwitch | null {
    return this.backdrop.current;
  }

  /** The WebGL renderer, shared by every windshield on the page (null while no canvas is attached). */
  get webgl(): WebGLRenderer | null {
    return this.renderer;
  }

  /** The canvas the windshield is shown on (null while none is attached). */
  get canvasElement(): HTMLCanvasElement | null {
    return this.canvas;
  }

  /** Marks the picture as stale, so a paused player redraws it (after changing `settings` directly). */
  invalidate(): void {
    this.dirty = true;
  }

  stats(): PlayerStats {
    return {
      fps: this.loopStats.fps,
      drops: this.sim.pool.count,
      twinDrops: this.split ? this.twin.pool.count : 0,
      simMs: this.loopStats.simMs,
      renderMs: this.loopStats.renderMs,
      frames: this.loopStats.frames,
      time: this.sim.time,
      budget: { ...this.sim.budget },
      twinBudget: { ...this.twin.budget },
    };
  }

  /** True while the loop runs (attached, connected, visible, context alive). */
  get running(): boolean {
    return this.gate.open;
  }

  // --- lifecycle ----------------------------------------------------------------------------

  /** Joins the page's WebGL renderer and creates the windshield renderers and the background for `canvas`. */
  attach(canvas: HTMLCanvasElement): void {
    if (this.disposed) {
      this.messages.say('attach: this windshield was disposed; nothing is drawn.');
      return;
    }
    if (this.renderer !== null) {
      if (this.canvas === canvas) return;
      this.release();
    }
    if (!(canvas instanceof HTMLCanvasElement)) {
      this.messages.say(`attach: ${describeValue(canvas)} is not a canvas element; nothing is drawn.`);
      return;
    }
    try {
      const surface = canvas.getContext('2d', { alpha: false });
      if (surface === null) throw new Error('the canvas gives no 2D context to show the WebGL picture in; it may hold another context already');
      this.canvas = canvas;
      this.surface = surface;
      this.pixelRatio = Math.min(globalThis.devicePixelRatio || 1, this.options.maxPixelRatio);
      const renderer = acquireRenderer(this, this.onRendererReplaced);
      this.renderer = renderer;
      renderer.domElement.addEventListener('webglcontextlost', this.onContextLost);
      renderer.domElement.addEventListener('webglcontextrestored', this.onContextRestored);
      // joining while the page's context is lost: wait for its restore with the others
      if (renderer.getContext().isContextLost()) this.gate.block('context');
      this.backdrop.attach(this.roadSize(), (text) => {
        this.dirty = true;
        this.messages.say(text);
      });
      this.buildViews();
    } catch (error) {
      // no WebGL2 (or a GPU that fails us): undo what was made; the simulation stays as it is
      if (this.renderer !== null) this.release();
      this.canvas = null;
      this.surface = null;
      this.messages.say(`The windshield cannot be drawn here: WebGL2 is unavailable or failed (${errorText(error)}).`);
      return;
    }
    this.backdrop.syncVideo(this.isPaused);
    this.dirty = true;
    this.gate.unblock('detached');
  }

  /**
   * Frees every GPU resource this windshield made and leaves the page's renderer (the last one
   * to leave frees it and its context). The simulations stay.
   */
  release(): void {
    this.gate.block('detached');
    const renderer = this.renderer;
    if (renderer === null) return;
    this.disconnect();
    this.disposeViews();
    this.backdrop.release();
    renderer.domElement.removeEventListener('webglcontextlost', this.onContextLost);
    renderer.domElement.removeEventListener('webglcontextrestored', this.onContextRestored);
    releaseRenderer(this);
    this.renderer = null;
    this.canvas = null;
    this.surface = null;
    this.gate.clear('context');
  }

  /**
   * Starts the observers: the canvas follows its box (ResizeObserver), and the loop stops while the
   * canvas is off-screen (IntersectionObserver) or the tab is hidden. attach() first.
   */
  connect(): void {
    const canvas = this.canvas;
    const renderer = this.renderer;
    if (canvas === null || renderer === null || this.stopResize !== null) return;
    const ratio = { setPixelRatio: (r: number) => (this.pixelRatio = r) };
    this.stopResize = followCanvasSize(canvas, ratio, this, { maxPixelRatio: this.options.maxPixelRatio });
    this.gate.observe(canvas);
    this.gate.unblock('disconnected');
  }

  /** Stops the observers and the loop (the GPU resources stay until release()). */
  disconnect(): void {
    this.gate.block('disconnected');
    if (this.stopResize === null) return;
    this.stopResize();
    this.stopResize = null;
    this.gate.unobserve();
  }

  /** release() and stop for good: attach() does nothing afterwards. */
  dispose(): void {
    this.release();
    this.disposed = true;
    this.onFrame = null;
    this.onChange = null;
    this.onCanvasReplaced = null;
  }

  /** Sizes the drawing buffer and the screen-space targets, CSS pixels (followCanvasSize calls it). */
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
    this.backdrop.fitRoad(this.roadSize());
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
      this.messages.say(`advance: the frame length ${describeValue(frameSeconds)} is not a positive number of seconds; nothing done`);
      return;
    }
    if (typeof seconds !== 'number' || !Number.isFinite(seconds) || seconds < 0) {
      this.messages.say(`advance: ${describeValue(seconds)} is not a finite number of seconds ≥ 0; nothing done`);
      return;
    }
    let perFrame = Math.max(1, Math.round(frameSeconds / dt));
    let remaining = this.stepCount('advance', Math.round(seconds / dt));
    this.settle(Infinity);
    if (Math.ceil(remaining / perFrame) > MAX_DRAWS_PER_CALL) {
      perFrame = Math.ceil(remaining / MAX_DRAWS_PER_CALL);
      this.messages.say(`advance: drawing ${MAX_DRAWS_PER_CALL} frames of ${+(perFrame * dt).toPrecision(3)} s instead of more, shorter ones (at most ${MAX_DRAWS_PER_CALL} a call); the simulation takes every step`);
    }
    while (remaining > 0) {
      const n = Math.min(perFrame, remaining);
      this.step(n);
      this.draw(n * dt);
      this.frameDrawn();
      remaining -= n;
    }
  }

  /**
   * Draws one frame now, `dt` seconds after the last (0 redraws the same instant), whatever the
   * loop is doing; for tests and screenshots.
   */
  renderNow(dt = 0): void {
    if (typeof dt !== 'number' || !Number.isFinite(dt) || dt < 0) {
      this.messages.say(`renderNow: ${describeValue(dt)} is not a finite number of seconds ≥ 0; drawing the same instant`);
      dt = 0;
    }
    this.settle(Infinity);
    this.draw(dt);
    this.frameDrawn();
  }

  /** A count of fixed steps from a caller: a whole number, at most MAX_STEPS_PER_CALL; 0 (reported) if unusable. */
  private stepCount(what: string, count: unknown): number {
    if (typeof count !== 'number' || !Number.isFinite(count) || count < 0) {
      this.messages.say(`${what}: ${describeValue(count)} is not a finite number of steps ≥ 0; nothing done`);
      return 0;
    }
    const n = Math.floor(count);
    if (n > MAX_STEPS_PER_CALL) {
      this.messages.say(`${what}: ${n} steps is more than ${MAX_STEPS_PER_CALL} at once; taking ${MAX_STEPS_PER_CALL}`);
      return MAX_STEPS_PER_CALL;
    }
    return n;
  }

  // --- loop ---------------------------------------------------------------------------------

  private tick(time: number): void {
    if (this.contextDied()) return;
    const dt = this.lastTime < 0 ? 0 : Math.max(0, (time - this.lastTime) / 1000);
    this.lastTime = time;
    this.loopStats.tick(time);
    // nothing of a fresh glass is shown before it has settled (the canvas keeps what it had)
    if (!this.settle(SETTLE_SLICE_MS)) return;

    let simulated = 0;
    if (!this.isPaused) {
      const t0 = performance.now();
      let steps = 0;
      this.messages.beginRun();
      try {
        steps = this.glasses.update(dt);
      } finally {
        this.messages.endRun();
      }
      this.loopStats.simulated(performance.now() - t0);
      simulated = steps * this.sim.params.timeStep;
      if (steps > 0 || !this.backdrop.still) this.dirty = true;
    }
    if (this.backdrop.changed()) this.dirty = true;
    if (!this.dirty) return;
    // the background advances by simulated time: trails refill and the road moves at the time scale
    this.draw(simulated);
    this.frameDrawn();
  }

  /** Tells onFrame a frame was drawn (by the loop, advance() or renderNow()). */
  private frameDrawn(): void {
    if (this.onFrame === null) return;
    try {
      this.onFrame(this);
    } catch (error) {
      this.reportCallback('onFrame', error);
    }
  }

  /** Advances the background once and renders both halves (or the one), `dt` simulated seconds on. */
  private draw(dt: number): void {
    const renderer = this.renderer;
    const views = this.views;
    const surface = this.surface;
    if (renderer === null || views === null || surface === null || this.gate.has('context') || renderer.getContext().isContextLost()) return;
    const t0 = performance.now();
    // the page's renderer at this canvas's size (the widgets draw in turn, each at its own)
    fitRenderer(renderer, this.width, this.height, this.pixelRatio);
    try {
      // a failing video or image falls back to the road inside; should the road itself fail, the
      // glass is still drawn (over its last picture) and the error reported once
      this.backdrop.update(renderer, dt, this.sim.params.carSpeed / 3.6);
      this.traffic.feed(this.backdrop.current?.current, this.sim, this.glasses.split ? this.twin : null); // its car ahead sprays
    } catch (error) {
      this.reportError(error);
    }
    views.render(dt);
    // the frame onto this canvas, in the same task (the drawing buffer is only whole until then)
    surface.drawImage(renderer.domElement, 0, 0);
    this.loopStats.drawn(performance.now() - t0);
    this.dirty = false;
  }

  /**
   * True while the canvas's 2D context is lost without its event: after DEAD_CONTEXT_FRAMES such
   * frames the canvas is taken for dead (it never gets its context back) and replaced by a fresh
   * one, same attributes, same place, where everything is rebuilt; the simulation goes on.
   */
  private contextDied(): boolean {
    const canvas = this.canvas;
    const surface = this.surface as (CanvasRenderingContext2D & { isContextLost?: () => boolean }) | null;
    if (canvas === null || surface === null || this.gate.has('context') || surface.isContextLost?.() !== true) {
      this.lostFrames = 0;
      return false;
    }
    if (++this.lostFrames < DEAD_CONTEXT_FRAMES) return true;
    this.lostFrames = 0;
    const fresh = canvas.cloneNode(false) as HTMLCanvasElement;
    canvas.replaceWith(fresh);
    this.release();
    this.messages.say('The canvas was lost for good (the page it was on went away); drawing on a new one.');
    this.attach(fresh);
    this.connect();
    try {
      this.onCanvasReplaced?.(fresh);
    } catch (error) {
      this.reportCallback('onCanvasReplaced', error);
    }
    return true;
  }

  private reportError(error: unknown): void {
    if (this.errorReported) return;
    this.errorReported = true;
    console.error('[windshield] a frame failed; the loop goes on, further errors are not reported', error);
    this.messages.say(`Rendering failed: ${errorText(error)}.`);
  }

  // --- GPU resources ------------------------------------------------------------------------

  private buildViews(): void {
    this.disposeViews();
    const options = {
      look: this.look,
      dropPass: this.options.dropPass,
      microDropletUrl: this.options.microDropletUrl,
      fov: this.options.fov,
      onMapError: (text: string) => this.mapFailed(text),
    };
    this.views = new SplitViews(this.renderer!, this.sim, this.twin, options, this.split, this.backdrop.current, this.width, this.height);
    // rebuilt under a glass that has been raining (a context restore, the split view turned off):
    // its trail map starts at the steady density of the drops as they are, not fully misted,
    // which the first climbing drops would cut into stripes (a settle still to come primes it itself)
    if (this.settleSteps === 0 && this.sim.time > 0) {
      this.views.sampleSweep();
      this.views.primeTrail();
    }
  }

  private mapFailed(text: string): void {
    if (text === this.mapFailureSaid) return;
    this.mapFailureSaid = text;
    this.messages.say(text);
  }

  private disposeViews(): void {
    this.views?.dispose();
    this.views = null;
  }

  /** The road scene's target for this canvas: the fitted field of view magnifies the picture about 1.5×, so it is rendered that much finer. */
  private roadSize(): RoadSize {
    const ratio = this.pixelRatio;
    const width = Math.min(this.options.roadMaxWidth, Math.max(256, Math.ceil((1.5 * this.width * ratio) / 64) * 64));
    return { width, height: width / 2, samples: width > 512 ? 4 : 2 };
  }

  private readonly onContextLost = (event: Event): void => {
    // keep the canvas restorable; the loop stops, and the simulation with it, until it is back
    event.preventDefault();
    this.gate.block('context');
  };

  /** The page's context was lost and every windshield moves to a fresh renderer: rebuild here. */
  private readonly onRendererReplaced = (renderer: WebGLRenderer): void => {
    const old = this.renderer;
    if (old === null) return;
    old.domElement.removeEventListener('webglcontextlost', this.onContextLost);
    old.domElement.removeEventListener('webglcontextrestored', this.onContextRestored);
    this.renderer = renderer;
    renderer.domElement.addEventListener('webglcontextlost', this.onContextLost);
    renderer.domElement.addEventListener('webglcontextrestored', this.onContextRestored);
    this.onContextRestored();
  };

  private readonly onContextRestored = (): void => {
    // three.js has re-initialised its state; every texture and target is uploaded again on use.
    // The renderers' own targets (trail map, normals) are rebuilt from scratch, the road redrawn.
    try {
      this.buildViews();
      this.backdrop.invalidate();
      this.dirty = true;
    } catch (error) {
      this.reportError(error);
    }
    this.gate.unblock('context');
  };
}
