/**
 * The options of a player, as given by a caller and as the player uses them: each is checked, and
 * a bad one is reported and its default used. Reading never throws, whatever the object is (a
 * Proxy whose traps throw, a getter that throws).
 */
import type { BackgroundSpec } from '../background';
import type { DropPass, WindshieldSettings } from '../render';
import { DROP_PASSES } from '../render';
import { describeValue } from '../sim/describe';
import type { SimParams } from '../sim';

export interface PlayerOptions {
  /** Simulation parameters (anything not given keeps the simulation default). */
  params?: Partial<SimParams>;
  /** The look (see LOOK_SPECS). */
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
  /**
   * Simulated seconds a fresh glass is rained on before its first shown frame, drops and trail map
   * together, so the first frame shows the scene's steady state. `createWindshield` and
   * `<windshield-rain>` default to SCENE_SETTLE (20 s); a bare WindshieldPlayer to 0: a dry, fully
   * misted glass at once (settling costs ~1 s of simulation and shows nothing meanwhile, many
   * seconds in software WebGL).
   */
  settle?: number;
  /**
   * Wall-clock milliseconds the animation loop may spend settling (in slices between frames) before
   * it shows the glass as it is: the simulated seconds not yet run are skipped and the trail map
   * starts at the steady density of the drops so far. 0 (a bare WindshieldPlayer's default): no
   * limit. `createWindshield` and `<windshield-rain>`: SCENE_SETTLE_BUDGET (3000). advance() and
   * renderNow() always settle in full.
   */
  settleBudget?: number;
  /** URL of the micro-droplet map (null: none); default the renderer's. */
  microDropletUrl?: string | null;
  /** How the renderer draws drops: 'lenses' (default) or 'normal-map' (see DropPass). */
  dropPass?: DropPass;
  /** Receives every message meant for a user: rejected values, background fallbacks, loop errors. */
  onMessage?: (message: string) => void;
}

/** The options a player runs with. `params`, `settings` and `background` are passed on as given, for their owners to check. */
export interface CheckedOptions {
  params: unknown;
  settings: unknown;
  background: unknown;
  split: boolean;
  paused: boolean;
  capacity: number;
  maxPixelRatio: number;
  roadMaxWidth: number;
  fov: number | 'fit';
  settle: number;
  settleBudget: number;
  microDropletUrl: string | null | undefined;
  dropPass: DropPass;
}

const DEFAULT_CAPACITY = 16384;
/** Simulated seconds of rain before a fresh glass is first shown by a bare WindshieldPlayer, unless asked (README: "Start-up"). */
export const DEFAULT_SETTLE = 0;
/** What `createWindshield` and `<windshield-rain>` settle unless told: the default scene's steady state. */
export const SCENE_SETTLE = 20;
/** The wall-clock budget of `createWindshield`'s and `<windshield-rain>`'s settle, ms: a GPU machine settles the default scene within it. */
export const SCENE_SETTLE_BUDGET = 3000;
/** The longest settle accepted, simulated seconds. */
export const MAX_SETTLE = 600;
/** Largest pool a player accepts (two of them: the glass and its twin). */
const MAX_CAPACITY = 1 << 20;
/** Most fixed steps one step() or advance() call, or one settle, takes (10 simulated minutes at 1/240 s). */
export const MAX_STEPS_PER_CALL = 240 * 600;

/** Reads `key` of `options`; a read that throws is reported and reads as undefined. */
export function readOption(options: object, key: string, say: (message: string) => void): unknown {
  try {
    return (options as Record<string, unknown>)[key];
  } catch {
    say(`${key}: the option could not be read; using its default.`);
    return undefined;
  }
}

/** Every option a player takes. */
export const PLAYER_OPTION_KEYS = [
  'params', 'settings', 'background', 'split', 'paused', 'capacity', 'maxPixelRatio', 'roadMaxWidth', 'fov', 'settle', 'settleBudget', 'microDropletUrl', 'dropPass', 'onMessage',
] as const satisfies ReadonlyArray<keyof PlayerOptions>;

/**
 * The options of `options` named in `keys`, each read once into a plain object (a getter cannot
 * answer one thing now and another later; one that throws is reported and left out). Anything
 * that is not an object reads as no options.
 */
export function copyOptions(options: unknown, say: (message: string) => void, keys: readonly string[] = PLAYER_OPTION_KEYS): Record<string, unknown> {
  const copy: Record<string, unknown> = {};
  if (typeof options !== 'object' || options === null) return copy;
  for (const key of keys) {
    const value = readOption(options, key, say);
    if (value !== undefined) copy[key] = value;
  }
  return copy;
}

/** The onMessage option, read before anything that may need to say something. */
export function messageHandler(options: unknown): unknown {
  if (typeof options !== 'object' || options === null) return undefined;
  try {
    return (options as { onMessage?: unknown }).onMessage;
  } catch {
    return undefined;
  }
}

/** Checks every option of `options` (anything not an object reads as no options). */
export function checkOptions(options: unknown, say: (message: string) => void): CheckedOptions {
  const given = typeof options === 'object' && options !== null ? options : {};
  const read = (key: keyof PlayerOptions): unknown => readOption(given, key, say);
  const option = <T>(name: string, value: unknown, fallback: T, valid: (value: unknown) => boolean, expected: string): T => {
    if (value === undefined) return fallback;
    if ((typeof value !== 'number' || Number.isFinite(value)) && valid(value)) return value as T;
    say(`${name}: ${describeValue(value)} is not ${expected}; using ${describeValue(fallback)}.`);
    return fallback;
  };
  const isNumber = (v: unknown): v is number => typeof v === 'number';
  return {
    capacity: option('capacity', read('capacity'), DEFAULT_CAPACITY, (v) => Number.isInteger(v) && (v as number) >= 1 && (v as number) <= MAX_CAPACITY, `a whole number of drops in [1, ${MAX_CAPACITY}]`),
    maxPixelRatio: option('maxPixelRatio', read('maxPixelRatio'), 2, (v) => isNumber(v) && v > 0 && v <= 8, 'a number in (0, 8]'),
    roadMaxWidth: option('roadMaxWidth', read('roadMaxWidth'), 1024, (v) => isNumber(v) && v >= 16 && v <= 8192, 'a width in [16, 8192] px'),
    fov: option<number | 'fit'>('fov', read('fov'), 'fit', (v) => v === 'fit' || (isNumber(v) && v >= 1 && v <= 179), "'fit' or degrees in [1, 179]"),
    settle: option('settle', read('settle'), DEFAULT_SETTLE, (v) => isNumber(v) && v >= 0 && v <= MAX_SETTLE, `simulated seconds in [0, ${MAX_SETTLE}]`),
    settleBudget: option('settleBudget', read('settleBudget'), 0, (v) => isNumber(v) && v >= 0 && v <= 600_000, 'milliseconds in [0, 600000] (0: no limit)'),
    dropPass: option<DropPass>('dropPass', read('dropPass'), 'lenses', (v) => (DROP_PASSES as readonly unknown[]).includes(v), DROP_PASSES.map((p) => `'${p}'`).join(' or ')),
    microDropletUrl: option<string | null | undefined>('microDropletUrl', read('microDropletUrl'), undefined, (v) => v === null || typeof v === 'string', 'an address or null'),
    split: option('split', read('split'), false, (v) => typeof v === 'boolean', 'true or false'),
    paused: option('paused', read('paused'), false, (v) => typeof v === 'boolean', 'true or false'),
    params: read('params'),
    settings: read('settings'),
    background: read('background'),
  };
}

/** A count of fixed steps from a caller of `what`: a whole number, at most MAX_STEPS_PER_CALL; 0 (reported) if unusable. */
export function checkSteps(what: string, count: unknown, say: (message: string) => void): number {
  if (typeof count !== 'number' || !Number.isFinite(count) || count < 0) {
    say(`${what}: ${describeValue(count)} is not a finite number of steps ≥ 0; nothing done`);
    return 0;
  }
  const n = Math.floor(count);
  if (n > MAX_STEPS_PER_CALL) {
    say(`${what}: ${n} steps is more than ${MAX_STEPS_PER_CALL} at once; taking ${MAX_STEPS_PER_CALL}`);
    return MAX_STEPS_PER_CALL;
  }
  return n;
}

/** True if advance() may run `seconds` in frames of `frameSeconds`; false, with a message, if not. */
export function checkAdvance(seconds: unknown, frameSeconds: unknown, say: (message: string) => void): boolean {
  if (typeof frameSeconds !== 'number' || !Number.isFinite(frameSeconds) || frameSeconds <= 0) {
    say(`advance: the frame length ${describeValue(frameSeconds)} is not a positive number of seconds; nothing done`);
    return false;
  }
  if (typeof seconds !== 'number' || !Number.isFinite(seconds) || seconds < 0) {
    say(`advance: ${describeValue(seconds)} is not a finite number of seconds ≥ 0; nothing done`);
    return false;
  }
  return true;
}

/**
 * The own enumerable entries of `values`, read without throwing; null (reported as `what`:
 * expected `expected`, nothing changed) for anything that is not a plain object or cannot be read.
 * A value whose getter throws is left out, with a message.
 */
export function readEntries(values: unknown, what: string, expected: string, say: (message: string) => void): Array<[string, unknown]> | null {
  let keys: string[] | null = null;
  try {
    if (typeof values === 'object' && values !== null && !Array.isArray(values)) keys = Object.keys(values);
  } catch {
    keys = null;
  }
  if (keys === null) {
    say(`${what}: expected ${expected}, not ${describeValue(values)}; nothing changed`);
    return null;
  }
  const entries: Array<[string, unknown]> = [];
  for (const key of keys) {
    try {
      entries.push([key, (values as Record<string, unknown>)[key]]);
    } catch {
      say(`${what}: ${describeValue(key)} could not be read; left out`);
    }
  }
  return entries;
}
