/**
 * The whole scene as a JSON file: the object the link holds (parameters, look, split, background
 * address), with every parameter written out so the file says what was in force. Reading goes
 * through the link's reader, so a file is checked exactly like a link: what cannot be read is
 * reported and left out.
 */
import type { SimParams } from '../sim';
import type { WindshieldSettings } from '../render';
import { readSceneState, type SceneState } from '../demo/urlState';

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
    look: { refractionContrast: look.refractionContrast, brightness: look.brightness, mist: look.mist, specular: look.specular, debugView: look.debugView },
    split,
  };
  if (background !== undefined) file.background = background;
  return JSON.stringify(file, null, 2) + '\n';
}

/**
 * The scene in a file's text, or null (with a message) when it is not a scene file. Entries are
 * checked like a link's; each one left out is reported through `warn`.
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
  return readSceneState(query.toString(), (message) => warn(message.replace(/^Link:/, 'Scene file:')));
}
