// User presets when storage is full, refuses, or holds something unreadable: no preset is lost
// while the panel says "saved", a store that cannot be read is never overwritten unseen, and any
// name is a name (`__proto__` included). Node, with a lil-gui stand-in and a Storage fake.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { defaultWindshieldSettings } from '../../src/render/settings';
import { baseSceneParams } from '../../src/widget/presets';
import { sceneFileText } from '../../src/record/sceneFile';
import { addUserPresets } from '../../src/record/userPresets';
import type { SceneState } from '../../src/widget/sceneState';
import { FakeStorage, fakeDocument, fakeGui } from './fakes';

const KEY = 'windshield-rain.presets';

function panel(storage: Storage | null, rainRate = 12) {
  const applied: SceneState[] = [];
  const messages: string[] = [];
  const presets = addUserPresets(fakeGui(), {
    storage,
    current: () => sceneFileText({ ...baseSceneParams(), rainRate }, defaultWindshieldSettings(), false),
    apply: (s) => applied.push(s),
    onMessage: (m) => messages.push(m),
  });
  return { presets, applied, messages };
}

let document: { restore(): void };
beforeEach(() => {
  document = fakeDocument();
});
afterEach(() => document.restore());

describe('user presets, storage that refuses', () => {
  it('a full storage keeps the preset in memory, says so instead of "saved", and loads it back', () => {
    const storage = new FakeStorage();
    storage.refuse = () => true;
    const { presets, applied, messages } = panel(storage, 17);
    expect(presets.save('wet')).toBe(false);
    expect(messages).toHaveLength(1);
    expect(messages[0]).not.toMatch(/saved/);
    expect(messages[0]).toMatch(/^Preset "wet" kept until the page closes: storage is full \(.*quota/);
    expect(presets.names()).toEqual(['wet']);
    expect(presets.load('wet')).toBe(true);
    expect(applied[0].params.rainRate).toBe(17);
    // a second one joins the first, still in memory; deleting one keeps the other
    expect(presets.save('dry')).toBe(false);
    expect(presets.names()).toEqual(['dry', 'wet']);
    expect(presets.remove('dry')).toBe(true);
    expect(presets.names()).toEqual(['wet']);
    // storage accepts again: the next save stores everything kept so far
    storage.refuse = () => false;
    expect(presets.save('drizzle')).toBe(true);
    expect(messages.at(-1)).toBe('Preset "drizzle" saved.');
    expect(Object.keys(JSON.parse(storage.getItem(KEY)!)).sort()).toEqual(['drizzle', 'wet']);
  });

  it('without storage (blocked), presets last the visit and saving says so', () => {
    const { presets, messages } = panel(null);
    expect(presets.save('visit')).toBe(false);
    expect(messages.at(-1)).toMatch(/^Preset "visit" kept until the page closes/);
    expect(presets.names()).toEqual(['visit']);
  });
});

describe('user presets, a store that cannot be read', () => {
  it('a corrupted store is reported and copied aside before the first save overwrites it', () => {
    const storage = new FakeStorage();
    storage.setItem(KEY, '{"half a preset": "{\\"format');
    const { presets, messages } = panel(storage);
    expect(messages).toHaveLength(1);
    expect(messages[0]).toMatch(/^Saved presets could not be read \(not JSON/);
    expect(messages[0]).toContain(`${KEY}.unreadable`);
    expect(storage.getItem(`${KEY}.unreadable`)).toBe('{"half a preset": "{\\"format');
    expect(presets.names()).toEqual([]);
    expect(presets.save('fresh')).toBe(true);
    expect(Object.keys(JSON.parse(storage.getItem(KEY)!))).toEqual(['fresh']);
  });

  it('a corrupted store that cannot be copied aside is left as it is; new presets stay in memory', () => {
    const storage = new FakeStorage();
    storage.setItem(KEY, '[1, 2, 3]');
    storage.refuse = () => true;
    const { presets, messages } = panel(storage);
    expect(messages[0]).toMatch(/^Saved presets could not be read .* left in storage as they are/);
    expect(presets.save('mine')).toBe(false);
    expect(messages.at(-1)).toMatch(/^Preset "mine" kept until the page closes/);
    storage.refuse = () => false; // even once storage would take it, the unread text is not overwritten
    expect(presets.save('mine too')).toBe(false);
    expect(storage.getItem(KEY)).toBe('[1, 2, 3]');
    expect(presets.names()).toEqual(['mine', 'mine too']);
  });

  it('stored entries that are not scene texts are reported and written back as they were', () => {
    const storage = new FakeStorage();
    storage.setItem(KEY, JSON.stringify({ odd: { not: 'a scene' } }));
    const { presets, messages } = panel(storage);
    expect(messages).toEqual(['1 saved preset is not a scene; left in storage as it is.']);
    expect(presets.save('new')).toBe(true);
    expect(JSON.parse(storage.getItem(KEY)!)).toMatchObject({ odd: { not: 'a scene' } });
  });
});

describe('user presets, any name', () => {
  it('a preset named __proto__ is stored, listed and loaded like any other', () => {
    const storage = new FakeStorage();
    const first = panel(storage, 3);
    expect(first.presets.save('__proto__')).toBe(true);
    expect(first.messages.at(-1)).toBe('Preset "__proto__" saved.');
    expect(first.presets.names()).toEqual(['__proto__']);
    expect(Object.keys(JSON.parse(storage.getItem(KEY)!))).toEqual(['__proto__']);
    // the next visit finds it
    const again = panel(storage);
    expect(again.presets.names()).toEqual(['__proto__']);
    expect(again.presets.load('__proto__')).toBe(true);
    expect(again.applied[0].params.rainRate).toBe(3);
    expect(again.presets.load('constructor')).toBe(false);
    expect(again.presets.remove('__proto__')).toBe(true);
    expect(again.presets.names()).toEqual([]);
  });
});
