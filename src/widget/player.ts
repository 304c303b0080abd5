/**
 * The windshield on one canvas, shared by the demo page and the <windshield-rain> element: the
 * requestAnimationFrame loop and its statistics, and the lifecycle: GPU resources come and go with
 * attach()/release(), observers with connect()/disconnect(), so the simulation outlives both.
 * What it runs lives beside it: the two glasses of the split view (twin.ts), their renderers
 * (views.ts) and the canvas and shared renderer they draw on (screen.ts), what a name set goes to (values.ts), the background and its clock (backdrop.ts), the
 * look (render/settings.ts), the options (playerOptions.ts), where messages go (messages.ts), the
 * settle of a fresh glass (settle.ts), what stops the loop (loopGate.ts) and its figures
 * (frameStats.ts).
 */
import type { WebGLRenderer } from 'three';
import type { BackgroundSpec, FallbackSwitch } from '../background';
import { Look, followCanvasSize, type WindshieldSettings } from '../render';
import type { SetResult, SimParams, Simulation } from '../sim';
import { emptyBudget } from '../sim/budget';
import { describeValue, errorText } from '../sim/describe';
import { Backdrop } from './backdrop';
import { FrameStats, type PlayerStats } from './frameStats';
import { LoopGate } from './loopGate';
import { Messages } from './messages';
import { MAX_SETTLE, checkAdvance, checkOptions, checkSteps, messageHandler, type CheckedOptions, type PlayerOptions } from './playerOptions';
import { Settling } from './settle';
import { SplitTwin } from './twin';
import { Screen } from './screen';
import { SceneValues } from './values';

export type { PlayerOptions } from './playerOptions';
export type { PlayerStats } from './frameStats';

/** Wall-clock milliseconds of settling one animation frame may take before it yields to the page. */
const SETTLE_SLICE_MS = 40;
/** Most frames one advance() call draws; more are merged into longer frames (the steps stay the same). */
export const MAX_DRAWS_PER_CALL = 120;
/**
 * Runs a windshield on a canvas. Create it, attach() a canvas (joins the page's one WebGL renderer,
 * see sharedRenderer.ts: each frame is drawn there and copied onto the canvas), connect() to start
 * the observers (resize, visibility, off-screen), and release() to free the GPU resources.
 * The simulations survive release(): attaching again resumes the same drops.
 */
export class WindshieldPlayer {
  /** The simulation of the glass in force (the right half of the split view). */
  readonly sim: Simulation;
  /** The look; change fields directly (a bad value goes back to the last good one, with a message), or through set(). */
  readonly settings: WindshieldSettings;
  /** Called after each drawn frame (overlays, stats readouts). An exception it throws is logged once; the loop goes on. */
  onFrame: ((player: WindshieldPlayer) => void) | null = null;
  /** Called on any change of a parameter, setting, split or pause state. An exception it throws is logged once. */
  onChange: ((name: string) => void) | null = null;
  /** Called after the player replaced a canvas whose context died without a webglcontextlost event. */
  onCanvasReplaced: ((canvas: HTMLCanvasElement) => void) | null = null;

  private readonly messages: Messages;
  private readonly say = (text: string): void => this.messages.say(text);
  private readonly options: CheckedOptions;
  private readonly glasses: SplitTwin;
  private readonly look: Look;
  private readonly values: SceneValues;
  private readonly backdrop: Backdrop;
  private readonly gate: LoopGate;
  private readonly settler: Settling;
  private isPaused: boolean;
  private disposed = false;
  /** The canvas, the page's renderer and the glasses' renderers (screen.ts). */
  private readonly screen: Screen;
  private stopResize: (() => void) | null = null;

  private lastTime = -1;
  private dirty = true;
  private errorReported = false;

  private readonly loopStats = new FrameStats();

  constructor(options: PlayerOptions = {}) {
    this.messages = new Messages(messageHandler(options));
    const say = this.say;
    const checked = checkOptions(options, say);
    this.options = checked;
    this.glasses = new SplitTwin(checked.capacity, (text) => this.messages.warn(text), checked.split);
    this.sim = this.glasses.sim;
    this.look = new Look(checked.settings as Partial<WindshieldSettings> | undefined, say);
    this.settings = this.look.settings;
    this.values = new SceneValues(this.glasses, this.look, this.messages);
    if (checked.params !== undefined) this.values.setParams(checked.params);
    this.isPaused = checked.paused;
    this.settler = new Settling(checked.settle, this.messages);
    this.backdrop = new Backdrop(checked.background, say);
    this.screen = new Screen({ lost: () => this.gate.block('context'), restored: () => this.onContextRestored(), say });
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
      this.messages.callbackThrew('onChange', error);
    }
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
    const n = checkSteps('step', count, this.say);
    this.settler.finish();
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
    this.screen.views?.resetTrail();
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
    this.settler.retime(seconds, this.sim.time === 0 && this.loopStats.frames === 0);
  }

  /** True until a fresh (or reset) glass has been rained on for the `settle` option's seconds. */
  get settling(): boolean {
    return !this.settler.done;
  }

  private resettle(): void {
    this.settler.restart(this.options.settle);
  }

  /**
   * Rains on a fresh glass for the `settle` option's simulated seconds before anything of it is
   * shown (settle.ts), for at most `budgetMs` of wall-clock time this call; returns true once
   * settled. Needs the renderers: false while detached.
   */
  private settle(budgetMs: number): boolean {
    if (this.settler.done) return true;
    const { views, renderer } = this.screen;
    if (views === null || renderer === null || renderer.getContext().isContextLost()) return false;
    // the glass settles under the spray of the road's car ahead, as it will run (draw() feeds it later)
    this.backdrop.feedScene(this.sim, this.glasses.split ? this.twin : null);
    const settled = this.settler.run(this.glasses, views, this.sim.params.timeStep, this.options.settle, budgetMs, this.options.settleBudget);
    this.dirty = true;
    return settled;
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
    if (this.screen.renderer !== null) this.buildViews();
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
    this.screen.views?.setMicroDropletUrl(url);
  }

  /**
   * Shows a video, image, webcam or canvas behind the glass (a string is read as by
   * backgroundFromUrl); a malformed spec or a failure falls back to the road, with a message.
   */
  setBackground(spec: BackgroundSpec | string): void {
    this.backdrop.show(spec, this.screen.roadSize(this.options.roadMaxWidth), this.isPaused);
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
    return this.screen.renderer;
  }

  /** The canvas the windshield is shown on (null while none is attached). */
  get canvasElement(): HTMLCanvasElement | null {
    return this.screen.canvas;
  }

  /** Marks the picture as stale, so a paused player redraws it (after changing `settings` directly). */
  invalidate(): void {
    this.dirty = true;
  }

  /** The same rain on untreated glass: the left half of the split view (made when first asked for, stepped only while split). */
  get twin(): Simulation {
    return this.glasses.twin;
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
      twinBudget: { ...(this.glasses.twinIfMade?.budget ?? emptyBudget()) },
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
    if (this.screen.renderer !== null) {
      if (this.screen.canvas === canvas) return;
      this.release();
    }
    if (!(canvas instanceof HTMLCanvasElement)) {
      this.messages.say(`attach: ${describeValue(canvas)} is not a canvas element; nothing is drawn.`);
      return;
    }
    try {
      const renderer = this.screen.open(canvas, this.options.maxPixelRatio);
      // joining while the page's context is lost: wait for its restore with the others
      if (renderer.getContext().isContextLost()) this.gate.block('context');
      this.backdrop.attach(this.screen.roadSize(this.options.roadMaxWidth), (text) => {
        this.dirty = true;
        this.messages.say(text);
      });
      this.buildViews();
    } catch (error) {
      // no WebGL2 (or a GPU that fails us): undo what was made; the simulation stays as it is
      if (this.screen.renderer !== null) this.release();
      this.screen.close();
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
    if (this.screen.renderer === null) return;
    this.disconnect();
    this.screen.disposeViews();
    this.backdrop.release();
    this.screen.close();
    this.gate.clear('context');
  }

  /**
   * Starts the observers: the canvas follows its box (ResizeObserver), and the loop stops while the
   * canvas is off-screen (IntersectionObserver) or the tab is hidden. attach() first.
   */
  connect(): void {
    const { canvas, renderer } = this.screen;
    if (canvas === null || renderer === null || this.stopResize !== null) return;
    const ratio = { setPixelRatio: (r: number) => (this.screen.pixelRatio = r) };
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
    this.screen.setSize(width, height);
    this.backdrop.fitRoad(this.screen.roadSize(this.options.roadMaxWidth));
    this.dirty = true;
  }

  /**
   * Runs `seconds` of simulated time now, in frames of `frameSeconds`: each frame takes its fixed
   * steps (both halves in the split view) and is drawn, as the loop would at that frame rate but
   * independent of the real one. Deterministic; for tests, screenshots and offline capture.
   */
  advance(seconds: number, frameSeconds = 1 / 30): void {
    const dt = this.sim.params.timeStep;
    if (!checkAdvance(seconds, frameSeconds, this.say)) return;
    let perFrame = Math.max(1, Math.round(frameSeconds / dt));
    let remaining = checkSteps('advance', Math.round(seconds / dt), this.say);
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
      const before = this.sim.time;
      this.messages.beginRun();
      try {
        steps = this.glasses.update(dt);
      } finally {
        this.messages.endRun();
      }
      this.loopStats.simulated(performance.now() - t0);
      simulated = this.sim.time - before; // steps of the timeStep parameter, or longer ones over the work budget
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
      this.messages.callbackThrew('onFrame', error);
    }
  }

  /** Advances the background once and renders both halves (or the one), `dt` simulated seconds on. */
  private draw(dt: number): void {
    const screen = this.screen;
    if (this.gate.has('context') || !screen.drawable) return;
    const t0 = performance.now();
    screen.fit();
    try {
      // a failing video or image falls back to the road inside; should the road itself fail, the
      // glass is still drawn (over its last picture) and the error reported once
      this.backdrop.update(screen.renderer!, dt, this.sim.params.carSpeed / 3.6);
      this.backdrop.feedScene(this.sim, this.glasses.split ? this.twin : null); // its car ahead sprays; its rain is the sim's
    } catch (error) {
      this.reportError(error);
    }
    screen.views!.render(dt);
    screen.show();
    this.loopStats.drawn(performance.now() - t0);
    this.dirty = false;
  }

  /**
   * True while the canvas's 2D context is lost without its event: once it is taken for dead
   * (Screen.lostFrame()) the canvas is replaced by a fresh one, same attributes, same place, where
   * everything is rebuilt; the simulation goes on.
   */
  private contextDied(): boolean {
    const state = this.screen.lostFrame(this.gate.has('context'));
    if (state !== 'dead') return state === 'lost';
    const canvas = this.screen.canvas!;
    const fresh = canvas.cloneNode(false) as HTMLCanvasElement;
    canvas.replaceWith(fresh);
    this.release();
    this.messages.say('The canvas was lost for good (the page it was on went away); drawing on a new one.');
    this.attach(fresh);
    this.connect();
    try {
      this.onCanvasReplaced?.(fresh);
    } catch (error) {
      this.messages.callbackThrew('onCanvasReplaced', error);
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
    const { dropPass, microDropletUrl, fov } = this.options;
    const views = this.screen.buildViews(this.sim, () => this.twin, { look: this.look, dropPass, microDropletUrl, fov }, this.split, this.backdrop.current);
    // rebuilt under a glass that has been raining (a context restore, the split view turned off):
    // its trail map starts at the steady density of the drops as they are, not fully misted,
    // which the first climbing drops would cut into stripes (a settle still to come primes it itself)
    if (this.settler.done && this.sim.time > 0) {
      views.sampleSweep();
      views.primeTrail();
    }
  }

  /** The page's context is back, or every windshield moved to a fresh renderer (Screen). */
  private onContextRestored(): void {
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
  }
}
