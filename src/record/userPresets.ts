/**
 * User presets in the panel: the scene in force saved under a name in localStorage, loaded back,
 * deleted; plus the scene exported to and imported from a JSON file. A preset is stored as the
 * scene file's object (every parameter and the look), not as lil-gui's save() of its controllers:
 * loading then applies everything as one batch, which the simulation checks as a whole (lil-gui's
 * load() sets controllers one by one, and a pair valid only together, θa with θr, would be refused
 * halfway).
 */
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import { downloadBlob, recordingFileName } from '../widget/recorder';
import { readSceneFile } from './sceneFile';
import type { SceneState } from '../widget/sceneState';

export interface UserPresetOptions {
  /** The scene in force, as scene-file text (sceneFileText). */
  current: () => string;
  /** Applies a scene read from a preset or a file. */
  apply: (state: SceneState) => void;
  onMessage: (message: string) => void;
  /** Default window.localStorage (absent or refused: presets live until the page closes). */
  storage?: Storage | null;
  /** Default 'windshield-rain.presets'. */
  key?: string;
}

export interface UserPresets {
  readonly folder: GUI;
  /** Saved preset names. */
  names(): string[];
  save(name: string): boolean;
  load(name: string): boolean;
  remove(name: string): boolean;
  /** Applies a scene file's text (as the import button does). */
  importText(text: string): boolean;
}

function defaultStorage(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null; // storage blocked (sandboxed frame, privacy settings)
  }
}

/** Adds a 'my presets' folder (closed) to `gui`. */
export function addUserPresets(gui: GUI, options: UserPresetOptions): UserPresets {
  const storage = options.storage === undefined ? defaultStorage() : options.storage;
  const key = options.key ?? 'windshield-rain.presets';
  let memory: Record<string, string> = {};
  const read = (): Record<string, string> => {
    if (storage === null) return memory;
    try {
      const parsed: unknown = JSON.parse(storage.getItem(key) ?? '{}');
      if (typeof parsed !== 'object' || parsed === null || Array.isArray(parsed)) return {};
      const out: Record<string, string> = {};
      for (const [name, text] of Object.entries(parsed)) if (typeof text === 'string') out[name] = text;
      return out;
    } catch {
      return {};
    }
  };
  const write = (presets: Record<string, string>): boolean => {
    memory = presets;
    if (storage === null) return true;
    try {
      storage.setItem(key, JSON.stringify(presets));
      return true;
    } catch (error) {
      options.onMessage(`Presets could not be stored (${(error as Error).message}); they last until the page closes.`);
      return false;
    }
  };

  const folder = gui.addFolder('my presets');
  folder.close();
  const model = { name: 'my scene', saved: '', save: () => api.save(model.name), load: () => api.load(model.saved), remove: () => api.remove(model.saved), exportFile: () => exportFile(), importFile: () => picker.click() };
  folder.add(model, 'name').name('name');
  const saveButton = folder.add(model, 'save').name('save current scene');
  let select: Controller = folder.add(model, 'saved', ['']).name('saved');
  folder.add(model, 'load').name('load');
  folder.add(model, 'remove').name('delete');
  folder.add(model, 'exportFile').name('export scene (JSON)…');
  folder.add(model, 'importFile').name('import scene (JSON)…');

  const picker = document.createElement('input');
  picker.type = 'file';
  picker.accept = 'application/json,.json';
  picker.hidden = true;
  folder.domElement.append(picker);
  picker.addEventListener('change', () => {
    const file = picker.files?.[0];
    picker.value = '';
    if (!file) return;
    void file.text().then((text) => api.importText(text));
  });

  const refreshList = (): void => {
    const names = Object.keys(read()).sort();
    if (!names.includes(model.saved)) model.saved = names[0] ?? '';
    select = select.options(names.length > 0 ? names : ['']).name('saved');
    saveButton.domElement.after(select.domElement); // options() rebuilds the list at the end
  };

  const exportFile = (): void => {
    const text = options.current();
    downloadBlob(new Blob([text], { type: 'application/json' }), recordingFileName('json', 'windshield-rain-scene'));
  };

  const api: UserPresets = {
    folder,
    names: () => Object.keys(read()).sort(),
    save(name: string): boolean {
      const trimmed = String(name).trim();
      if (trimmed === '') {
        options.onMessage('A preset needs a name.');
        return false;
      }
      const presets = read();
      presets[trimmed] = options.current();
      const ok = write(presets);
      model.saved = trimmed;
      refreshList();
      options.onMessage(`Preset "${trimmed}" saved.`);
      return ok;
    },
    load(name: string): boolean {
      const text = read()[name];
      if (text === undefined) {
        options.onMessage(name ? `No preset "${name}".` : 'No preset saved yet.');
        return false;
      }
      const state = readSceneFile(text, options.onMessage);
      if (state === null) return false;
      options.apply(state);
      return true;
    },
    remove(name: string): boolean {
      const presets = read();
      if (!(name in presets)) return false;
      delete presets[name];
      write(presets);
      refreshList();
      return true;
    },
    importText(text: string): boolean {
      const state = readSceneFile(text, options.onMessage);
      if (state === null) return false;
      options.apply(state);
      return true;
    },
  };
  refreshList();
  return api;
}
