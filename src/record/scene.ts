/**
 * A scene as a plain object (what a JSON file or the batch command's flags hold): a named preset,
 * parameter changes on top of it, the seed, and the look. Resolving it gives the simulation's
 * parameters; bad entries are reported and left out, never thrown. It also sizes the offline
 * render's frames (offlineFrameSize): the output and the picture each input frame is drawn into.
 */
import { PARAM_NAMES, validateParam, validateParams, type SimParams } from '../sim';
import { LOOK_NAMES, defaultWindshieldSettings, validateLook, type DropPass, type WindshieldSettings } from '../render/settings';
import { SCENE_PRESETS, baseSceneParams, presetLook, type ScenePresetName } from '../widget/presets';
import { MAX_LINK_WARNINGS, cappedMessages } from '../widget/sceneState';
import { clip, describeValue, errorText } from '../sim/describe';

export interface OfflineScene {
  /** A preset of SCENE_PRESETS (default 'default'); a split preset renders its coated glass only. */
  preset?: string;
  /** Parameter changes on top of the preset (names and units of SimParams). */
  params?: Partial<SimParams> | Record<string, unknown>;
  /** The random seed (same as params.seed; this one wins). */
  seed?: number;
  /**
   * Look settings (any of LOOK_SPECS; the scene's own, SCENE_LOOK_NAMES: tone mapping, exposure,
   * bloom, default to the preset's, as loading the preset on screen sets them).
   */
  look?: Partial<WindshieldSettings>;
  /** How drops are drawn (default 'lenses', as on screen). */
  dropPass?: DropPass;
  /** Vertical field of view, degrees (default 75, the paper's camera). */
  fov?: number;
}

export interface ResolvedScene {
  preset: ScenePresetName;
  params: SimParams;
  /** Every look setting: the default, the preset's scene rows over it, the scene's over those. */
  look: WindshieldSettings;
  dropPass: DropPass;
  fov: number;
  /** One line per entry that was left out, and why. */
  warnings: string[];
}

/** Messages a scene's bad entries get at most; the rest are counted in one more (as a link's). */
export const MAX_SCENE_WARNINGS = MAX_LINK_WARNINGS;

type Warn = (message: string) => void;

/** `object[name]`, or undefined (reported) where reading it throws: a getter, a Proxy's trap. */
function readField(object: object, name: string, warn: Warn): unknown {
  try {
    return (object as Record<string, unknown>)[name];
  } catch (error) {
    warn(`${name} could not be read (${errorText(error)}); left out`);
    return undefined;
  }
}

/** A plain object's own entries, each read once; one that cannot be read is reported and left out. */
function readEntries(group: object, name: string, warn: Warn): [string, unknown][] {
  let keys: string[];
  try {
    keys = Object.keys(group);
  } catch (error) {
    warn(`${name} could not be read (${errorText(error)}); left out`);
    return [];
  }
  const entries: [string, unknown][] = [];
  for (const key of keys) {
    try {
      entries.push([key, (group as Record<string, unknown>)[key]]);
    } catch (error) {
      warn(`${name}.${clip(key)} could not be read (${errorText(error)}); left out`);
    }
  }
  return entries;
}

/**
 * `value` when it is an object of named entries (not null, an array, a string or a number): what
 * the scene, `params` and `look` must be. Otherwise null, reported: `notOne` for any other value,
 * "could not be read" for an object that cannot even be asked (a revoked Proxy).
 */
function asEntries(value: unknown, name: string, fallback: string, notOne: string, warn: Warn): object | null {
  let ok: boolean;
  try {
    ok = typeof value === 'object' && value !== null && !Array.isArray(value);
  } catch (error) {
    warn(`${name} could not be read (${errorText(error)}); ${fallback}`);
    return null;
  }
  if (!ok) warn(`${name} ${describeValue(value)} ${notOne}; ${fallback}`);
  return ok ? (value as object) : null;
}

/**
 * The preset's parameters with the scene's changes, each checked like the panel checks it. Never
 * throws: a scene that is not an object, a field whose getter throws, `params` that is not an
 * object, a value of any shape or depth are each reported (at most MAX_SCENE_WARNINGS messages,
 * every value in them clipped, then one count) and left out.
 */
export function resolveScene(scene: OfflineScene = {}): ResolvedScene {
  const warnings: string[] = [];
  const messages = cappedMessages((m) => warnings.push(m), 'scene', MAX_SCENE_WARNINGS);
  const warn = messages.warn;
  const source = asEntries(scene, 'the scene', 'using the default scene', 'is not an object', warn) ?? {};
  const field = (name: keyof OfflineScene): unknown => readField(source, name, warn);

  let preset: ScenePresetName = 'default';
  const presetName = field('preset');
  if (presetName !== undefined) {
    const name = typeof presetName === 'string' ? presetName.trim().toLowerCase() : null;
    if (name !== null && Object.prototype.hasOwnProperty.call(SCENE_PRESETS, name)) preset = name as ScenePresetName;
    else warn(`preset ${describeValue(presetName)} is not one of ${Object.keys(SCENE_PRESETS).join(', ')}; using 'default'`);
  }
  const params: SimParams = { ...baseSceneParams(), ...SCENE_PRESETS[preset].params };
  const changes = new Map<string, unknown>();
  const given = field('params');
  if (given !== undefined) {
    const entries = asEntries(given, 'params', 'left out', 'is not an object of parameters', warn);
    if (entries !== null) for (const [name, value] of readEntries(entries, 'params', warn)) changes.set(name, value);
  }
  const seedGiven = field('seed');
  if (seedGiven !== undefined) changes.set('seed', seedGiven);
  const known = new Set<string>(PARAM_NAMES);
  for (const [name, value] of changes) {
    if (!known.has(name)) {
      warn(`unknown parameter ${describeValue(name)} left out`);
      continue;
    }
    const check = validateParam(name, value);
    if (!check.ok) {
      warn(`${check.message ?? `${name} rejected`}; keeping ${String(params[name as keyof SimParams])}`);
      continue;
    }
    (params as unknown as Record<string, unknown>)[name] = value;
  }
  const together = validateParams(params);
  if (!together.ok) {
    warn(`${together.message ?? 'the parameters break a rule together'}; using the preset's parameters`);
    const seed = params.seed;
    Object.assign(params, baseSceneParams(), SCENE_PRESETS[preset].params, { seed });
  }
  // the preset's look rows (the night road's tone mapping and bloom) as on screen, then the scene's
  const look: WindshieldSettings = { ...defaultWindshieldSettings(), ...presetLook(preset) };
  const lookGiven = field('look');
  const lookEntries = lookGiven === undefined ? null : asEntries(lookGiven, 'look', 'left out', 'is not an object of look settings', warn);
  if (lookEntries !== null) {
    for (const key of LOOK_NAMES) {
      const value = readField(lookEntries, key, (m) => warn(`look.${m}`));
      if (value === undefined) continue;
      const check = validateLook(key, value);
      if (check.ok) (look as unknown as Record<string, unknown>)[key] = value;
      else warn(`look.${check.message}; left out`);
    }
  }
  let dropPass: DropPass = 'lenses';
  const pass = field('dropPass');
  if (pass !== undefined) {
    if (pass === 'lenses' || pass === 'normal-map') dropPass = pass;
    else warn(`dropPass ${describeValue(pass)} is not lenses or normal-map; using lenses`);
  }
  let fov = 75;
  const fovGiven = field('fov');
  if (fovGiven !== undefined) {
    if (typeof fovGiven === 'number' && fovGiven >= 1 && fovGiven <= 150) fov = fovGiven;
    else warn(`fov ${describeValue(fovGiven)} is not a number of degrees in [1, 150]; using 75`);
  }
  messages.done();
  return { preset, params, look, dropPass, fov, warnings };
}

/** Largest side of the offline render's output, and of the picture it draws each input frame into, pixels. */
export const MAX_OFFLINE_SIDE = 4096;

/** Largest side of an input video's frames that the offline render takes at all, pixels. */
export const MAX_INPUT_SIDE = 16384;

export type OfflineFrameSize =
  | {
      ok: true;
      /** The output's size: even, in [16, MAX_OFFLINE_SIDE]. */
      width: number;
      height: number;
      /** The size to draw each input frame at behind the glass: the input's, fitted within MAX_OFFLINE_SIDE² (a texture every WebGL2 takes). */
      backgroundWidth: number;
      backgroundHeight: number;
      /** What was scaled down, and why. */
      warnings: string[];
    }
  | { ok: false; message: string };

/**
 * The offline render's output size and the size it draws the input's frames at, for an input
 * whose frames are `inWidth` × `inHeight` (as the video declares them) and the size asked for
 * (each side optional: the input's, and the other side from the input's aspect). A size asked for
 * must be an even whole number of pixels in [16, MAX_OFFLINE_SIDE] (any whole number with `evenSides`
 * false: no video is encoded, so a dataset's 1242 × 375 frames stay that size); an input larger than that is
 * drawn scaled down (its aspect kept), and the output defaults to it fitted within
 * MAX_OFFLINE_SIDE², with a warning; an input that declares no picture size or one above
 * MAX_INPUT_SIDE is refused with a message.
 */
export function offlineFrameSize(inWidth: number, inHeight: number, width?: number, height?: number, evenSides = true): OfflineFrameSize {
  const side = (value: number): boolean => typeof value === 'number' && Number.isInteger(value) && value >= 1;
  if (!side(inWidth) || !side(inHeight)) {
    return { ok: false, message: `The input declares ${describeValue(inWidth)}×${describeValue(inHeight)} frames, not a picture size` };
  }
  if (inWidth > MAX_INPUT_SIDE || inHeight > MAX_INPUT_SIDE) {
    return { ok: false, message: `The input's ${inWidth}×${inHeight} frames are larger than the offline render takes (at most ${MAX_INPUT_SIDE} pixels a side)` };
  }
  const warnings: string[] = [];
  const fit = Math.min(1, MAX_OFFLINE_SIDE / inWidth, MAX_OFFLINE_SIDE / inHeight);
  const backgroundWidth = Math.max(1, Math.min(MAX_OFFLINE_SIDE, Math.round(inWidth * fit)));
  const backgroundHeight = Math.max(1, Math.min(MAX_OFFLINE_SIDE, Math.round(inHeight * fit)));
  if (fit < 1) warnings.push(`the input's ${inWidth}×${inHeight} frames are drawn at ${backgroundWidth}×${backgroundHeight} (at most ${MAX_OFFLINE_SIDE} pixels a side)`);
  const step = evenSides ? 2 : 1;
  const even = (value: number): number => Math.max(16, Math.min(MAX_OFFLINE_SIDE, Math.round(value / step) * step));
  const asked = (name: string, value: unknown): string | null =>
    typeof value === 'number' && Number.isInteger(value) && value >= 16 && value <= MAX_OFFLINE_SIDE && value % step === 0
      ? null
      : `${name} ${describeValue(value)} must be ${evenSides ? 'an even' : 'a'} whole number of pixels in [16, ${MAX_OFFLINE_SIDE}]`;
  if (width !== undefined) {
    const bad = asked('width', width);
    if (bad !== null) return { ok: false, message: bad };
  }
  if (height !== undefined) {
    const bad = asked('height', height);
    if (bad !== null) return { ok: false, message: bad };
  }
  let outWidth: number;
  let outHeight: number;
  if (width === undefined && height === undefined) {
    outWidth = even(inWidth * fit);
    outHeight = even(inHeight * fit);
    if (fit < 1) warnings.push(`output ${outWidth}×${outHeight}: the input's ${inWidth}×${inHeight} fitted within ${MAX_OFFLINE_SIDE}×${MAX_OFFLINE_SIDE}`);
  } else {
    outWidth = width ?? even((height! * inWidth) / inHeight);
    outHeight = height ?? even((width! * inHeight) / inWidth);
  }
  return { ok: true, width: outWidth, height: outHeight, backgroundWidth, backgroundHeight, warnings };
}
