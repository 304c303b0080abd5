// The demo's link reader fed garbage: every bad value is reported once and left out, nothing is
// taken that the player would have to guess at, and a written link reads back to the same scene.
import { describe, expect, it } from 'vitest';
import { MAX_LINK_WARNINGS, readSceneState, writeSceneState } from '../../src/widget/sceneState';
import { defaultWindshieldSettings } from '../../src/render';
import { baseSceneParams } from '../../src/widget/presets';

function read(search: string): { state: ReturnType<typeof readSceneState>; warnings: string[] } {
  const warnings: string[] = [];
  const state = readSceneState(search, (m) => warnings.push(m));
  return { state, warnings };
}

describe('readSceneState', () => {
  it('reports each unreadable value once and leaves it out', () => {
    const { state, warnings } = read(
      '?rainRate=abc&carSpeed=0x10&crosswind=Infinity&tilt=&seed=12px&glass=%3Cscript%3Ealert(1)%3C%2Fscript%3E' +
        '&brightness=lots&mist=maybe&split=perhaps&preset=__proto__&%3Cimg%20src%3Dx%3E=1',
    );
    expect(state.params).toEqual({});
    expect(state.look).toEqual({});
    expect(state.split).toBeUndefined();
    expect(state.preset).toBeUndefined();
    expect(warnings).toHaveLength(11);
    for (const key of ['rainRate', 'carSpeed', 'crosswind', 'tilt', 'seed', 'glass', 'brightness', 'mist', 'split', 'preset', '<img src=x>']) {
      expect(warnings.filter((w) => w.startsWith(`Link: ${key}=`) || w.includes(`"${key}"`)), key).toHaveLength(1);
    }
    expect(warnings.find((w) => w.startsWith('Link: glass='))).toContain('is not one of untreated, silicone, fas, ods, superhydrophobic');
  });

  it('reads plain decimals with spaces, keywords in any case, and a glass preset by name', () => {
    const { state, warnings } = read('?rainRate=%2012%20&carSpeed=1e2&crosswind=-.5&wiperMode=LOW&debugView=Trail&mist=FALSE&split=TRUE&glass=ODS');
    expect(warnings).toEqual([]);
    expect(state.params).toEqual({ rainRate: 12, carSpeed: 100, crosswind: -0.5, wiperMode: 'low', advancingAngle: 105, recedingAngle: 90, dropShape: 'hemisphere' });
    expect(state.look).toEqual({ debugView: 'trail', mist: false });
    expect(state.split).toBe(true);
  });

  it('angles given in the link win over its glass preset', () => {
    const { state } = read('?recedingAngle=70&glass=fas');
    expect(state.params).toEqual({ advancingAngle: 115, recedingAngle: 70, dropShape: 'hemisphere' });
  });

  it('passes values the player must range-check through as numbers, not text', () => {
    const { state, warnings } = read('?rainRate=1e3&brightness=99&debugView=%3Cb%3E');
    expect(warnings).toEqual([]);
    expect(state.params).toEqual({ rainRate: 1000 });
    expect(state.look).toEqual({ brightness: 99, debugView: '<b>' });
  });
});

describe('writeSceneState', () => {
  it('round-trips a scene with an awkward background address', () => {
    const params = { ...baseSceneParams(), rainRate: 22.5, crosswind: -12, wiperMode: 'high' as const };
    const look = { ...defaultWindshieldSettings(), mist: false };
    const url = 'https://example.com/clips/a&b=<c> "d".mp4?x=1#t=2';
    const query = writeSceneState(params, look, true, { kind: 'video', url });
    const { state, warnings } = read(query);
    expect(warnings).toEqual([]);
    expect(state.params).toEqual({ rainRate: 22.5, crosswind: -12, wiperMode: 'high' });
    expect(state.look).toEqual({ mist: false });
    expect(state.split).toBe(true);
    expect(state.background).toBe(url);
    // files cannot travel in a link
    expect(writeSceneState(params, look, false, { kind: 'video', url: 'blob:x', file: new Blob() })).not.toContain('bg=');
  });
});

describe('readSceneState, hostile links', () => {
  it('a link of 20,000 bad keys gets a screenful of messages and one count, not 20,000', () => {
    const search = '?' + Array.from({ length: 20_000 }, (_, i) => `bogus${i}=1`).join('&');
    const { warnings } = read(search);
    expect(warnings).toHaveLength(MAX_LINK_WARNINGS + 1);
    expect(warnings.at(-1)).toBe(`Link: ${20_000 - MAX_LINK_WARNINGS} more unreadable entries ignored.`);
  });

  it('a million digits in a number are refused at once (the number reader is linear and capped)', () => {
    const { state, warnings } = read(`?rainRate=${'1'.repeat(1_000_000)}x&carSpeed=${'9'.repeat(65)}`);
    expect(state.params).toEqual({});
    expect(warnings).toHaveLength(2);
    for (const warning of warnings) expect(warning.length).toBeLessThan(200);
  });
});
