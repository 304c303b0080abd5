// Hostile scene files (the import button, a stored preset): read in one linear pass, refused above
// a size cap, and reported like a link, at most MAX_LINK_WARNINGS messages and one count, every
// value in them clipped.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { resolveScene, type OfflineScene } from '../../src/record/scene';
import { MAX_SCENE_FILE_CHARS, readSceneFile, sceneFileText } from '../../src/record/sceneFile';
import { MAX_LINK_WARNINGS } from '../../src/widget/sceneState';
import { defaultWindshieldSettings } from '../../src/render/settings';
import { baseSceneParams } from '../../src/widget/presets';

function read(file: unknown): { state: ReturnType<typeof readSceneFile>; warnings: string[] } {
  const warnings: string[] = [];
  const state = readSceneFile(typeof file === 'string' ? file : JSON.stringify(file), (m) => warnings.push(m));
  return { state, warnings };
}

afterEach(() => vi.restoreAllMocks());

describe('readSceneFile, hostile files', () => {
  it('50,000 unknown keys are read in one pass: no query string rebuilt per entry, a screenful of messages and one count', () => {
    const set = vi.spyOn(URLSearchParams.prototype, 'set');
    const append = vi.spyOn(URLSearchParams.prototype, 'append');
    const params = Object.fromEntries(Array.from({ length: 50_000 }, (_, i) => [`bogus${i}`, 1]));
    const { state, warnings } = read({ params: { ...params, rainRate: 9 } });
    expect(state!.params).toEqual({ rainRate: 9 });
    // a URLSearchParams.set() per entry scans the whole query each time: 50,000 entries, 50,000² steps
    expect(set.mock.calls.length + append.mock.calls.length).toBeLessThan(10);
    expect(warnings).toHaveLength(MAX_LINK_WARNINGS + 1);
    expect(warnings[0]).toBe('Scene file: unknown setting "bogus0"; ignored.');
    expect(warnings.at(-1)).toBe(`Scene file: ${50_000 - MAX_LINK_WARNINGS} more unreadable entries ignored.`);
  });

  it('10,000 object-valued keys give a screenful of messages and one count, not 10,000', () => {
    const look = Object.fromEntries(Array.from({ length: 10_000 }, (_, i) => [`k${i}`, { deep: [i] }]));
    const { warnings } = read({ look });
    expect(warnings).toHaveLength(MAX_LINK_WARNINGS + 1);
    expect(warnings[0]).toBe('Scene file: k0 = {"deep":[0]} is not a number, word or flag; ignored.');
    expect(warnings.at(-1)).toBe(`Scene file: ${10_000 - MAX_LINK_WARNINGS} more unreadable entries ignored.`);
  });

  it("the file's own messages and the link reader's share one cap", () => {
    const params: Record<string, unknown> = {};
    for (let i = 0; i < 15; i++) params[`odd${i}`] = [i];
    for (let i = 0; i < 15; i++) params[`unknown${i}`] = i;
    const { warnings } = read({ params, look: { toneMapping: 'sepia' } });
    expect(warnings).toHaveLength(MAX_LINK_WARNINGS + 1);
    expect(warnings.at(-1)).toBe(`Scene file: ${15 + 15 + 1 - MAX_LINK_WARNINGS} more unreadable entries ignored.`);
  });

  it('a huge value or key is clipped in its message', () => {
    const { state, warnings } = read({ params: { tilt: Array.from({ length: 100_000 }, (_, i) => i), ['x'.repeat(1_000_000)]: {}, rainRate: 'y'.repeat(1_000_000) }, look: { toneMapping: 'z'.repeat(500_000) } });
    expect(state).not.toBeNull();
    expect(warnings).toHaveLength(4);
    for (const warning of warnings) expect(warning.length).toBeLessThan(300);
    expect(warnings[0]).toMatch(/^Scene file: tilt = \[0,1,2,.*… is not a number, word or flag; ignored\.$/);
  });

  it(`a text longer than ${MAX_SCENE_FILE_CHARS} characters is refused before it is parsed`, () => {
    const parse = vi.spyOn(JSON, 'parse');
    const big = JSON.stringify({ params: { rainRate: 8 }, look: {}, padding: 'p'.repeat(MAX_SCENE_FILE_CHARS) });
    const { state, warnings } = read(big);
    expect(state).toBeNull();
    expect(parse).not.toHaveBeenCalled();
    expect(warnings).toEqual([expect.stringMatching(/^Scene file: 4\.0 MB is more than a scene file holds \(at most 4\.0 MB\); nothing changed\.$/)]);
    // a real scene file is far below the cap
    const text = sceneFileText(baseSceneParams(), defaultWindshieldSettings(), true, 'https://example.com/clip.mp4');
    expect(text.length).toBeLessThan(MAX_SCENE_FILE_CHARS / 100);
    expect(read(text).warnings).toEqual([]);
  });

  it('a format field of any size is clipped in its refusal', () => {
    const { state, warnings } = read({ format: 'f'.repeat(1_000_000) });
    expect(state).toBeNull();
    expect(warnings).toHaveLength(1);
    expect(warnings[0].length).toBeLessThan(200);
  });
});

describe('scene files and scenes: no prototype pollution (issue 25, item 7)', () => {
  const hostile = '{"__proto__": {"polluted": 1}, "constructor": {"prototype": {"polluted": 2}}, "params": {"__proto__": {"polluted": 3, "rainRate": 999}, "constructor": {"prototype": {"polluted": 4}}, "prototype": {"polluted": 5}, "rainRate": 7}, "look": {"__proto__": {"exposure": 9}}}';

  it('readSceneFile: __proto__, constructor and prototype keys set nothing on any object, and the rest is read', () => {
    const warnings: string[] = [];
    const state = readSceneFile(hostile, (m) => warnings.push(m));
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(Object.prototype.hasOwnProperty.call(Object.prototype, 'polluted')).toBe(false);
    expect(state!.params.rainRate).toBe(7);
    expect((state!.params as unknown as Record<string, unknown>).polluted).toBeUndefined();
    expect(warnings.length).toBeGreaterThan(0); // the odd keys are reported, not taken
  });

  it('resolveScene: the same keys in a scene object set nothing either', () => {
    const scene = JSON.parse(hostile) as OfflineScene;
    const resolved = resolveScene(scene);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(resolved.params.rainRate).toBe(7);
    expect((resolved.params as unknown as Record<string, unknown>).polluted).toBeUndefined();
  });
});
