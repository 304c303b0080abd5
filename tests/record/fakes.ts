// Fakes for the recording panel's pure logic in Node: a lil-gui stand-in with the calls the panel
// makes, a Storage in memory that can be made to refuse, and a document that makes inert inputs.

/** A lil-gui controller stand-in: every call chains, nothing is drawn. */
function fakeController(): Record<string, unknown> {
  const controller: Record<string, unknown> = {
    domElement: { after: () => {} },
  };
  controller.name = () => controller;
  controller.options = () => fakeController();
  controller.onChange = () => controller;
  controller.onFinishChange = () => controller;
  return controller;
}

/** A lil-gui GUI stand-in for addUserPresets (addFolder, add, name, options, close). */
export function fakeGui(): never {
  const folder = {
    domElement: { append: () => {} },
    close: () => folder,
    add: () => fakeController(),
    addFolder: () => folder,
  };
  return { addFolder: () => folder } as never;
}

/** document.createElement('input') for code that makes a hidden file input; restore() puts the old document back. */
export function fakeDocument(): { restore(): void } {
  const g = globalThis as { document?: unknown };
  const before = g.document;
  if (before === undefined) {
    g.document = { createElement: () => ({ addEventListener: () => {}, click: () => {}, files: null, value: '' }) };
  }
  return {
    restore: () => {
      if (before === undefined) delete g.document;
    },
  };
}

/** The error a full localStorage throws. */
export function quotaError(): Error {
  const error = new Error("Failed to execute 'setItem' on 'Storage': Setting the value exceeded the quota.");
  error.name = 'QuotaExceededError';
  return error;
}

/** Storage in memory with the Storage interface; `refuse(key)` says whether setItem(key) throws QuotaExceededError. */
export class FakeStorage implements Storage {
  readonly data = new Map<string, string>();
  refuse: (key: string) => boolean = () => false;
  get length(): number {
    return this.data.size;
  }
  clear(): void {
    this.data.clear();
  }
  getItem(key: string): string | null {
    return this.data.get(key) ?? null;
  }
  key(index: number): string | null {
    return [...this.data.keys()][index] ?? null;
  }
  removeItem(key: string): void {
    this.data.delete(key);
  }
  setItem(key: string, value: string): void {
    if (this.refuse(key)) throw quotaError();
    this.data.set(key, String(value));
  }
}
