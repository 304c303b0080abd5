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
import { readSceneFile, sceneFileTooLarge } from './sceneFile';
import { clip, describeValue, errorText } from '../sim/describe';
import type { SceneState } from '../widget/sceneState';

export interface UserPresetOptions {
  /** The scene in force, as scene-file text (sceneFileText). */
  current: () => string;
  /** Applies a scene read from a preset or a file. */
  apply: (state: SceneState) => void;
  onMessage: (message: string) => void;
  /**
   * Default window.localStorage (absent, refused or full: presets live until the page closes, and
   * saving says so rather than "saved").
   */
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

/** Whether `error` is a full storage's (reading its name never throws here). */
function isQuotaError(error: unknown): boolean {
  try {
    return (error as { name?: unknown } | null)?.name === 'QuotaExceededError';
  } catch {
    return false;
  }
}

/** Where a store whose text cannot be read as presets keeps that text, beside its key, before storing afresh. */
export const UNREADABLE_SUFFIX = '.unreadable';

/**
 * The saved presets: name → scene-file text, in memory, mirrored to `storage` under `key`. The
 * memory is the truth: while storage holds what it holds, each read picks up what another tab
 * stored; once storage refuses a write (full, blocked), the presets live in memory until the page
 * closes (each write tries storage again), and nothing in them is lost or reported saved. A
 * stored text that is not presets is copied aside (`key` + UNREADABLE_SUFFIX) before anything
 * overwrites it, or, where that fails too, left as it is and never overwritten; stored entries that
 * are not scene texts are kept as they are. Names are any text (`__proto__` included).
 */
export interface PresetStore {
  names(): string[];
  get(name: string): string | undefined;
  /** Saves `text` under `name`; true when storage holds it (false: it lasts until the page closes, and `why` says why). */
  set(name: string, text: string): boolean;
  /** Deletes `name` (false: there was none); storage follows where it can. */
  delete(name: string): boolean;
  /** Why the presets are not in storage (empty while they are). */
  readonly why: string;
}

export function createPresetStore(storage: Storage | null, key: string, onMessage: (message: string) => void): PresetStore {
  const memory = new Map<string, string>();
  // stored entries that are not scene texts: written back as they were
  const kept = new Map<string, unknown>();
  let writable = storage !== null;
  let synced = writable;
  let why = storage === null ? 'this browser does not let the page store them' : '';
  let lastText: string | null | undefined;
  const say = (message: string): void => {
    try {
      onMessage(message);
    } catch {
      // a message hook that throws loses its message, not the presets
    }
  };

  const refresh = (): void => {
    if (storage === null || !writable || !synced) return;
    let text: string | null;
    try {
      text = storage.getItem(key);
    } catch (error) {
      writable = false;
      why = `the browser refused to read them (${errorText(error)})`;
      say(`Saved presets could not be read (${errorText(error)}); presets saved now last until the page closes.`);
      return;
    }
    if (text === lastText) return;
    lastText = text;
    memory.clear();
    kept.clear();
    if (text === null) return;
    let data: unknown;
    let reason = '';
    try {
      data = JSON.parse(text);
    } catch (error) {
      reason = `not JSON: ${errorText(error)}`;
    }
    if (typeof data === 'object' && data !== null && !Array.isArray(data)) {
      for (const [name, value] of Object.entries(data)) {
        if (typeof value === 'string') memory.set(name, value);
        else kept.set(name, value);
      }
      if (kept.size > 0) say(`${kept.size} saved ${kept.size === 1 ? 'preset is' : 'presets are'} not a scene; left in storage as ${kept.size === 1 ? 'it is' : 'they are'}.`);
      return;
    }
    if (reason === '') reason = `${describeValue(data)} is not a list of presets`;
    // not presets at all: copy the text aside before a save overwrites it
    try {
      storage.setItem(key + UNREADABLE_SUFFIX, text);
      say(`Saved presets could not be read (${reason}); the stored text is kept under "${key}${UNREADABLE_SUFFIX}" and presets are stored afresh.`);
    } catch (error) {
      writable = false;
      why = 'the presets stored before could not be read, and are left as they are';
      say(`Saved presets could not be read (${reason}) nor copied aside (${errorText(error)}); they are left in storage as they are, and presets saved now last until the page closes.`);
    }
  };

  const persist = (): boolean => {
    if (storage === null || !writable) return false;
    const text = JSON.stringify(Object.fromEntries([...kept, ...memory]));
    try {
      storage.setItem(key, text);
      lastText = text;
      synced = true;
      why = '';
      return true;
    } catch (error) {
      synced = false;
      const full = isQuotaError(error);
      why = `${full ? 'storage is full' : 'the browser refused to store them'} (${errorText(error)})`;
      return false;
    }
  };

  refresh();
  return {
    names(): string[] {
      refresh();
      return [...memory.keys()].sort();
    },
    get(name: string): string | undefined {
      refresh();
      return memory.get(name);
    },
    set(name: string, text: string): boolean {
      refresh();
      memory.set(name, text);
      kept.delete(name);
      return persist();
    },
    delete(name: string): boolean {
      refresh();
      if (!memory.has(name)) return false;
      memory.delete(name);
      if (!persist() && storage !== null) say(`Preset ${describeValue(name)} deleted until the page closes: ${why}.`);
      return true;
    },
    get why(): string {
      return why;
    },
  };
}

/** Adds a 'my presets' folder (closed) to `gui`. */
export function addUserPresets(gui: GUI, options: UserPresetOptions): UserPresets {
  const storage = options.storage === undefined ? defaultStorage() : options.storage;
  const store = createPresetStore(storage, options.key ?? 'windshield-rain.presets', options.onMessage);

  const folder = gui.addFolder('my presets');
  folder.close();
  const model = { name: 'my scene', saved: '', save: () => api.save(model.name), load: () => api.load(model.saved), remove: () => api.remove(model.saved), exportFile: () => exportFile(), importFile: () => filePicker().click() };
  folder.add(model, 'name').name('name');
  const saveButton = folder.add(model, 'save').name('save current scene');
  let select: Controller = folder.add(model, 'saved', ['']).name('saved');
  folder.add(model, 'load').name('load');
  folder.add(model, 'remove').name('delete');
  folder.add(model, 'exportFile').name('export scene (JSON)…');
  folder.add(model, 'importFile').name('import scene (JSON)…');

  // the file input, made on the first import
  let picker: HTMLInputElement | null = null;
  const filePicker = (): HTMLInputElement => {
    if (picker !== null) return picker;
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = 'application/json,.json';
    input.hidden = true;
    folder.domElement.append(input);
    input.addEventListener('change', () => {
      const file = input.files?.[0];
      input.value = '';
      if (!file) return;
      // refused by its size before a byte is read: a huge file never reaches the page's memory
      const tooLarge = sceneFileTooLarge(file.size);
      if (tooLarge !== null) {
        options.onMessage(tooLarge);
        return;
      }
      file.text().then(
        (text) => api.importText(text),
        (error: unknown) => options.onMessage(`Scene file: ${clip(file.name)} could not be read (${errorText(error)}); nothing changed.`),
      );
    });
    picker = input;
    return input;
  };

  const refreshList = (): void => {
    const names = store.names();
    if (!names.includes(model.saved)) model.saved = names[0] ?? '';
    select = select.options(names.length > 0 ? names : ['']).name('saved');
    saveButton.domElement.after(select.domElement); // options() rebuilds the list at the end
  };

  const exportFile = (): void => {
    const text = options.current();
    downloadBlob(new Blob([text], { type: 'application/json' }), recordingFileName('json', 'windshield-rain-scene'));
  };

  const apply = (state: SceneState | null): boolean => {
    if (state === null) return false;
    try {
      options.apply(state);
    } catch (error) {
      options.onMessage(`The scene could not be applied (${errorText(error)}).`);
      return false;
    }
    return true;
  };

  const api: UserPresets = {
    folder,
    names: () => store.names(),
    save(name: string): boolean {
      const trimmed = String(name).trim();
      if (trimmed === '') {
        options.onMessage('A preset needs a name.');
        return false;
      }
      const stored = store.set(trimmed, options.current());
      model.saved = trimmed;
      refreshList();
      const shown = describeValue(trimmed);
      options.onMessage(stored ? `Preset ${shown} saved.` : `Preset ${shown} kept until the page closes: ${store.why}.`);
      return stored;
    },
    load(name: string): boolean {
      const text = store.get(name);
      if (text === undefined) {
        options.onMessage(name ? `No preset ${describeValue(name)}.` : 'No preset saved yet.');
        return false;
      }
      return apply(readSceneFile(text, options.onMessage));
    },
    remove(name: string): boolean {
      if (!store.delete(name)) return false;
      refreshList();
      return true;
    },
    importText(text: string): boolean {
      return apply(readSceneFile(text, options.onMessage));
    },
  };
  refreshList();
  return api;
}
