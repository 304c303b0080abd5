// The controller's promises at their edges: params that are read-only in fact, hostile objects
// that never make a call throw, a disposed windshield that stays disposed, advance() that cannot
// draw without bound, and a canvas whose context dies without an event (moved into an iframe that
// is then removed).
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { createWindshield, defineWindshieldElement, type WindshieldController, type WindshieldOptions, type WindshieldRainElement } from '../../src/entries';
import { WindshieldRenderer } from '../../src/render';
import { MAX_DRAWS_PER_CALL } from '../../src/widget/player';
import { cleanup, framesAbove, onCleanup, openWindshield, sleep } from '../helpers/widgetHelpers';

beforeAll(() => {
  defineWindshieldElement();
});

afterEach(async () => {
  await cleanup();
  vi.restoreAllMocks();
});

/** A small windshield (SwiftShader is slow) whose messages are collected. */
const open = (options: WindshieldOptions = {}): ReturnType<typeof openWindshield> => openWindshield(options, { width: 96, height: 48 });

describe('params', () => {
  it('is read-only in fact: an assignment, a definition or a delete changes nothing, says so and never throws', () => {
    const { windshield, messages } = open({ paused: true, params: { rainRate: 12 } });
    const params = windshield.params as unknown as Record<string, unknown>;
    expect(() => {
      params.stretchPerSpeed = NaN;
      params.rainRate = -50;
      Object.defineProperty(params, 'carSpeed', { value: 1e9 });
      delete params.seed;
    }).not.toThrow();
    expect(messages).toHaveLength(4);
    expect(messages[1]).toBe('params is read-only: use set("rainRate", value) to change a parameter; nothing changed.');
    const sim = windshield.simulation.params;
    expect([sim.rainRate, sim.carSpeed, sim.seed, Number.isFinite(sim.stretchPerSpeed)]).toEqual([12, 60, 1, true]);
    // the refused -50 left nothing behind: later changes of any parameter go through
    expect(windshield.set('carSpeed', 90)).toEqual({ ok: true });
    expect(windshield.set('rainRate', 30)).toEqual({ ok: true });
    // reads are live and the view reads like the parameters
    expect(windshield.params.carSpeed).toBe(90);
    expect({ ...windshield.params }).toEqual({ ...sim });
    expect(Object.keys(windshield.params)).toEqual(Object.keys(sim));
    expect('rainRate' in windshield.params).toBe(true);
  });
});

describe('hostile objects', () => {
  const throwing = new Proxy({}, {
    get: () => {
      throw new Error('get trap');
    },
    ownKeys: () => {
      throw new Error('ownKeys trap');
    },
  });

  it('setParams() with nothing, a Proxy whose traps throw or a getter that throws: a message, never a TypeError', () => {
    const { windshield, messages } = open({ paused: true });
    expect(() => windshield.setParams(null as never)).not.toThrow();
    expect(() => windshield.setParams(throwing as never)).not.toThrow();
    expect(messages).toHaveLength(2);
    for (const message of messages) expect(message).toMatch(/^setParams: expected an object of values/);
    messages.length = 0;
    const batch = { carSpeed: 30 } as Record<string, unknown>;
    Object.defineProperty(batch, 'rainRate', {
      enumerable: true,
      get: () => {
        throw new Error('getter');
      },
    });
    let results: Record<string, unknown> = {};
    expect(() => (results = windshield.setParams(batch as never))).not.toThrow();
    expect(results.carSpeed).toEqual({ ok: true });
    expect(windshield.params.carSpeed).toBe(30);
    expect(messages).toEqual(['setParams: "rainRate" could not be read; left out']);
  });

  it('createWindshield() options whose getters or traps throw: each read once, reported, defaults used, and it draws', async () => {
    let reads = 0;
    const messages: string[] = [];
    const options = {
      onMessage: (m: string) => messages.push(m),
      get preset(): string {
        throw new Error('preset getter');
      },
      get params(): object {
        reads++;
        return { rainRate: 25 };
      },
    };
    const box0 = document.createElement('div');
    box0.style.width = '96px';
    box0.style.height = '48px';
    document.body.append(box0);
    const windshield = createWindshield(box0, options as never);
    onCleanup(() => {
      windshield.dispose();
      box0.remove();
    });
    expect(reads).toBe(1);
    expect(windshield.params.rainRate).toBe(25);
    expect(messages).toContain('preset: the option could not be read; using its default.');
    await framesAbove(windshield, 0);
    const box = document.createElement('div');
    document.body.append(box);
    onCleanup(() => box.remove());
    let proxied: WindshieldController | null = null;
    expect(() => (proxied = createWindshield(box, throwing as never))).not.toThrow();
    onCleanup(() => proxied?.dispose());
    expect(proxied!.params.rainRate).toBe(8); // the default scene
    expect(() => windshield.setBackground(throwing as never)).not.toThrow();
  });
});

describe('dispose()', () => {
  it('after it nothing acts: set, setParams, step, advance, preset, setBackground and attach do nothing, each saying so once', async () => {
    const { windshield, messages } = open({ params: { rainRate: 20 } });
    await framesAbove(windshield, 0);
    windshield.dispose();
    messages.length = 0;
    const fetches = vi.spyOn(globalThis, 'fetch');
    const time = windshield.simulation.time;
    const t0 = performance.now();
    expect(windshield.set('rainRate', 40)).toEqual({ ok: false, message: 'set: this windshield was disposed; nothing done.' });
    windshield.set('rainRate', 50);
    expect(windshield.setParams({ carSpeed: 10 })).toEqual({});
    windshield.step(1e9);
    windshield.advance(60);
    expect(windshield.preset('highway-heavy-rain').ok).toBe(false);
    windshield.setBackground('/after-dispose.webm');
    windshield.setSplit(true);
    windshield.reset();
    windshield.resume();
    const canvas = document.createElement('canvas');
    windshield.player.attach(canvas);
    windshield.player.connect();
    expect(performance.now() - t0).toBeLessThan(1000);
    expect(windshield.params.rainRate).toBe(20);
    expect(windshield.params.carSpeed).toBe(60);
    expect(windshield.simulation.time).toBe(time);
    expect(windshield.split).toBe(false);
    expect(windshield.renderer).toBeNull();
    expect(canvas.getContext('2d')).not.toBeNull(); // never given a WebGL context
    await expect(windshield.record()).rejects.toThrow(/disposed/);
    await sleep(200);
    expect(fetches).not.toHaveBeenCalled();
    expect(messages).toEqual([
      'set: this windshield was disposed; nothing done.',
      'setParams: this windshield was disposed; nothing done.',
      'step: this windshield was disposed; nothing done.',
      'advance: this windshield was disposed; nothing done.',
      'preset: this windshield was disposed; nothing done.',
      'setBackground: this windshield was disposed; nothing done.',
      'setSplit: this windshield was disposed; nothing done.',
      'reset: this windshield was disposed; nothing done.',
      'resume: this windshield was disposed; nothing done.',
      'attach: this windshield was disposed; nothing is drawn.',
    ]);
  });
});

describe('advance()', () => {
  it('draws at most MAX_DRAWS_PER_CALL frames however short the frames asked, and still takes every step', () => {
    // the draws counted, not made: 240 frames of software WebGL would take the test's time
    const draws = vi.spyOn(WindshieldRenderer.prototype, 'render').mockImplementation(() => {});
    const picture = document.createElement('canvas');
    const { windshield, messages } = open({ paused: true, params: { rainRate: 30 }, background: { kind: 'canvas', canvas: picture } });
    const frames = windshield.stats().frames;
    const time = windshield.simulation.time;
    windshield.advance(1, 1e-9);
    expect(draws).toHaveBeenCalledTimes(MAX_DRAWS_PER_CALL);
    expect(windshield.stats().frames - frames).toBe(MAX_DRAWS_PER_CALL);
    expect(windshield.simulation.time - time).toBeCloseTo(1, 9);
    expect(messages).toEqual([`advance: drawing ${MAX_DRAWS_PER_CALL} frames of 0.00833 s instead of more, shorter ones (at most ${MAX_DRAWS_PER_CALL} a call); the simulation takes every step`]);
    // within the bound, one frame per frameSeconds as before, and no message
    messages.length = 0;
    windshield.advance(0.5, 1 / 30);
    expect(draws).toHaveBeenCalledTimes(MAX_DRAWS_PER_CALL + 15);
    expect(messages).toEqual([]);
  });
});

describe('a canvas whose context dies without an event', () => {
  it('an element moved into an iframe that is then removed, and moved back, gets a fresh canvas and draws on', async () => {
    const element = document.createElement('windshield-rain') as WindshieldRainElement;
    element.style.width = '96px';
    element.style.height = '48px';
    element.setAttribute('settle', '0');
    document.body.append(element);
    onCleanup(() => element.remove());
    await framesAbove(element, 1);
    const sim = element.controller.simulation;
    const canvas = element.shadowRoot!.querySelector('canvas')!;
    const iframe = document.createElement('iframe');
    document.body.append(iframe);
    iframe.contentDocument!.body.append(element);
    await sleep(100);
    iframe.remove();
    document.body.append(element);
    // (Chromium drops every listener of a node whose document goes away: listen again)
    const messages: string[] = [];
    element.addEventListener('windshield-message', (e) => messages.push((e as CustomEvent).detail.message));
    await framesAbove(element, element.stats().frames + 2);
    expect(element.controller.simulation).toBe(sim);
    const fresh = element.shadowRoot!.querySelectorAll('canvas');
    expect(fresh).toHaveLength(1);
    expect(fresh[0]).not.toBe(canvas);
    expect(fresh[0].getAttribute('part')).toBe('canvas');
    expect(element.controller.player.canvasElement).toBe(fresh[0]);
    expect(messages).toContain('The canvas was lost for good (the page it was on went away); drawing on a new one.');
  });
});
