/**
 * The scripting API of a windshield: createWindshield() on any element, and the controller it
 * returns (also what <windshield-rain>.controller and the demo's window.windshield are).
 */
import type { BackgroundSpec } from '../background';
import type { WindshieldSettings } from '../render';
import type { SetResult, SimParams, Simulation } from '../sim';
import type { WebGLRenderer } from 'three';
import { WindshieldPlayer, type PlayerOptions, type PlayerStats } from './player';
import { SCENE_PRESETS, baseSceneParams, type ScenePresetName } from './presets';

/** Options of {@link createWindshield}. */
export interface WindshieldOptions extends PlayerOptions {
  /** Scene to start from; `params` apply on top. Default 'default' (8 mm/h, 60 km/h, FAS glass). */
  preset?: ScenePresetName;
}

const IMAGE_EXTENSION = /\.(png|jpe?g|webp|gif|avif|bmp|svg)(?:[?#]|$)/i;

/**
 * A background for a URL: `webcam` or `road` by name, a picture by its extension (png, jpg, webp,
 * gif, avif, bmp, svg), otherwise a video.
 */
export function backgroundFromUrl(url: string): BackgroundSpec {
  const trimmed = url.trim();
  if (trimmed === '' || trimmed === 'road') return { kind: 'road' };
  if (trimmed === 'webcam') return { kind: 'webcam' };
  return { kind: IMAGE_EXTENSION.test(trimmed) ? 'image' : 'video', url: trimmed };
}

/** The parameters of a scene preset: the base scene plus the preset's changes. */
export function presetParams(name: ScenePresetName): SimParams {
  return { ...baseSceneParams(), ...SCENE_PRESETS[name].params } as SimParams;
}

/** Controls one windshield. */
export class WindshieldController {
  /** The player underneath (simulations, renderer, loop). */
  readonly player: WindshieldPlayer;
  private readonly ownedCanvas: HTMLCanvasElement | null;
  private disposed = false;

  constructor(player: WindshieldPlayer, ownedCanvas: HTMLCanvasElement | null = null) {
    this.player = player;
    this.ownedCanvas = ownedCanvas;
  }

  /** The parameters in force (read-only: change them with set()). */
  get params(): Readonly<SimParams> {
    return this.player.params;
  }

  /** The simulation of the glass in force. */
  get simulation(): Simulation {
    return this.player.sim;
  }

  /** The look (refraction contrast, brightness, mist, specular, debug view). */
  get settings(): WindshieldSettings {
    return this.player.settings;
  }

  /** The WebGL renderer, null while detached. */
  get renderer(): WebGLRenderer | null {
    return this.player.webgl;
  }

  /**
   * Sets a simulation parameter by its PARAM_SPECS name (`rainRate`, `carSpeed`, …), a look
   * setting, or `glass` to a preset (untreated, silicone, fas, ods, superhydrophobic). Returns
   * {ok, message}; a rejected value is reported and the value in force kept.
   */
  set(name: string, value: unknown): SetResult {
    return this.player.set(name, value);
  }

  /** A parameter or look setting by name. */
  get(name: string): unknown {
    return this.player.get(name);
  }

  get paused(): boolean {
    return this.player.paused;
  }

  pause(): void {
    this.player.pause();
  }

  resume(): void {
    this.player.resume();
  }

  /** Advances `count` fixed simulation steps now (both halves in the split view). */
  step(count = 1): void {
    this.player.step(count);
  }

  /**
   * Runs `seconds` of simulated time now in frames of `frameSeconds`, drawing each: deterministic,
   * whatever the real frame rate (tests, screenshots, capture).
   */
  advance(seconds: number, frameSeconds = 1 / 30): void {
    this.player.advance(seconds, frameSeconds);
  }

  /** Empties the glass and restarts the rain's random stream. */
  reset(): void {
    this.player.reset();
  }

  /** FPS, drops on the glass, ms in simulation and rendering, and the water budget. */
  stats(): PlayerStats {
    return this.player.stats();
  }

  /** A video, image, webcam or canvas behind the glass (a URL string is guessed by its extension). */
  setBackground(spec: BackgroundSpec | string): void {
    this.player.setBackground(typeof spec === 'string' ? backgroundFromUrl(spec) : spec);
  }

  get split(): boolean {
    return this.player.split;
  }

  /** Untreated glass on the left half, the glass in force on the right (restarts both). */
  setSplit(split: boolean): void {
    this.player.setSplit(split);
  }

  /** Loads a scene preset: the base scene plus its changes (split view included); restarts the glass. */
  preset(name: string): SetResult {
    if (!Object.prototype.hasOwnProperty.call(SCENE_PRESETS, name)) {
      const message = `preset: ${JSON.stringify(name)} is not one of ${Object.keys(SCENE_PRESETS).join(', ')}`;
      return { ok: false, message };
    }
    const preset = SCENE_PRESETS[name as ScenePresetName];
    this.player.applyParams(presetParams(name as ScenePresetName));
    const split = 'split' in preset && preset.split === true;
    if (split !== this.player.split) this.player.setSplit(split);
    else this.player.reset();
    return { ok: true };
  }

  /** Stops the loop and the observers, frees the GPU resources and the WebGL context. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.player.dispose();
    this.ownedCanvas?.remove();
  }
}

/**
 * Runs a windshield in `target`: a canvas is used as is; any other element gets a canvas that
 * fills it (2:1 when the element has no height). The canvas follows its size, and rendering stops
 * while it is off-screen or the tab is hidden. Call dispose() when done.
 */
export function createWindshield(target: HTMLElement, options: WindshieldOptions = {}): WindshieldController {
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
  const player = new WindshieldPlayer({
    ...options,
    params: { ...presetParams(options.preset ?? 'default'), ...options.params },
    split: options.split ?? ('split' in SCENE_PRESETS[options.preset ?? 'default'] ? true : false),
  });
  player.attach(canvas);
  player.connect();
  return new WindshieldController(player, owned);
}
