// Bad input and robustness of the product layer in real Chromium (software WebGL2): the
// controller, the <windshield-rain> element, the lil-gui panel and the background switch fed
// NaN, wrong types, unknown names and failing callbacks. Each case checks the message (one, and
// clear), the safe fallback, that nothing non-finite reaches the simulation, and that the loop
// goes on drawing.
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { userEvent } from 'vitest/browser';
import {
  CanvasSource,
  ImageSource,
  RoadSceneSource,
  createWindshield,
  defineWindshieldElement,
  type WindshieldOptions,
  type WindshieldRainElement,
} from '../../src/entries';
import { WindshieldPlayer, bindGui } from '../../src/widget';
import { cleanup, framesAbove, mountWindshield, onCleanup, openWindshield, sleep } from '../helpers/widgetHelpers';

beforeAll(() => {
  defineWindshieldElement();
});

afterEach(async () => {
  await cleanup();
  vi.restoreAllMocks();
});

/** A small windshield (SwiftShader is slow) whose messages are collected. */
const open = (options: WindshieldOptions = {}): ReturnType<typeof openWindshield> => openWindshield(options, { width: 160, height: 80 });

const mount = (attributes: Record<string, string> = {}): WindshieldRainElement => mountWindshield(attributes, { width: 160, height: 80 });

function redPicture(): string {
  const canvas = document.createElement('canvas');
  canvas.width = 8;
  canvas.height = 4;
  const context = canvas.getContext('2d')!;
  context.fillStyle = '#f00';
  context.fillRect(0, 0, 8, 4);
  return canvas.toDataURL('image/png');
}

describe('controller.set() with bad values', () => {
  it('rejects each with one clear message, keeps the value in force and keeps it finite', async () => {
    const { windshield, messages } = open({ params: { rainRate: 12 } });
    const bad: unknown[] = [NaN, Infinity, -Infinity, '', '  12 ', '1e3', null, undefined, {}, [], -1, 1e308, true, BigInt(12), Symbol('x')];
    for (const value of bad) {
      messages.length = 0;
      const result = windshield.set('rainRate' as string, value);
      expect(result.ok, `rainRate = ${String(value)}`).toBe(false);
      expect(messages, `rainRate = ${String(value)}`).toHaveLength(1);
      expect(messages[0]).toContain('rainRate');
      expect(messages[0]).toContain('keeping 12');
      expect(windshield.params.rainRate).toBe(12);
    }
    // a string is quoted, so "12" does not read as the number 12
    messages.length = 0;
    windshield.set('carSpeed' as string, '90');
    expect(messages[0]).toMatch(/carSpeed: "90" is a string, not a number; keeping 60/);
    // unknown names and enum values
    messages.length = 0;
    expect(windshield.set('rainrate' as string, 5).ok).toBe(false);
    expect(windshield.set('wiperMode' as string, 'turbo').ok).toBe(false);
    expect(windshield.set('wiperMode' as string, BigInt(1)).ok).toBe(false); // the simulation's own message would throw on a BigInt
    expect(windshield.set('debugView' as string, '<b>x</b>').ok).toBe(false);
    expect(windshield.set('brightness', NaN).ok).toBe(false);
    expect(messages).toHaveLength(5);
    expect(windshield.settings.brightness).toBeGreaterThan(0);
    // the loop draws on, the sim never saw a NaN
    await framesAbove(windshield, windshield.stats().frames);
    for (const [name, value] of Object.entries(windshield.params)) {
      if (typeof value === 'number') expect(Number.isFinite(value), name).toBe(true);
    }
  });

  it('takes glass preset names in any case, and says which names exist', () => {
    const { windshield, messages } = open();
    expect(windshield.set('glass' as string, 'SuperHydrophobic').ok).toBe(true);
    expect([windshield.params.advancingAngle, windshield.params.recedingAngle]).toEqual([155, 148]);
    expect(windshield.set('glass' as string, ' ODS ').ok).toBe(true);
    expect([windshield.params.advancingAngle, windshield.params.recedingAngle]).toEqual([105, 90]);
    expect(messages).toEqual([]);
    expect(windshield.set('glass' as string, 'teflon').ok).toBe(false);
    expect(messages).toHaveLength(1);
    expect(messages[0]).toMatch(/glass: "teflon" is not one of untreated, silicone, fas, ods, superhydrophobic/);
    expect(windshield.params.advancingAngle).toBe(105);
  });

  it('get() answers only known names', () => {
    const { windshield } = open();
    expect(windshield.get('rainRate')).toBe(8);
    expect(windshield.get('brightness')).toBe(windshield.settings.brightness);
    expect(windshield.get('__proto__' as string)).toBeUndefined();
    expect(windshield.get('constructor' as string)).toBeUndefined();
    expect(windshield.get('toString' as string)).toBeUndefined();
  });

  it('setParams() applies the good values of a mixed batch and reports each bad one once', () => {
    const { windshield, messages } = open();
    const results = windshield.setParams({ rainRate: 20, carSpeed: NaN, wiperMode: 'turbo', bogus: 1, crosswind: -30 } as Record<string, unknown>);
    expect(results.rainRate.ok).toBe(true);
    expect(results.crosswind.ok).toBe(true);
    expect(results.carSpeed.ok).toBe(false);
    expect(results.wiperMode.ok).toBe(false);
    expect(results.bogus.ok).toBe(false);
    expect([windshield.params.rainRate, windshield.params.crosswind, windshield.params.carSpeed, windshield.params.wiperMode]).toEqual([20, -30, 60, 'off']);
    expect(messages).toHaveLength(3);
    // the split view's twin got the good values too
    expect(windshield.player.twin.params.crosswind).toBe(-30);

    for (const junk of [null, undefined, 42, 'rainRate', [1, 2]]) {
      messages.length = 0;
      expect(() => windshield.setParams(junk as never)).not.toThrow();
      expect(messages, String(junk)).toHaveLength(1);
      expect(messages[0]).toMatch(/setParams/);
    }
    expect(windshield.params.rainRate).toBe(20);
  });

  it('setParams() never half-applies a pair that breaks a cross rule only together', () => {
    const { windshield, messages } = open();
    // FAS glass is 115° / 95°: each value alone is in range, but θr 60° > θa 50° together
    const results = windshield.setParams({ advancingAngle: 50, recedingAngle: 60 });
    expect(results.advancingAngle.ok).toBe(false);
    expect(results.recedingAngle.ok).toBe(false);
    expect([windshield.params.advancingAngle, windshield.params.recedingAngle]).toEqual([115, 95]);
    expect(messages).toHaveLength(1);
    expect(messages[0]).toMatch(/recedingAngle/);
    // the same pair in a valid order-dependent form applies whole: θa down past the old θr
    expect(windshield.setParams({ advancingAngle: 40, recedingAngle: 8 }).advancingAngle.ok).toBe(true);
    expect([windshield.params.advancingAngle, windshield.params.recedingAngle]).toEqual([40, 8]);
  });

  it('an unknown preset gets a message and changes nothing', () => {
    const { windshield, messages } = open({ params: { rainRate: 33 } });
    for (const name of ['nope', '__proto__', 'toString', '']) {
      messages.length = 0;
      const result = windshield.preset(name);
      expect(result.ok).toBe(false);
      expect(messages).toHaveLength(1);
      expect(messages[0]).toContain('highway-heavy-rain');
    }
    expect(windshield.params.rainRate).toBe(33);
  });

  it('rejects a non-boolean split, and non-finite step / advance / renderNow arguments', async () => {
    const { windshield, messages } = open();
    expect(() => windshield.setSplit('false' as never)).not.toThrow();
    expect(windshield.split).toBe(false);
    expect(messages).toHaveLength(1);

    windshield.pause();
    const time = windshield.simulation.time;
    messages.length = 0;
    const started = performance.now();
    windshield.step(Infinity);
    windshield.step(NaN);
    windshield.step(-5);
    windshield.advance(Infinity);
    windshield.advance(NaN);
    windshield.advance(1, NaN);
    windshield.advance(1, 0);
    windshield.advance(1, -1);
    windshield.player.renderNow(NaN);
    expect(performance.now() - started).toBeLessThan(5000); // none of them ran forever
    expect(messages).toHaveLength(9);
    expect(windshield.simulation.time).toBe(time);
    const road = windshield.player.backgroundSource!.current as RoadSceneSource;
    expect(Number.isFinite(road.travel)).toBe(true);
    // and the good forms still work
    windshield.step(24);
    expect(windshield.simulation.time).toBeCloseTo(time + 0.1, 9);
    windshield.advance(0.1);
    expect(windshield.simulation.time).toBeCloseTo(time + 0.2, 9);
    expect(Number.isFinite(road.travel)).toBe(true);
  });

  it('a huge step count is capped, with one message, instead of hanging the page', () => {
    const { windshield, messages } = open({ paused: true });
    const step = vi.spyOn(windshield.simulation, 'step').mockImplementation(() => {});
    windshield.step(1e12);
    expect(step).toHaveBeenCalledTimes(240 * 600);
    expect(messages).toEqual(['step: 1000000000000 steps is more than 144000 at once; taking 144000']);
  });
});

describe('createWindshield() options', () => {
  it('falls back from an unknown preset and from non-finite numeric options', async () => {
    const error = vi.spyOn(console, 'error');
    const { windshield, messages } = open({
      preset: 'monsoon' as never,
      capacity: NaN,
      maxPixelRatio: NaN,
      roadMaxWidth: -5,
      fov: NaN,
      settings: { brightness: 99, debugView: '<img src=x>' as never, mist: 'yes' as never },
      paused: 'no' as never,
    });
    expect(messages.some((m) => m.includes('monsoon'))).toBe(true);
    expect(messages.some((m) => m.includes('capacity'))).toBe(true);
    expect(messages.some((m) => m.includes('maxPixelRatio'))).toBe(true);
    expect(messages.some((m) => m.includes('roadMaxWidth'))).toBe(true);
    expect(messages.some((m) => m.includes('fov'))).toBe(true);
    expect(messages.some((m) => m.includes('brightness'))).toBe(true);
    expect(messages.some((m) => m.includes('debugView'))).toBe(true);
    expect(messages.some((m) => m.includes('mist'))).toBe(true);
    expect(messages.some((m) => m.includes('paused'))).toBe(true);
    expect(windshield.params.rainRate).toBe(8); // the default scene
    expect(windshield.simulation.pool.capacity).toBe(16384);
    expect(windshield.settings.debugView).toBe('none');
    expect(windshield.settings.brightness).toBeLessThanOrEqual(3);
    expect(windshield.settings.mist).toBe(true);
    expect(windshield.paused).toBe(false);
    await framesAbove(windshield, 1);
    const renderer = windshield.renderer!;
    expect(Number.isFinite(renderer.getPixelRatio())).toBe(true);
    expect(error).not.toHaveBeenCalled(); // no shader compile error from a bad debug view
  });

  it('says clearly when the target is not an element', () => {
    expect(() => createWindshield(null as never)).toThrow(/createWindshield: the target must be an HTML element/);
  });

  it('reports a missing WebGL2 instead of throwing, and keeps the simulation', () => {
    vi.spyOn(HTMLCanvasElement.prototype, 'getContext').mockReturnValue(null);
    vi.spyOn(console, 'error').mockImplementation(() => {});
    let result: ReturnType<typeof open> | undefined;
    expect(() => (result = open({ params: { rainRate: 20 } }))).not.toThrow();
    const { windshield, messages } = result!;
    expect(messages.some((m) => /WebGL/.test(m))).toBe(true);
    expect(windshield.renderer).toBeNull();
    expect(windshield.params.rainRate).toBe(20);
    windshield.step(240);
    expect(windshield.simulation.time).toBeCloseTo(1, 9);
  });
});

describe('callbacks and sources that throw', () => {
  it('a throwing onMessage never escapes set(), the fallback or the loop', async () => {
    const error = vi.spyOn(console, 'error').mockImplementation(() => {});
    let calls = 0;
    const { windshield } = open({
      onMessage: () => {
        calls++;
        throw new Error('user handler broke');
      },
    });
    await framesAbove(windshield, 0);
    expect(() => windshield.set('rainRate', NaN)).not.toThrow();
    expect(windshield.set('rainRate', NaN).ok).toBe(false);
    expect(() => windshield.setBackground({ kind: 'bogus' } as never)).not.toThrow();
    await expect.poll(() => calls).toBeGreaterThanOrEqual(3);
    expect(windshield.player.backgroundSource!.current).toBeInstanceOf(RoadSceneSource);
    await framesAbove(windshield, windshield.stats().frames + 1);
    // the handler's own failure is logged once, not once per message
    expect(error.mock.calls.filter((c) => String(c[0]).includes('onMessage')).length).toBe(1);
  });

  it('a throwing onChange or onFrame does not break set() or the loop', async () => {
    const error = vi.spyOn(console, 'error').mockImplementation(() => {});
    const { windshield, messages } = open();
    windshield.player.onChange = () => {
      throw new Error('onChange broke');
    };
    windshield.player.onFrame = () => {
      throw new Error('onFrame broke');
    };
    expect(windshield.set('rainRate', 30)).toEqual({ ok: true });
    expect(windshield.params.rainRate).toBe(30);
    await framesAbove(windshield, windshield.stats().frames + 2);
    // the callbacks' own bug, logged once for the developer; not a rendering failure for the user
    expect(error.mock.calls.filter((c) => /callback threw/.test(String(c[0])))).toHaveLength(1);
    expect(messages).toEqual([]);
  });

  it('a simulation that warns on every step while running says it once, not 24 times a frame', async () => {
    const { windshield, messages } = open({ params: { rainRate: 20 } });
    await framesAbove(windshield, 0);
    const started = performance.now();
    const stages = (windshield.simulation as unknown as { stages: { integrate: { run(): void } } }).stages;
    const integrate = vi.spyOn(stages.integrate, 'run').mockImplementation(() => {
      throw new Error('integration broke');
    });
    await expect.poll(() => integrate.mock.calls.length, { timeout: 30_000 }).toBeGreaterThan(48);
    await framesAbove(windshield, windshield.stats().frames + 2);
    // once per 10 s window (messages.ts REPEAT_MS): on a loaded machine the frames above can take
    // longer than one window, and the warning is then due again
    const windows = 1 + Math.floor((performance.now() - started) / 10_000);
    const said = messages.filter((m) => m.includes('integration broke')).length;
    expect(said).toBeGreaterThanOrEqual(1);
    expect(said).toBeLessThanOrEqual(windows);
    expect(integrate.mock.calls.length).toBeGreaterThan(24 * said);
    // a value set by hand is still answered every time
    integrate.mockRestore();
    windshield.set('rainRate', NaN);
    windshield.set('rainRate', NaN);
    expect(messages.filter((m) => m.startsWith('rainRate: NaN'))).toHaveLength(2);
  });

  it('a background whose update() throws is replaced by the road, with one message', async () => {
    const canvas = document.createElement('canvas');
    canvas.width = 16;
    canvas.height = 8;
    const { windshield, messages } = open({ background: { kind: 'canvas', canvas } });
    await framesAbove(windshield, 0);
    const update = vi.spyOn(CanvasSource.prototype, 'update').mockImplementation(() => {
      throw new Error('the canvas broke');
    });
    await expect.poll(() => messages.length, { timeout: 20_000 }).toBe(1);
    expect(messages[0]).toMatch(/the canvas broke.*road scene/);
    expect(windshield.player.backgroundSource!.current).toBeInstanceOf(RoadSceneSource);
    expect(update).toHaveBeenCalledTimes(1);
    await framesAbove(windshield, windshield.stats().frames + 2);
    expect(messages).toHaveLength(1);
  });

  it('the glass is still drawn when even the road scene fails, reported once', async () => {
    const error = vi.spyOn(console, 'error').mockImplementation(() => {});
    const { windshield, messages } = open({ params: { rainRate: 20 } });
    await framesAbove(windshield, 0);
    vi.spyOn(RoadSceneSource.prototype, 'update').mockImplementation(() => {
      throw new Error('the road broke');
    });
    const frames = windshield.stats().frames;
    await framesAbove(windshield, frames + 3);
    expect(messages.filter((m) => m.includes('the road broke'))).toHaveLength(1);
    expect(error.mock.calls.length).toBeLessThanOrEqual(1);
  });

  it('look settings changed directly to bad values revert at the next frame, with one message', async () => {
    const error = vi.spyOn(console, 'error');
    const { windshield, messages } = open();
    await framesAbove(windshield, 0);
    const settings = windshield.settings as unknown as Record<string, unknown>;
    settings.debugView = 'nonsense';
    settings.brightness = NaN;
    settings.mist = 'no';
    windshield.player.invalidate();
    await framesAbove(windshield, windshield.stats().frames + 2);
    expect(windshield.settings.debugView).toBe('none');
    expect(windshield.settings.brightness).toBe(1.3);
    expect(windshield.settings.mist).toBe(true);
    expect(messages).toHaveLength(3);
    expect(error).not.toHaveBeenCalled();
  });
});

describe('backgrounds', () => {
  it('a malformed spec never throws: a message, and the road scene', async () => {
    const { windshield, messages } = open();
    await framesAbove(windshield, 0);
    const specs: unknown[] = [
      null,
      undefined,
      42,
      {},
      { kind: 'bogus' },
      { kind: 'video' },
      { kind: 'video', url: 42 },
      { kind: 'image', url: '   ' },
      { kind: 'image', file: 'not a blob' },
      { kind: 'canvas', canvas: {} },
    ];
    for (const spec of specs) {
      messages.length = 0;
      expect(() => windshield.setBackground(spec as never), JSON.stringify(spec) ?? String(spec)).not.toThrow();
      await expect.poll(() => messages.length, { timeout: 5000 }).toBe(1);
      expect(messages[0], JSON.stringify(spec)).toMatch(/road scene/);
      expect(windshield.player.backgroundSource!.current).toBeInstanceOf(RoadSceneSource);
    }
    await framesAbove(windshield, windshield.stats().frames + 1);
  });

  it('a slow earlier load never overrides a later choice', async () => {
    // a camera that answers after 300 ms, then a picture chosen at once
    const canvas = document.createElement('canvas');
    canvas.width = 32;
    canvas.height = 16;
    const stream = canvas.captureStream(10);
    const track = stream.getVideoTracks()[0];
    vi.spyOn(navigator.mediaDevices, 'getUserMedia').mockImplementation(() => new Promise((done) => setTimeout(() => done(stream), 300)));
    const { windshield, messages } = open();
    windshield.setBackground({ kind: 'webcam' });
    windshield.setBackground(redPicture()); // a data: URL of a picture
    await sleep(700);
    expect(windshield.player.backgroundSource!.current).toBeInstanceOf(ImageSource);
    expect(windshield.player.backgroundRequest.kind).toBe('image');
    expect(track.readyState).toBe('ended'); // the late camera was stopped, not shown
    expect(messages).toEqual([]);

    // a failure that arrives late (denied after 200 ms; a missing video) is not reported either
    vi.spyOn(navigator.mediaDevices, 'getUserMedia').mockImplementation(
      () => new Promise((_, fail) => setTimeout(() => fail(new DOMException('denied', 'NotAllowedError')), 200)),
    );
    windshield.setBackground('webcam');
    windshield.setBackground('/robust-missing-clip.webm');
    windshield.setBackground(redPicture()); // a data: URL of a picture
    await sleep(1500);
    expect(windshield.player.backgroundSource!.current).toBeInstanceOf(ImageSource);
    expect(windshield.player.backgroundSource!.fellBack).toBe(false);
    expect(messages).toEqual([]);
  });
});

describe('dispose()', () => {
  it('twice is harmless, and the methods after it neither throw nor restart anything', async () => {
    const { windshield } = open();
    await framesAbove(windshield, 0);
    const gl = windshield.renderer!.getContext();
    windshield.dispose();
    expect(() => windshield.dispose()).not.toThrow();
    expect(gl.isContextLost()).toBe(true);
    const frames = windshield.stats().frames;
    expect(() => {
      windshield.set('rainRate', 20);
      windshield.setBackground('/after-dispose.webm');
      windshield.setSplit(true);
      windshield.preset('highway-heavy-rain');
      windshield.resume();
      windshield.step(2);
      windshield.advance(0.1);
      windshield.reset();
      windshield.stats();
    }).not.toThrow();
    await sleep(300);
    expect(windshield.stats().frames).toBe(frames);
    expect(windshield.renderer).toBeNull();
  });
});

describe('<windshield-rain> bad input', () => {
  it('reads enumerated attributes case-insensitively, as HTML does', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const element = mount({ glass: 'ODS', wiper: 'LOW' });
    expect(element.glass).toBe('ods');
    expect(element.wiper).toBe('low');
    element.setAttribute('glass', ' Superhydrophobic ');
    expect(element.glass).toBe('superhydrophobic');
    element.setAttribute('paused', 'TRUE');
    expect(element.paused).toBe(true);
    expect(warn).not.toHaveBeenCalled();
  });

  it('reads numbers as HTML numbers: no hex, no Infinity, surrounding spaces fine', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const element = mount();
    const cases: Array<[string, number, boolean]> = [
      ['  12 ', 12, false],
      ['1e2', 100, false],
      ['.5', 0.5, false],
      ['0x10', 8, true],
      ['Infinity', 8, true],
      ['12px', 8, true],
      ['', 8, true],
      ['1e3', 8, true],
    ];
    for (const [value, expected, warns] of cases) {
      warn.mockClear();
      element.setAttribute('rain', value);
      expect(element.rain, `rain="${value}"`).toBe(expected);
      expect(warn.mock.calls.length, `rain="${value}"`).toBe(warns ? 1 : 0);
    }
  });

  it('setting a property to null or undefined goes back to the default, without a warning', async () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const element = mount({ rain: '30', glass: 'untreated', wiper: 'high', src: '/robust-missing.webm' });
    const messages: string[] = [];
    element.addEventListener('windshield-message', (e) => messages.push((e as CustomEvent).detail.message));
    element.rain = null as never;
    element.wiper = undefined as never;
    element.glass = null as never;
    element.src = null as never;
    expect(element.hasAttribute('rain')).toBe(false);
    expect([element.rain, element.wiper, element.glass, element.src]).toEqual([8, 'off', 'fas', '']);
    expect(element.controller.player.backgroundRequest).toEqual({ kind: 'road' });
    await sleep(1500);
    expect(warn).not.toHaveBeenCalled();
    expect(messages).toEqual([]); // the missing video was replaced before it could fail
  });

  it('removed during a pending video load: no message later, everything freed', async () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const element = mount({ src: '/robust-missing-while-removed.webm' });
    const messages: string[] = [];
    element.addEventListener('windshield-message', (e) => messages.push((e as CustomEvent).detail.message));
    element.remove();
    await Promise.resolve();
    await Promise.resolve();
    expect(element.controller.renderer).toBeNull();
    await sleep(2000);
    expect(messages).toEqual([]);
    expect(warn).not.toHaveBeenCalled();
  });

  it('its controller disposed, removed and added again: no exception, it draws again', async () => {
    const element = mount();
    await framesAbove(element, 0);
    element.controller.dispose();
    element.remove();
    await Promise.resolve();
    expect(() => document.body.append(element)).not.toThrow();
    await framesAbove(element, element.stats().frames);
  });
});

describe('the lil-gui panel', () => {
  it('a number field given text reverts with a message; a typed value beyond the slider is taken', async () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const element = mount({ gui: '', rain: '8' });
    const messages: string[] = [];
    element.addEventListener('windshield-message', (e) => messages.push((e as CustomEvent).detail.message));
    const root = element.shadowRoot!;
    root.querySelector<HTMLElement>('.lil-gui .lil-title')?.click(); // the panel starts closed
    const rows = [...root.querySelectorAll<HTMLElement>('.lil-controller')];
    const row = rows.find((r) => r.querySelector('.lil-name')?.textContent === 'rain rate (mm/h)')!;
    const input = row.querySelector('input')!;

    await userEvent.fill(input, 'abc');
    await userEvent.keyboard('{Enter}');
    expect(element.controller.params.rainRate).toBe(8);
    expect(input.value).toBe('8');
    expect(messages).toHaveLength(1);
    expect(messages[0]).toMatch(/rain rate.*"abc" is not a number; keeping 8/);

    // the slider ends at 150 mm/h, the simulation takes up to 500: a typed 300 is meant
    messages.length = 0;
    await userEvent.fill(input, '300');
    await userEvent.keyboard('{Enter}');
    expect(element.controller.params.rainRate).toBe(300);
    expect(input.value).toBe('300');
    expect(messages).toEqual([]);

    // out of the simulation's range: rejected with the range, and the value before the edit kept
    await userEvent.fill(input, '-5');
    await userEvent.keyboard('{Enter}');
    expect(element.controller.params.rainRate).toBe(300);
    expect(input.value).toBe('300');
    expect(messages).toHaveLength(1);
    expect(messages[0]).toMatch(/rainRate: -5 mm\/h is outside \[0, 500\] mm\/h; keeping 300/);
    expect(warn).toHaveBeenCalled();
  });

  it('typed keystroke by keystroke: one message for the value entered, none for the keystrokes on the way', async () => {
    const messages: string[] = [];
    const player = new WindshieldPlayer({ onMessage: (m) => messages.push(m) });
    player.set('glass', 'untreated'); // θa 40°, θr 8°
    const box = document.createElement('div');
    document.body.append(box);
    const binding = bindGui(player, { full: true, gui: { container: box } });
    onCleanup(() => {
      binding.destroy();
      box.remove();
    });
    const row = [...box.querySelectorAll<HTMLElement>('.lil-controller')].find((r) => r.querySelector('.lil-name')?.textContent === 'receding θr (°)')!;
    const input = row.querySelector('input')!;
    // "6" is fine on the way, "60" breaks θr ≤ θa: only the final value is reported, against 8
    await userEvent.clear(input);
    await userEvent.type(input, '60');
    await userEvent.keyboard('{Enter}');
    expect(player.params.recedingAngle).toBe(8);
    expect(input.value).toBe('8');
    expect(messages).toHaveLength(1);
    expect(messages[0]).toMatch(/recedingAngle \(60°\) must not exceed advancingAngle \(40°\); keeping 8/);

    messages.length = 0;
    await userEvent.clear(input);
    await userEvent.type(input, '5abc');
    await userEvent.keyboard('{Enter}');
    expect(player.params.recedingAngle).toBe(8); // "5" was applied on the way, then undone
    expect(messages).toEqual(['receding θr (°): "5abc" is not a number; keeping 8']);

    // a value set from code while the panel shows: NaN is refused and the display keeps the value
    messages.length = 0;
    const controller = binding.gui.controllersRecursive().find((c) => c.property === 'rainRate')!;
    controller.setValue(NaN);
    expect(Number.isFinite(player.params.rainRate)).toBe(true);
    expect(controller.getValue()).toBe(player.params.rainRate);
    expect(messages).toHaveLength(1);
    expect(messages[0]).toMatch(/rainRate: NaN is not a finite number/);
  });
});
