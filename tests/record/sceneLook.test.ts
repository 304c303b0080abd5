// A saved scene keeps its whole look: every row of LOOK_SPECS goes into the scene file and comes
// back out of it, on screen (readSceneFile) and offline (resolveScene reads the same object). A
// file from before a row existed takes the preset's or the default value for it; a bad row is
// reported and left out, never thrown.
import { describe, expect, it } from 'vitest';
import { LOOK_NAMES, defaultWindshieldSettings, type WindshieldSettings } from '../../src/render/settings';
import { baseSceneParams, presetLook } from '../../src/widget/presets';
import { SCENE_FILE_FORMAT, readSceneFile, sceneFileText } from '../../src/record/sceneFile';
import { resolveScene } from '../../src/record/scene';

/** The night preset's look, with every other row away from its default too (exposure, which the preset leaves at 0, included). */
function nightLook(): WindshieldSettings {
  return { ...defaultWindshieldSettings(), ...presetLook('night'), exposure: 0.5, refractionContrast: 1.6, brightness: 0.9, mist: false, specular: false, debugView: 'trail', mistRefillGain: 120, wetFilm: 0.4, focus: 'road', aperture: 7, sceneDistance: 40, shutterAngle: 90 };
}

describe('the look in a scene file', () => {
  it('the night look goes through a scene file and back, every row exactly, on screen and offline', () => {
    const look = nightLook();
    const defaults = defaultWindshieldSettings();
    // the test means something only if every row differs from its default
    for (const name of LOOK_NAMES) expect(look[name], name).not.toBe(defaults[name]);
    const params = { ...baseSceneParams(), rainRate: 8, carSpeed: 60 };
    const text = sceneFileText(params, look, false);
    expect(Object.keys(JSON.parse(text).look).sort()).toEqual([...LOOK_NAMES].sort());
    const warnings: string[] = [];
    expect(readSceneFile(text, (m) => warnings.push(m))!.look).toEqual(look);
    expect(warnings).toEqual([]);
    const offline = resolveScene(JSON.parse(text));
    expect(offline.look).toEqual(look);
    expect(offline.warnings).toEqual([]);
  });

  it('a scene file from before the look rows loads with the preset or default look for each row it lacks', () => {
    const old = { format: SCENE_FILE_FORMAT, version: 1, params: { rainRate: 8 }, look: { refractionContrast: 1.5, brightness: 1.3, mist: true, specular: true, debugView: 'none' as const }, split: false };
    const warnings: string[] = [];
    const state = readSceneFile(JSON.stringify(old), (m) => warnings.push(m))!;
    expect(warnings).toEqual([]);
    expect(state.params).toEqual({ rainRate: 8 });
    expect(state.look).toEqual({ ...defaultWindshieldSettings(), ...presetLook('default'), refractionContrast: 1.5 });
    // a file that names its preset gets the preset's scene rows (the night road's tone mapping and bloom)
    const night = readSceneFile(JSON.stringify({ ...old, preset: 'night' }), (m) => warnings.push(m))!;
    expect(warnings).toEqual([]);
    expect(night.look).toEqual({ ...defaultWindshieldSettings(), ...presetLook('night'), refractionContrast: 1.5 });
    expect(resolveScene({ ...old, preset: 'night' }).look).toEqual(night.look);
  });

  it('a bad look row is reported and left out, the default kept', () => {
    const file = { format: SCENE_FILE_FORMAT, version: 1, params: {}, look: { toneMapping: 'sepia', bloomStrength: 5, exposure: 1, wetFilm: 'lots', debugView: 'sideways' } };
    const warnings: string[] = [];
    const state = readSceneFile(JSON.stringify(file), (m) => warnings.push(m))!;
    expect(state.look).toEqual({ ...defaultWindshieldSettings(), ...presetLook('default'), exposure: 1 });
    expect(warnings).toEqual([
      expect.stringMatching(/^Scene file: wetFilm=.*lots.* is not a number; ignored\.$/),
      expect.stringMatching(/^Scene file: toneMapping: .*sepia.* is not one of none, aces, agx; left out, using "none"\.$/),
      expect.stringMatching(/^Scene file: bloomStrength: 5 is outside \[0, 2\]; left out, using 0\.$/),
      expect.stringMatching(/^Scene file: debugView: .*sideways.* is not one of none, drops, trail, mist; left out, using "none"\.$/),
    ]);
    // offline, each row of the look is checked alike, and only the bad ones are left out
    const offline = resolveScene({ look: { debugView: 'sideways', mistRefillGain: 2000, wetFilm: 0.5 } as never });
    expect(offline.look).toEqual({ ...defaultWindshieldSettings(), ...presetLook('default'), wetFilm: 0.5 });
    expect(offline.warnings).toEqual([expect.stringMatching(/^look\.debugView: .*sideways.* is not one of/), expect.stringMatching(/^look\.mistRefillGain: 2000 is outside \[0, 1000\]; left out$/)]);
  });
});
