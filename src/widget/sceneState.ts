/**
 * The scene in the query string: only what differs from the base scene, so a link is short and
 * reopens the scene as it was. Keys are the parameter names of PARAM_SPECS, the look settings,
 * `split`, `bg` (road, night, webcam, or a video/picture URL) and, on input only, `preset` and `glass`
 * (a glass preset: its angles and drop shape; angles given in the link win). The demo keeps it in
 * its address bar; the record page reads and writes it in scene files.
 */
import { GLASS_PRESETS, PARAM_NAMES, PARAM_SPECS, type GlassPresetName, type ParamName, type SimParams } from '../sim';
import { LOOK_NAMES, LOOK_SPECS, defaultWindshieldSettings, isLookName, type WindshieldSettings } from '../render';
import { clip, parseDecimal } from '../sim/describe';
import { glassParams } from './glassPresets';
import { SCENE_PRESETS, baseSceneParams, type ScenePresetName } from './presets';
import type { BackgroundSpec } from '../background';

/** Messages a link's unreadable entries get at most; the rest are counted in one more. */
export const MAX_LINK_WARNINGS = 20;

const PARAM_NAME_SET: ReadonlySet<string> = new Set(PARAM_NAMES);

export interface SceneState {
  params: Partial<SimParams>;
  look: Partial<WindshieldSettings>;
  split?: boolean;
  /** A background URL ('webcam' for the camera); absent for the road. */
  background?: string;
  preset?: ScenePresetName;
}

/**
 * A scene's messages, capped: the first few go through, the rest are counted, and `done()` says
 * the count in one more message, named by where the entries came from ('Link', 'Scene file').
 */
export interface SceneMessages {
  warn(message: string): void;
  /** Says how many messages were held back, once, if any were. */
  done(): void;
}

/** `report` capped at MAX_LINK_WARNINGS messages, then one count: "Link: 12 more unreadable entries ignored." */
export function cappedMessages(report: (message: string) => void, source = 'Link', max = MAX_LINK_WARNINGS): SceneMessages {
  let said = 0;
  let unsaid = 0;
  return {
    warn(message: string): void {
      if (said < max) {
        said++;
        report(message);
      } else unsaid++;
    },
    done(): void {
      if (unsaid > 0) report(`${source}: ${unsaid} more unreadable ${unsaid === 1 ? 'entry' : 'entries'} ignored.`);
      unsaid = 0;
    },
  };
}

/**
 * Reads the query string; every value that cannot be read is reported through `warn` and left out
 * (values are only parsed here: the player checks their ranges and reports what it rejects).
 * Numbers are plain decimals (no hex, no Infinity); keywords are read in any case.
 */
export function readSceneState(search: string, report: (message: string) => void): SceneState {
  // a link of thousands of bad entries gets a screenful of messages, then one count
  const messages = cappedMessages(report, 'Link');
  const state = readSceneEntries(new URLSearchParams(search), messages.warn, 'Link');
  messages.done();
  return state;
}

/**
 * The scene in `[key, text]` entries, as a link holds them (readSceneState) or a scene file
 * gives them (readSceneFile): one pass, each entry read once, later entries winning. Every message
 * starts with `source` and goes to `warn` (cap it with cappedMessages); quoted text is clipped.
 */
export function readSceneEntries(entries: Iterable<readonly [string, string]>, warn: (message: string) => void, source = 'Link'): SceneState {
  const state: SceneState = { params: {}, look: {} };
  const params = state.params as Record<string, unknown>;
  const look = state.look as Record<string, unknown>;
  let glass: Partial<SimParams> | null = null;
  const quoted = (raw: string): string => JSON.stringify(clip(raw));
  for (const [key, raw] of entries) {
    const value = raw.trim();
    if (PARAM_NAME_SET.has(key)) {
      const spec = PARAM_SPECS[key as ParamName];
      if (spec.kind === 'number') {
        const number = parseDecimal(value);
        if (!Number.isFinite(number)) warn(`${source}: ${key}=${quoted(raw)} is not a number; ignored.`);
        else params[key] = number;
      } else params[key] = value.toLowerCase(); // checked by the simulation
    } else if (isLookName(key)) {
      const kind = LOOK_SPECS[key].kind;
      if (kind === 'flag') {
        const flag = readFlag(value);
        if (flag === null) warn(`${source}: ${key}=${quoted(raw)} is not true or false; ignored.`);
        else look[key] = flag;
      } else if (kind === 'choice') look[key] = value.toLowerCase(); // checked by the player
      else {
        const number = parseDecimal(value);
        if (!Number.isFinite(number)) warn(`${source}: ${key}=${quoted(raw)} is not a number; ignored.`);
        else look[key] = number;
      }
    } else if (key === 'glass') {
      const name = value.toLowerCase();
      if (Object.prototype.hasOwnProperty.call(GLASS_PRESETS, name)) glass = glassParams(name as GlassPresetName);
      else warn(`${source}: glass=${quoted(raw)} is not one of ${Object.keys(GLASS_PRESETS).join(', ')}; ignored.`);
    } else if (key === 'split') {
      const flag = readFlag(value);
      if (flag === null) warn(`${source}: split=${quoted(raw)} is not true or false; ignored.`);
      else state.split = flag;
    } else if (key === 'bg') {
      state.background = value;
    } else if (key === 'preset') {
      if (Object.prototype.hasOwnProperty.call(SCENE_PRESETS, value)) state.preset = value as ScenePresetName;
      else warn(`${source}: preset=${quoted(raw)} is not one of ${Object.keys(SCENE_PRESETS).join(', ')}; ignored.`);
    } else {
      warn(`${source}: unknown setting ${quoted(key)}; ignored.`);
    }
  }
  // a glass preset fills in the angles and shape the link does not give itself
  if (glass !== null) state.params = { ...glass, ...state.params };
  return state;
}

function readFlag(value: string): boolean | null {
  const text = value.toLowerCase();
  if (text === '1' || text === 'true' || text === '') return true;
  if (text === '0' || text === 'false') return false;
  return null;
}

/** The query string (with its '?', or '' for the base scene) of the scene in force. */
export function writeSceneState(
  params: Readonly<SimParams>,
  look: Readonly<WindshieldSettings>,
  split: boolean,
  background: BackgroundSpec,
): string {
  const base = baseSceneParams();
  const baseLook = defaultWindshieldSettings();
  const query = new URLSearchParams();
  for (const name of PARAM_NAMES) {
    if (params[name] !== base[name]) query.set(name, String(params[name]));
  }
  for (const name of LOOK_NAMES) {
    if (look[name] !== baseLook[name]) query.set(name, String(look[name]));
  }
  if (split) query.set('split', '1');
  // files cannot travel in a link; addresses and the camera can
  if (background.kind === 'webcam') query.set('bg', 'webcam');
  else if (background.kind === 'road' && background.lighting === 'night') query.set('bg', 'night');
  else if ((background.kind === 'video' || background.kind === 'image') && background.url !== undefined && background.file === undefined) {
    query.set('bg', background.url);
  }
  const text = query.toString();
  return text === '' ? '' : `?${text}`;
}
