/**
 * The whole scene as a JSON file: the object the link holds (parameters, look, split, background
 * address), with every parameter and every look setting written out so the file says what was in
 * force. Reading goes through the link's reader, so a file is checked like a link: what cannot be
 * read is reported (as few messages as a link gets) and left out.
 */
import type { SimParams } from '../sim';
import { clip, describeValue, errorText } from '../sim/describe';
import { LOOK_NAMES, defaultWindshieldSettings, validateLook, type WindshieldSettings } from '../render';
import { cappedMessages, readSceneEntries, type SceneState } from '../widget/sceneState';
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
 * Longest scene file read, in characters (UTF-16 code units, as `text.length` counts them; for a
 * File, its size in bytes). A scene file is a few kilobytes; the cap leaves room for a `data:`
 * picture as its background, as long as any link's, and refuses a file that would take long to
 * read or fill the page's memory.
 */
export const MAX_SCENE_FILE_CHARS = 4_000_000;

/** "3.9 MB" */
function megabytes(size: number): string {
  return `${(size / 1e6).toFixed(1)} MB`;
}

/** Why a file of `size` bytes or characters is refused, or null when it may be read. */
export function sceneFileTooLarge(size: number): string | null {
  if (!(size > MAX_SCENE_FILE_CHARS)) return null;
  return `Scene file: ${megabytes(size)} is more than a scene file holds (at most ${megabytes(MAX_SCENE_FILE_CHARS)}); nothing changed.`;
}

/**
 * The scene in a file's text, or null (with a message) when it is not a scene file. Entries are
 * checked like a link's, in one pass, and reported like a link's: at most MAX_LINK_WARNINGS
 * messages, then one count, every value in them clipped. The look comes back whole: a file holds
 * the whole scene, so a row it lacks (a file written before the row existed) or leaves out takes
 * the file's preset's value or the default, not whatever is on screen.
 */
export function readSceneFile(text: string, report: (message: string) => void): SceneState | null {
  if (typeof text !== 'string') {
    report('Scene file: not text; nothing changed.');
    return null;
  }
  const tooLarge = sceneFileTooLarge(text.length);
  if (tooLarge !== null) {
    report(tooLarge);
    return null;
  }
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (error) {
    report(`Scene file: not JSON (${errorText(error)}); nothing changed.`);
    return null;
  }
  if (typeof data !== 'object' || data === null || Array.isArray(data)) {
    report('Scene file: not a scene (expected an object with params and look); nothing changed.');
    return null;
  }
  const file = data as Partial<Record<keyof SceneFile | 'preset', unknown>>;
  if (file.format !== undefined && file.format !== SCENE_FILE_FORMAT) {
    report(`Scene file: format ${describeValue(file.format)} is not ${SCENE_FILE_FORMAT}; nothing changed.`);
    return null;
  }
  const messages = cappedMessages(report, 'Scene file');
  const warn = messages.warn;
  // the entries as a link holds them, gathered in one pass (no query string rebuilt per entry)
  const entries: [string, string][] = [];
  const add = (group: unknown, name: string): void => {
    if (group === undefined) return;
    if (typeof group !== 'object' || group === null || Array.isArray(group)) {
      warn(`Scene file: ${name} is not an object; ignored.`);
      return;
    }
    for (const [key, value] of Object.entries(group)) {
      if (typeof value === 'number' || typeof value === 'string' || typeof value === 'boolean') entries.push([key, String(value)]);
      else warn(`Scene file: ${clip(key)} = ${describeValue(value)} is not a number, word or flag; ignored.`);
    }
  };
  if (typeof file.preset === 'string') entries.push(['preset', file.preset]);
  add(file.params, 'params');
  add(file.look, 'look');
  if (typeof file.split === 'boolean') entries.push(['split', file.split ? '1' : '0']);
  if (typeof file.background === 'string') entries.push(['bg', file.background]);
  const state = readSceneEntries(entries, warn, 'Scene file');
  // a link leaves the ranges to the player, which would keep the value on screen; a file keeps the fallback
  const look: Record<string, unknown> = { ...defaultWindshieldSettings(), ...presetLook(state.preset ?? 'default') };
  for (const [name, value] of Object.entries(state.look)) {
    const check = validateLook(name, value);
    if (check.ok) look[name] = value;
    else warn(`Scene file: ${check.message}; left out, using ${describeValue(look[name])}.`);
  }
  state.look = look as unknown as WindshieldSettings;
  messages.done();
  return state;
}
