/**
 * The scripting API of a windshield: createWindshield() on any element, and the controller it
 * returns (also what <windshield-rain>.controller and the demo's window.windshield are).
 */
import type { BackgroundSpec } from '../background';
import { isLookName, type WindshieldSettings } from '../render';
import type { GlassPresetName, SetResult, SimParams, Simulation } from '../sim';
import type { WebGLRenderer } from 'three';
import { describeValue } from '../sim/describe';
import { WindshieldPlayer, type PlayerOptions, type PlayerStats } from './player';
import { PLAYER_OPTION_KEYS, SCENE_SETTLE, SCENE_SETTLE_BUDGET, copyOptions, readEntries } from './playerOptions';
import { SCENE_PRESETS, baseSceneParams, presetBackground, presetLook, type ScenePresetName } from './presets';
import { CanvasRecorder, type Recording, type RecordingStatus, type RecordOptions } from './recorder';

export { backgroundFromUrl } from '../background/spec';

/** Options of {@link createWindshield}. */
export interface WindshieldOptions extends PlayerOptions {
  /** Scene to start from; `params` apply on top. Default 'default' (8 mm/h, 60 km/h, FAS glass). */
  preset?: ScenePresetName;
}

/** Everything set()/get()/setParams() take by name: the simulation's parameters, `glass` (a preset) and the look. */
export type WindshieldValues = SimParams & { glass: GlassPresetName } & WindshieldSettings;
export type WindshieldValueName = keyof WindshieldValues;

/** A background by kind: a video or image needs its `url` or `file`, a canvas its `canvas`. */
export type BackgroundChoice =
  | { kind: 'road' }
  | { kind: 'webcam' }
  | { kind: 'video' | 'image'; url: string; file?: undefined }
  | { kind: 'video' | 'image'; file: Blob; url?: undefined }
  | { kind: 'canvas'; canvas: HTMLCanvasElement | OffscreenCanvas };

const isPreset = (name: unknown): name is ScenePresetName =>
  typeof name === 'string' && Object.prototype.hasOwnProperty.call(SCENE_PRESETS, name);

function unknownPreset(name: unknown): string {
  return `preset: ${describeValue(name)} is not one of ${Object.keys(SCENE_PRESETS).join(', ')}`;
}

/** The parameters of a scene preset: the base scene plus the preset's changes (the base scene for an unknown name). */
export function presetParams(name: ScenePresetName): SimParams {
  return { ...baseSceneParams(), ...(isPreset(name) ? SCENE_PRESETS[name].params : {}) } as SimParams;
}

/** Controls one windshield. */
export class WindshieldController {
  /** The player underneath (simulations, renderer, loop). */
  readonly player: WindshieldPlayer;
  /**
   * The parameters in force, read-only: reads are live; an assignment changes nothing and says to
   * use set() (it never throws, even in strict code).
   */
  readonly params: Readonly<SimParams>;
  private ownedCanvas: HTMLCanvasElement | null;
  private readonly final: boolean;
  private disposed = false;
  /** record() is loading or starting its recorder (it awaits; a second call must not pass meanwhile). */
  private recordStarting = false;
  private readonly saidDisposed = new Set<string>();
  private recorder: CanvasRecorder | null = null;
  private restoreFrameHook: (() => void) | null = null;

  /**
   * `ownedCanvas`: a canvas this controller made, removed on dispose. `final`: dispose() is for
   * good (createWindshield); false for an element's controller, whose element draws again when it
   * is added to the page again.
   */
  constructor(player: WindshieldPlayer, ownedCanvas: HTMLCanvasElement | null = null, final = true) {
    this.player = player;
    this.ownedCanvas = ownedCanvas;
    this.final = final;
    this.params = readOnlyParams(player);
    if (ownedCanvas !== null) player.onCanvasReplaced = (canvas) => (this.ownedCanvas = canvas);
  }

  /** The simulation of the glass in force. */
  get simulation(): Simulation {
    return this.player.sim;
  }

  /** The look (refraction contrast, brightness, mist, specular, debug view). */
  get settings(): WindshieldSettings {
    return this.player.settings;
  }

  /** The WebGL renderer, shared by every windshield on the page; null while detached. */
  get renderer(): WebGLRenderer | null {
    return this.player.webgl;
  }

  /**
   * Sets a simulation parameter by its PARAM_SPECS name (`rainRate`, `carSpeed`, …), a look
   * setting, or `glass` to a preset (untreated, silicone, fas, ods, superhydrophobic). Returns
   * {ok, message}; a rejected value is reported and the value in force kept.
   */
  set<K extends WindshieldValueName>(name: K, value: WindshieldValues[K]): SetResult;
  /** A name known only at run time, checked when called; a literal name must be a known one (a typo's error lists them: `& {}` keeps the union spelt out). */
  set<N extends string>(name: string extends N ? N : N extends WindshieldValueName ? N : WindshieldValueName & {}, value: string extends N ? unknown : N extends WindshieldValueName ? WindshieldValues[N] : unknown): SetResult;
  set(name: string, value: unknown): SetResult {
    if (this.inert('set')) return { ok: false, message: DISPOSED('set') };
    return this.player.set(name, value);
  }

  /** After a final dispose(): says once per method that it does nothing, and answers true. */
  private inert(method: string): boolean {
    if (!this.disposed || !this.final) return false;
    if (!this.saidDisposed.has(method)) {
      this.saidDisposed.add(method);
      this.player.report(DISPOSED(method));
    }
    return true;
  }

  /**
   * Sets several values at once, in whatever order the cross rules (θ_r ≤ θ_a, D_min < D_max)
   * need: simulation parameters, `glass` (applied first) and look settings. Each bad value is
   * reported once and the value in force kept; the others apply. Returns each result by name. A
   * batch built at run time (`Record<string, unknown>`) is checked when called; an object literal
   * must use known names.
   */
  setParams<T extends Record<string, unknown>>(values: T & (string extends keyof T ? unknown : never)): Record<string, SetResult>;
  /** The typed batch, declared last: a misspelt name's error is this one's, naming the property. */
  setParams(values: Partial<WindshieldValues>): Record<string, SetResult>;
  setParams(values: Partial<WindshieldValues> | Record<string, unknown>): Record<string, SetResult> {
    if (this.inert('setParams')) return {};
    // each value read once, without throwing (a getter or a Proxy's trap may)
    const entries = readEntries(values, 'setParams', 'an object of values such as { rainRate: 20 }', (text) => this.player.report(text));
    if (entries === null) return {};
    const results: Record<string, SetResult> = {};
    const simulation: Record<string, unknown> = {};
    const glass = entries.find(([name]) => name === 'glass');
    if (glass !== undefined) results.glass = this.player.set('glass', glass[1]);
    for (const [name, value] of entries) {
      if (name === 'glass') continue;
      if (isLookName(name)) results[name] = this.player.set(name, value);
      else simulation[name] = value;
    }
    return { ...results, ...this.player.applyParams(simulation) };
  }

  /** A parameter or look setting by name. */
  get<K extends WindshieldValueName>(name: K): WindshieldValues[K];
  get<N extends string>(name: string extends N ? N : Exclude<WindshieldValueName, N> & {}): unknown; // a typo's error lists the names
  get(name: string): unknown {
    return this.player.get(name);
  }

  get paused(): boolean {
    return this.player.paused;
  }

  pause(): void {
    if (!this.inert('pause')) this.player.pause();
  }

  resume(): void {
    if (!this.inert('resume')) this.player.resume();
  }

  /** Advances `count` fixed simulation steps now (both halves in the split view). */
  step(count = 1): void {
    if (!this.inert('step')) this.player.step(count);
  }

  /**
   * Runs `seconds` of simulated time now in frames of `frameSeconds`, drawing each: deterministic,
   * whatever the real frame rate (tests, screenshots, capture).
   */
  advance(seconds: number, frameSeconds = 1 / 30): void {
    if (!this.inert('advance')) this.player.advance(seconds, frameSeconds);
  }

  /** Empties the glass and restarts the rain's random stream. */
  reset(): void {
    if (!this.inert('reset')) this.player.reset();
  }

  /** FPS, drops on the glass, ms in simulation and rendering, and the water budget. */
  stats(): PlayerStats {
    return this.player.stats();
  }

  /** A video, image, webcam or canvas behind the glass (a URL string is guessed by its extension). */
  setBackground(spec: BackgroundChoice | string): void;
  setBackground(spec: BackgroundSpec | string): void {
    if (!this.inert('setBackground')) this.player.setBackground(spec);
  }

  /**
   * Loads the micro-droplet map from `url` (undefined: the map shipped with the package; null:
   * none). Relative addresses resolve against the page. A map that does not load is reported once
   * through onMessage and the glass keeps the map it had.
   */
  setMicroDropletUrl(url: string | null | undefined): void {
    if (!this.inert('setMicroDropletUrl')) this.player.setMicroDropletUrl(url);
  }

  get split(): boolean {
    return this.player.split;
  }

  /** Untreated glass on the left half, the glass in force on the right (restarts both). */
  setSplit(split: boolean): void {
    if (!this.inert('setSplit')) this.player.setSplit(split);
  }

  /**
   * Loads a scene preset: the base scene plus its changes (split view included); restarts the glass.
   * An unknown name is reported and changes nothing.
   */
  preset(name: ScenePresetName): SetResult;
  /** A name known only at run time, checked when called; a literal must be a preset's. */
  preset<N extends string>(name: string extends N ? N : Exclude<ScenePresetName, N> & {}): SetResult;
  preset(name: string): SetResult {
    if (this.inert('preset')) return { ok: false, message: DISPOSED('preset') };
    if (!isPreset(name)) {
      const message = unknownPreset(name);
      this.player.report(message);
      return { ok: false, message };
    }
    const preset = SCENE_PRESETS[name];
    this.player.applyParams(presetParams(name));
    for (const [key, value] of Object.entries(presetLook(name))) this.player.set(key, value);
    const background = presetBackground(name, this.player.backgroundRequest);
    if (background !== null) this.player.setBackground(background);
    const split = 'split' in preset && preset.split === true;
    if (split !== this.player.split) this.player.setSplit(split);
    else this.player.reset();
    return { ok: true };
  }

  /**
   * Starts recording what the canvas shows, each frame as it is drawn (WebM/VP9 by default,
   * `format: 'mp4'` for H.264; see CanvasRecorder). Rejects, saying why, where the browser cannot
   * record or a recording runs already. The encoder's code (mediabunny) loads on the first call.
   */
  async record(options: Omit<RecordOptions, 'capture'> = {}): Promise<void> {
    if (this.disposed) throw new Error('Recording is not available: this windshield was disposed');
    // a second call while the first one still loads or starts its recorder is refused too
    if (this.recorder?.recording || this.recordStarting) throw new Error('already recording');
    const canvas = this.player.canvasElement;
    if (!canvas) throw new Error('Recording is not available: no canvas is attached');
    this.recordStarting = true;
    let recorder: CanvasRecorder;
    try {
      // each option read once, without throwing: one whose getter throws is said and its default used
      const given = copyOptions(options, (text) => this.player.report(`record: ${text}`), RECORD_OPTION_KEYS);
      recorder = new CanvasRecorder(canvas, { ...given, capture: 'manual' });
      await recorder.start();
    } finally {
      this.recordStarting = false;
    }
    if (this.disposed) {
      // disposed while the recorder started: nothing may keep encoding
      await recorder.cancel();
      throw new Error('Recording is not available: this windshield was disposed');
    }
    this.recorder = recorder;
    // the picture of a WebGL canvas is only there right after it is drawn: capture then
    const previous = this.player.onFrame;
    this.restoreFrameHook = () => {
      if (this.player.onFrame === hook) this.player.onFrame = previous;
    };
    const hook = (player: WindshieldPlayer): void => {
      previous?.(player);
      recorder.capture();
    };
    this.player.onFrame = hook;
  }

  /** Ends the recording and gives the file (blob, mimeType, fileName, duration, frames). */
  async stop(): Promise<Recording> {
    const recorder = this.recorder;
    if (!recorder?.recording) throw new Error('not recording');
    this.restoreFrameHook?.();
    this.restoreFrameHook = null;
    try {
      return await recorder.stop();
    } finally {
      this.recorder = null;
    }
  }

  /** State, elapsed seconds, bytes and frames of the recording (state 'idle' when none). */
  get recordingStatus(): RecordingStatus {
    return this.recorder?.status ?? { state: 'idle', method: null, elapsed: 0, bytes: 0, frames: 0 };
  }

  /**
   * Stops the loop and the observers and frees the GPU resources. For good on a controller of
   * createWindshield (later calls do nothing, each method saying so once); an element's controller
   * frees them now, and the element draws again if it is added to the page again.
   */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.restoreFrameHook?.();
    void this.recorder?.cancel();
    if (this.final) this.player.dispose();
    else this.player.release();
    this.ownedCanvas?.remove();
  }
}

/** What record() reads of its options (`capture` is always 'manual' here). */
const RECORD_OPTION_KEYS = ['format', 'codec', 'frameRate', 'bitrate'] as const satisfies ReadonlyArray<keyof RecordOptions>;

const DISPOSED = (method: string): string => `${method}: this windshield was disposed; nothing done.`;

/** A read-only view of the player's parameters in force: reads are live, writes are refused with a message. */
function readOnlyParams(player: WindshieldPlayer): Readonly<SimParams> {
  const current = (): Record<string, unknown> => player.params as unknown as Record<string, unknown>;
  const own = (key: string | symbol): key is string => typeof key === 'string' && Object.prototype.hasOwnProperty.call(current(), key);
  const refuse = (key: string | symbol): true => {
    player.report(`params is read-only: use set(${JSON.stringify(String(key).slice(0, 40))}, value) to change a parameter; nothing changed.`);
    return true; // refused without a TypeError: bad input never throws
  };
  return new Proxy({} as SimParams, {
    get: (_target, key) => (own(key) ? current()[key] : undefined),
    has: (_target, key) => own(key),
    ownKeys: () => Object.keys(current()),
    getOwnPropertyDescriptor: (_target, key) => (own(key) ? { value: current()[key], writable: false, enumerable: true, configurable: true } : undefined),
    set: (_target, key) => refuse(key),
    defineProperty: (_target, key) => refuse(key),
    deleteProperty: (_target, key) => refuse(key),
    setPrototypeOf: () => true,
  });
}

/**
 * The caller's look settings as a plain object, each read once without throwing: one whose getter
 * throws is reported and left out (its preset or default value stays); anything but an object is
 * reported and the scene's look used.
 */
function lookEntries(settings: unknown, say: (message: string) => void): Record<string, unknown> {
  if (settings === undefined) return {};
  const entries = readEntries(settings, 'settings', "an object of look settings such as { brightness: 1.2 }; using the scene's look", say);
  return entries === null ? {} : Object.fromEntries(entries);
}

/**
 * Runs a windshield in `target`: a canvas is used as is; any other element gets a canvas that
 * fills it (2:1 when the element has no height). The canvas follows its size, and rendering stops
 * while it is off-screen or the tab is hidden. Call dispose() when done.
 */
export function createWindshield(target: HTMLElement, options: WindshieldOptions = {}): WindshieldController {
  if (typeof HTMLElement === 'undefined' || !(target instanceof HTMLElement)) {
    throw new TypeError(`createWindshield: the target must be an HTML element (a canvas, or a box to fill), not ${describeValue(target)}`);
  }
  // each option read once, without throwing (a getter or a Proxy's trap may); the player checks them
  const early: string[] = [];
  const given = copyOptions(options, (text) => early.push(text), [...PLAYER_OPTION_KEYS, 'preset']);
  const presetName = given.preset;
  let canvas: HTMLCanvasElement;
  let owned: HTMLCanvasElement | null = null;
  if (target instanceof HTMLCanvasElement) {
    canvas = target;
  } else {
    canvas = document.createElement('canvas');
    canvas.style.display = 'block';
    canvas.style.width = '100%';
    canvas.style.height = '100%';
    if (target.clientHeight === 0) {
      canvas.style.height = 'auto';
      canvas.style.aspectRatio = '2 / 1';
    }
    target.appendChild(canvas);
    owned = canvas;
  }
  const badPreset = presetName !== undefined && !isPreset(presetName);
  const preset: ScenePresetName = isPreset(presetName) ? presetName : 'default';
  const extra = given.params;
  const player = new WindshieldPlayer({
    // the first frame shows the scene's steady state unless the caller says otherwise
    settle: SCENE_SETTLE,
    settleBudget: SCENE_SETTLE_BUDGET,
    ...given,
    // the preset's values, then the caller's (checked, and reported, by the player)
    params: presetParams(preset),
    split: given.split ?? 'split' in SCENE_PRESETS[preset],
    // the preset's scene look and road, under what the caller gives
    settings: { ...presetLook(preset), ...lookEntries(given.settings, (text) => early.push(text)) },
    background: given.background ?? presetBackground(preset, null) ?? undefined,
  } as PlayerOptions);
  for (const text of early) player.report(text);
  if (badPreset) player.report(`${unknownPreset(presetName)}; using the default scene`);
  if (extra !== undefined) player.applyParams(extra as Record<string, unknown>);
  player.attach(canvas);
  player.connect();
  return new WindshieldController(player, owned);
}
