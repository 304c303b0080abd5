// What still threw out of the API (issue 27, item 11): a canvas Proxy whose traps throw given to
// setBackground(), a throwing getter inside createWindshield's `settings`, and a throwing getter in
// record()'s options. Each is now a message and a safe fallback; the windshield runs on.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { cleanup, openWindshield } from '../helpers/widgetHelpers';

afterEach(async () => {
  await cleanup();
  vi.restoreAllMocks();
});

const open = (options = {}): ReturnType<typeof openWindshield> => openWindshield({ paused: true, ...options }, { width: 64, height: 32 });

const trap = (name: string) => (): never => {
  throw new Error(`${name} trap`);
};

describe('setBackground() with a canvas that is not one', () => {
  it('a Proxy whose traps throw: a message, the road, and frames still drawn', () => {
    const { windshield, messages } = open();
    const canvas = new Proxy(document.createElement('canvas'), {
      get: trap('get'),
      has: trap('has'),
      getPrototypeOf: trap('getPrototypeOf'),
      getOwnPropertyDescriptor: trap('getOwnPropertyDescriptor'),
      ownKeys: trap('ownKeys'),
    });
    expect(() => windshield.setBackground({ kind: 'canvas', canvas })).not.toThrow();
    expect(messages.some((m) => m.includes('The canvas given is not a canvas element') && m.includes('road scene'))).toBe(true);
    expect(windshield.player.backgroundRequest).toEqual({ kind: 'road' });
    expect(() => windshield.player.renderNow()).not.toThrow();
    expect(messages.some((m) => m.startsWith('Rendering failed'))).toBe(false);
  });

  it('a Proxy that passes every read on to a canvas: refused the same way, before any frame meets it', () => {
    const { windshield, messages } = open();
    const canvas = new Proxy(document.createElement('canvas'), {});
    windshield.setBackground({ kind: 'canvas', canvas });
    expect(windshield.player.backgroundRequest).toEqual({ kind: 'road' });
    windshield.player.renderNow(1 / 30);
    windshield.player.renderNow(1 / 30);
    expect(messages.filter((m) => m.includes('canvas'))).toHaveLength(1);
    expect(messages.some((m) => m.startsWith('Rendering failed'))).toBe(false);
    // a real canvas is still taken
    windshield.setBackground({ kind: 'canvas', canvas: document.createElement('canvas') });
    expect(windshield.player.backgroundRequest.kind).toBe('canvas');
  });
});

describe('createWindshield() settings', () => {
  it('a getter that throws inside settings: left out with a message, the rest applied', () => {
    const settings = {
      brightness: 1.25,
      get refractionContrast(): number {
        throw new Error('settings getter');
      },
    };
    let opened: ReturnType<typeof open> | undefined;
    expect(() => (opened = open({ settings }))).not.toThrow();
    const { windshield, messages } = opened!;
    expect(messages.some((m) => m.startsWith('settings:') && m.includes('refractionContrast') && m.includes('could not be read'))).toBe(true);
    expect(windshield.settings.brightness).toBe(1.25);
    expect(Number.isFinite(windshield.settings.refractionContrast)).toBe(true);
    expect(() => windshield.player.renderNow()).not.toThrow();
  });

  it('settings that is a Proxy whose traps throw: a message and the scene look', () => {
    const settings = new Proxy({}, { get: trap('get'), ownKeys: trap('ownKeys'), getOwnPropertyDescriptor: trap('getOwnPropertyDescriptor') });
    let opened: ReturnType<typeof open> | undefined;
    expect(() => (opened = open({ settings }))).not.toThrow();
    expect(opened!.messages.some((m) => m.startsWith('settings:'))).toBe(true);
  });
});

describe('record() options', () => {
  it("a getter that throws: a message and the option's default, not the getter's error", async () => {
    const { windshield, messages } = open();
    const options = {
      get format(): 'webm' {
        throw new Error('record getter');
      },
    };
    const outcome = await windshield.record(options).then(
      () => 'recording',
      (error: unknown) => (error instanceof Error ? error.message : String(error)),
    );
    expect(outcome).not.toBe('record getter');
    expect(messages).toContain('record: format: the option could not be read; using its default.');
    if (outcome === 'recording') {
      windshield.player.renderNow(1 / 30);
      await windshield.stop();
    }
  });
});
