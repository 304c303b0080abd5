/**
 * The whole scene as a JSON file: the object the link holds (parameters, look, split, background
 * address), with every parameter and every look setting written out so the file says what was in
 * force. Reading goes through the link's reader, so a file is checked like a link: what cannot be
 * read is reported and left out.
 */
import type { SimParams } from '../sim';
import { describeValue } from '../sim/describe';
import { LOOK_NAMES, defaultWindshieldSettings, validateLook, type WindshieldSettings } from '../render';
import { readSceneState, type SceneState } from '../widget/sceneState';
import { presetLook } from '../widget/presets';

export const SCENE_FILE_FORMAT = 'windshield-rain-scene';

export interface SceneFile {
  format: typeof SCENE_FILE_FORMAT;
  version: 1;
  params: SimParams;
  look: Partial<WindshieldSettings>;
  split: boolean;
  /** A background address ('webcam' for the camera); absent for the road or a local file. */
  background?: string;
}

/** The file's text for the scene in force. */
export function sceneFileText(params: Readonly<SimParams>, look: Readonly<WindshieldSettings>, split: boolean, background?: string): string {
  const file: SceneFile = {
    format: SCENE_FILE_FORMAT,
    version: 1,
    params: { ...params },
    look: Object.fromEntries(LOOK_NAMES.map((name) => [name, look[name]])),
    split,
  };
  if (background !== undefined) file.background = background;
  return JSON.stringify(file, null, 2) + '\n';
}

/**
 * The scene in a file's text, or null (with a message) when it is not a scene file. Entries are
 * checked like a link's; each one left out is reported through `warn`. The look comes back whole:
 * a file holds the whole scene, so a row it lacks (a file written before the row existed) or
 * leaves out takes the file's preset's value or the default, not whatever is on screen.
 */
export function readSceneFile(text: string, warn: (message: string) => void): SceneState | null {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (error) {
    warn(`Scene file: not JSON (${(error as Error).message}); nothing changed.`);
    return null;
  }
  if (typeof data !== 'object' || data === null || Array.isArray(data)) {
    warn('Scene file: not a scene (expected an object with params and look); nothing changed.');
    return null;
  }
  const file = data as Partial<Record<keyof SceneFile | 'preset', unknown>>;
  if (file.format !== undefined && file.format !== SCENE_FILE_FORMAT) {
    warn(`Scene file: format ${JSON.stringify(file.format)} is not ${SCENE_FILE_FORMAT}; nothing changed.`);
    return null;
  }
  const query = new URLSearchParams();
  const add = (group: unknown, name: string): void => {
    if (group === undefined) return;
    if (typeof group !== 'object' || group === null || Array.isArray(group)) {
      warn(`Scene file: ${name} is not an object; ignored.`);
      return;
    }
    for (const [key, value] of Object.entries(group)) {
      if (typeof value === 'number' || typeof value === 'string' || typeof value === 'boolean') query.set(key, String(value));
      else warn(`Scene file: ${key} = ${JSON.stringify(value)} is not a number, word or flag; ignored.`);
    }
  };
  if (typeof file.preset === 'string') query.set('preset', file.preset);
  add(file.params, 'params');
  add(file.look, 'look');
  if (typeof file.split === 'boolean') query.set('split', file.split ? '1' : '0');
  if (typeof file.background === 'string') query.set('bg', file.background);
  const state = readSceneState(query.toString(), (message) => warn(message.replace(/^Link:/, 'Scene file:')));
  // a link leaves the ranges to the player, which would keep the value on screen; a file keeps the fallback
  const look: Record<string, unknown> = { ...defaultWindshieldSettings(), ...presetLook(state.preset ?? 'default') };
  for (const [name, value] of Object.entries(state.look)) {
    const check = validateLook(name, value);
    if (check.ok) look[name] = value;
    else warn(`Scene file: ${check.message}; left out, using ${describeValue(look[name])}.`);
  }
  state.look = look as unknown as WindshieldSettings;
  return state;
}
