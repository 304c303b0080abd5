// resolveScene (renderOffline's `scene`, the render command's --scene) leaves bad entries out with
// a message and never throws: a deep preset, throwing getters and Proxy traps, params that are not
// an object, thousands of bad keys. offlineFrameSize caps or refuses the size a video declares.
import { describe, expect, it } from 'vitest';
import { MAX_OFFLINE_SIDE, MAX_SCENE_WARNINGS, offlineFrameSize, resolveScene, type OfflineScene } from '../../src/record/scene';
import { presetLook } from '../../src/widget/presets';
import { defaultWindshieldSettings } from '../../src/render/settings';

function deep(depth: number, key: string): unknown {
  let value: unknown = {};
  for (let i = 0; i < depth; i++) value = { [key]: value };
  return value;
}

const boom = (): never => {
  throw new Error('boom');
};

describe('resolveScene, hostile scenes', () => {
  it('a 50,000-deep preset, dropPass and fov are reported and left out, not a stack overflow', () => {
    const scene = { preset: deep(50_000, 'preset'), dropPass: deep(50_000, 'x'), fov: [deep(50_000, 'y')] } as unknown as OfflineScene;
    const resolved = resolveScene(scene);
    expect(resolved.preset).toBe('default');
    expect(resolved.dropPass).toBe('lenses');
    expect(resolved.fov).toBe(75);
    expect(resolved.warnings).toEqual([
      expect.stringMatching(/^preset .* is not one of .*; using 'default'$/),
      expect.stringMatching(/^dropPass .* is not lenses or normal-map; using lenses$/),
      expect.stringMatching(/^fov .* is not a number of degrees in \[1, 150\]; using 75$/),
    ]);
    for (const warning of resolved.warnings) expect(warning.length).toBeLessThan(200);
  });

  it('a getter that throws leaves its entry out with a message; the rest of the scene is read', () => {
    const scene = {
      get preset(): string {
        return boom();
      },
      params: {
        get rainRate(): number {
          return boom();
        },
        carSpeed: 60,
      },
      look: {
        get exposure(): number {
          return boom();
        },
        wetFilm: 0.5,
      },
      seed: 5,
    } as unknown as OfflineScene;
    const resolved = resolveScene(scene);
    expect(resolved.preset).toBe('default');
    expect(resolved.params).toEqual({ ...resolveScene().params, carSpeed: 60, seed: 5 });
    expect(resolved.look).toEqual({ ...defaultWindshieldSettings(), ...presetLook('default'), wetFilm: 0.5 });
    expect(resolved.warnings).toEqual(['preset could not be read (boom); left out', 'params.rainRate could not be read (boom); left out', 'look.exposure could not be read (boom); left out']);
  });

  it('a scene, params or look that is a Proxy whose traps throw, or not an object at all, is reported', () => {
    const hostile = new Proxy({}, { get: boom, ownKeys: boom, getPrototypeOf: boom, has: boom, getOwnPropertyDescriptor: boom });
    expect(() => resolveScene(hostile as OfflineScene)).not.toThrow();
    expect(resolveScene(hostile as OfflineScene).params).toEqual(resolveScene().params);
    const inner = resolveScene({ params: hostile, look: hostile } as unknown as OfflineScene);
    expect(inner.params).toEqual(resolveScene().params);
    expect(inner.warnings[0]).toBe('params could not be read (boom); left out');
    const { proxy, revoke } = Proxy.revocable({}, {});
    revoke();
    expect(resolveScene(proxy as OfflineScene).warnings).toEqual([expect.stringMatching(/^the scene could not be read \(.*revoked.*\); using the default scene$/)]);
    expect(resolveScene('highway' as unknown as OfflineScene).warnings).toEqual(['the scene "highway" is not an object; using the default scene']);
    expect(resolveScene(null as unknown as OfflineScene).warnings).toEqual(['the scene null is not an object; using the default scene']);
  });

  it('params given as a string (of any length) is one message, not a parameter per character', () => {
    const short = resolveScene({ params: 'rainRate' as never });
    expect(short.params).toEqual(resolveScene().params);
    expect(short.warnings).toEqual(['params "rainRate" is not an object of parameters; left out']);
    const long = resolveScene({ params: 'p'.repeat(2_000_000) as never, look: [1, 2] as never });
    expect(long.warnings).toHaveLength(2);
    for (const warning of long.warnings) expect(warning.length).toBeLessThan(200);
    expect(long.warnings[1]).toBe('look [1,2] is not an object of look settings; left out');
  });

  it('100,000 unknown parameters give a screenful of messages and one count', () => {
    const params = Object.fromEntries(Array.from({ length: 100_000 }, (_, i) => [`bogus${i}`, i]));
    const resolved = resolveScene({ params: { ...params, rainRate: 9 } });
    expect(resolved.params.rainRate).toBe(9);
    expect(resolved.warnings).toHaveLength(MAX_SCENE_WARNINGS + 1);
    expect(resolved.warnings[0]).toBe('unknown parameter "bogus0" left out');
    expect(resolved.warnings.at(-1)).toBe(`scene: ${100_000 - MAX_SCENE_WARNINGS} more unreadable entries ignored.`);
  });
});

describe('offlineFrameSize', () => {
  it('a video declaring 16384² frames is drawn and rendered at most 4096² (its aspect kept), with a warning', () => {
    const size = offlineFrameSize(16384, 16384);
    expect(size).toMatchObject({ ok: true, width: MAX_OFFLINE_SIDE, height: MAX_OFFLINE_SIDE, backgroundWidth: MAX_OFFLINE_SIDE, backgroundHeight: MAX_OFFLINE_SIDE });
    if (!size.ok) return;
    expect(size.warnings).toEqual([
      "the input's 16384×16384 frames are drawn at 4096×4096 (at most 4096 pixels a side)",
      "output 4096×4096: the input's 16384×16384 fitted within 4096×4096",
    ]);
    // a thin one keeps its aspect, instead of each side clamped alone
    expect(offlineFrameSize(16384, 1024)).toMatchObject({ ok: true, width: 4096, height: 256, backgroundWidth: 4096, backgroundHeight: 256 });
  });

  it('the sizes the renderer took before are unchanged', () => {
    expect(offlineFrameSize(1920, 1080)).toEqual({ ok: true, width: 1920, height: 1080, backgroundWidth: 1920, backgroundHeight: 1080, warnings: [] });
    expect(offlineFrameSize(1920, 1080, 640)).toMatchObject({ ok: true, width: 640, height: 360 });
    expect(offlineFrameSize(1920, 1080, undefined, 720)).toMatchObject({ ok: true, width: 1280, height: 720 });
    expect(offlineFrameSize(15, 9)).toMatchObject({ ok: true, width: 16, height: 16, backgroundWidth: 15, backgroundHeight: 9 });
  });

  it("frames without a video keep a dataset's odd size (KITTI's 1242 × 375); a video's sides stay even", () => {
    expect(offlineFrameSize(1242, 375, undefined, undefined, false)).toMatchObject({ ok: true, width: 1242, height: 375 });
    expect(offlineFrameSize(1242, 375)).toMatchObject({ ok: true, width: 1242, height: 376 });
    expect(offlineFrameSize(1242, 375, 621, undefined, false)).toMatchObject({ ok: true, width: 621, height: 188 });
    expect(offlineFrameSize(1920, 1080, 640, 361, false)).toMatchObject({ ok: true, width: 640, height: 361 });
  });

  it('refuses, with a message, a size asked for outside [16, 4096], and an input without a picture size or beyond 16384', () => {
    expect(offlineFrameSize(1920, 1080, 4098)).toEqual({ ok: false, message: 'width 4098 must be an even whole number of pixels in [16, 4096]' });
    expect(offlineFrameSize(1920, 1080, 640, 361)).toEqual({ ok: false, message: 'height 361 must be an even whole number of pixels in [16, 4096]' });
    expect(offlineFrameSize(32768, 100)).toEqual({ ok: false, message: "The input's 32768×100 frames are larger than the offline render takes (at most 16384 pixels a side)" });
    expect(offlineFrameSize(0, 1080)).toMatchObject({ ok: false, message: expect.stringMatching(/declares 0×1080 frames, not a picture size/) });
    expect(offlineFrameSize(NaN, Infinity)).toMatchObject({ ok: false });
  });
});
