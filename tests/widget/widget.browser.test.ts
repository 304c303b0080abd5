// <windshield-rain> and createWindshield() in real Chromium (software WebGL2): live attributes,
// validation, the lifecycle (moves, removal, context loss) and several on one page.
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { createWindshield, defineWindshieldElement, type WindshieldRainElement } from '../../src/entries';
import { rendererUsers } from '../../src/widget/sharedRenderer';
import { loadedMicroDropletMaps } from '../../src/render/microDroplets';
import { cleanup, framesAbove, mountWindshield, onCleanup } from '../helpers/widgetHelpers';

beforeAll(() => {
  defineWindshieldElement();
});

afterEach(async () => {
  await cleanup();
  vi.restoreAllMocks();
});

/** A small element (SwiftShader is slow) with the given attributes, in the document. */
const mount = (attributes: Record<string, string> = {}): WindshieldRainElement => mountWindshield(attributes, { width: 240, height: 120 });

const nextFrame = (): Promise<void> => new Promise((done) => requestAnimationFrame(() => done()));

describe('<windshield-rain> attributes', () => {
  it('starts on the base scene and follows attribute changes live', () => {
    const element = mount({ rain: '8' });
    const params = element.controller.params;
    expect(params.rainRate).toBe(8);
    expect(params.carSpeed).toBe(60);
    expect(element.glass).toBe('fas');

    element.setAttribute('rain', '20');
    expect(params.rainRate).toBe(20);
    element.setAttribute('speed', '90');
    element.setAttribute('crosswind', '-15');
    element.setAttribute('wiper', 'low');
    element.setAttribute('wiper-interval', '7');
    element.setAttribute('time-scale', '0.5');
    element.setAttribute('seed', '42');
    expect(params.carSpeed).toBe(90);
    expect(params.crosswind).toBe(-15);
    expect(params.wiperMode).toBe('low');
    expect(params.wiperInterval).toBe(7);
    expect(params.timeScale).toBe(0.5);
    expect(params.seed).toBe(42);

    element.setAttribute('glass', 'untreated');
    expect([params.advancingAngle, params.recedingAngle, params.dropShape]).toEqual([40, 8, 'cap']);
    element.setAttribute('glass', 'superhydrophobic');
    expect([params.advancingAngle, params.recedingAngle, params.dropShape]).toEqual([155, 148, 'hemisphere']);

    element.setAttribute('mist', 'false');
    expect(element.controller.settings.mist).toBe(false);
    element.toggleAttribute('split', true);
    expect(element.controller.split).toBe(true);
    element.toggleAttribute('paused', true);
    expect(element.controller.paused).toBe(true);
    element.removeAttribute('paused');
    expect(element.controller.paused).toBe(false);

    // removing an attribute goes back to the default
    element.removeAttribute('rain');
    expect(params.rainRate).toBe(8);
  });

  it('reflects camelCase properties to kebab-case attributes', () => {
    const element = mount();
    element.speed = 110;
    element.wiperInterval = 3;
    element.wiper = 'high';
    element.split = true;
    element.mist = false;
    expect(element.getAttribute('speed')).toBe('110');
    expect(element.getAttribute('wiper-interval')).toBe('3');
    expect(element.getAttribute('wiper')).toBe('high');
    expect(element.hasAttribute('split')).toBe(true);
    expect(element.getAttribute('mist')).toBe('false');
    expect([element.speed, element.wiperInterval, element.wiper, element.split, element.mist]).toEqual([110, 3, 'high', true, false]);
  });

  it('rejects a bad value with one warning and keeps the default', () => {
    const element = mount({ rain: '12' });
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const cases: Array<[string, string, () => unknown, unknown]> = [
      ['rain', 'lots', () => element.controller.params.rainRate, 8],
      ['rain', '-3', () => element.controller.params.rainRate, 8],
      ['speed', '9999', () => element.controller.params.carSpeed, 60],
      ['wiper', 'turbo', () => element.controller.params.wiperMode, 'off'],
      ['seed', '1.5', () => element.controller.params.seed, 1],
      ['glass', 'teflon', () => element.glass, 'fas'],
      ['split', 'maybe', () => element.controller.split, false],
      ['mist', 'nope', () => element.controller.settings.mist, true],
      ['time-scale', 'NaN', () => element.controller.params.timeScale, 1],
    ];
    for (const [name, value, read, fallback] of cases) {
      warn.mockClear();
      element.setAttribute(name, value);
      expect(warn, `${name}="${value}"`).toHaveBeenCalledTimes(1);
      expect(String(warn.mock.calls[0][0])).toContain(`${name}=`);
      expect(read(), `${name}="${value}"`).toBe(fallback);
    }
    // never NaN in the simulation
    expect(Number.isNaN(element.controller.params.rainRate)).toBe(false);
  });

  it('never inserts attribute text as HTML', async () => {
    const element = mount({ src: '/no-such-dir/<img src=x id=injected>.webm' });
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    await expect.poll(() => warn.mock.calls.length, { timeout: 20_000 }).toBeGreaterThan(0);
    const root = element.shadowRoot!;
    expect(root.querySelector('img')).toBeNull();
    expect(document.getElementById('injected')).toBeNull();
    expect(root.querySelector('.message')!.textContent).toMatch(/road scene/i);
    // it fell back to the road scene and keeps drawing
    await framesAbove(element, element.stats().frames);
  });
});

describe('<windshield-rain> lifecycle', () => {
  it('renders, and keeps the same simulation and GPU resources when moved', async () => {
    const element = mount({ rain: '30' });
    await framesAbove(element, 1);
    const sim = element.controller.simulation;
    const renderer = element.controller.renderer!;
    const drops = sim.pool.count;
    const other = document.createElement('div');
    document.body.append(other);
    onCleanup(() => other.remove());
    other.append(element); // disconnect + connect in one task
    await Promise.resolve();
    await nextFrame();
    expect(element.controller.simulation).toBe(sim);
    expect(element.controller.renderer).toBe(renderer);
    expect(renderer.getContext().isContextLost()).toBe(false);
    expect(sim.pool.count).toBeGreaterThanOrEqual(drops);
    await framesAbove(element, element.stats().frames);
  });

  it('frees its GPU resources when removed: 50 mounts share the one context, none is ever evicted', async () => {
    // A sentinel stays mounted: Chromium evicts the oldest context once too many are alive.
    const sentinel = mount();
    // warmed up, then paused: a running windshield's GPU objects come and go, which would blur
    // the counts of what each mount leaves behind
    await framesAbove(sentinel, 2);
    // the page's one micro-droplet map is the sentinel's too: drawn with it before the counts, so
    // that a mount's first frames do not upload what the sentinel keeps
    await expect.poll(() => loadedMicroDropletMaps(), { timeout: 60_000 }).toBe(1);
    await framesAbove(sentinel, sentinel.stats().frames + 2);
    sentinel.controller.pause();
    const shared = sentinel.controller.renderer!;
    const sentinelGl = shared.getContext();
    let evicted = 0;
    sentinel.controller.renderer!.domElement.addEventListener('webglcontextlost', () => evicted++);

    const counts = { observe: 0, disconnect: 0, io: 0, ioDisconnect: 0, visibilityOn: 0, visibilityOff: 0 };
    const ro = ResizeObserver.prototype;
    const io = IntersectionObserver.prototype;
    const roObserve = ro.observe;
    const roDisconnect = ro.disconnect;
    const ioObserve = io.observe;
    const ioDisconnect = io.disconnect;
    vi.spyOn(ro, 'observe').mockImplementation(function (this: ResizeObserver, ...args) {
      counts.observe++;
      return roObserve.apply(this, args);
    });
    vi.spyOn(ro, 'disconnect').mockImplementation(function (this: ResizeObserver) {
      counts.disconnect++;
      return roDisconnect.apply(this);
    });
    vi.spyOn(io, 'observe').mockImplementation(function (this: IntersectionObserver, ...args) {
      counts.io++;
      return ioObserve.apply(this, args);
    });
    vi.spyOn(io, 'disconnect').mockImplementation(function (this: IntersectionObserver) {
      counts.ioDisconnect++;
      return ioDisconnect.apply(this);
    });
    const add = document.addEventListener.bind(document);
    const remove = document.removeEventListener.bind(document);
    vi.spyOn(document, 'addEventListener').mockImplementation((type: string, ...rest: [EventListenerOrEventListenerObject, (boolean | AddEventListenerOptions)?]) => {
      if (type === 'visibilitychange') counts.visibilityOn++;
      add(type, ...rest);
    });
    vi.spyOn(document, 'removeEventListener').mockImplementation((type: string, ...rest: [EventListenerOrEventListenerObject, (boolean | EventListenerOptions)?]) => {
      if (type === 'visibilitychange') counts.visibilityOff++;
      remove(type, ...rest);
    });

    for (let i = 0; i < 50; i++) {
      const element = mount({ rain: '20', seed: String(i) });
      // the first few draw for real (programs, targets, the road); the rest mount and go at once
      // (their contexts exist all the same), which keeps software WebGL's shader compiles few
      const before = { ...shared.info.memory };
      if (i < 3) await framesAbove(element, 0);
      else await Promise.resolve();
      expect(element.controller.renderer).toBe(shared);
      element.remove();
      await Promise.resolve();
      await Promise.resolve();
      expect(element.controller.renderer).toBeNull();
      expect(rendererUsers(), `mount ${i} left the renderer`).toBe(1);
      // everything the windshield created was freed
      expect(shared.info.memory, `memory of mount ${i}`).toEqual(before);
    }
    expect(evicted).toBe(0);
    expect(sentinelGl.isContextLost()).toBe(false);
    expect(counts.disconnect).toBe(counts.observe);
    expect(counts.ioDisconnect).toBe(counts.io);
    expect(counts.visibilityOff).toBe(counts.visibilityOn);
    expect(counts.observe).toBe(50);
    sentinel.controller.resume();
    await framesAbove(sentinel, sentinel.stats().frames);
  });

  it('survives a WebGL context loss with the simulation state intact', async () => {
    const element = mount({ rain: '40', speed: '0' });
    await expect.poll(() => element.controller.simulation.pool.count, { timeout: 60_000 }).toBeGreaterThan(20);
    const renderer = element.controller.renderer!;
    const canvas = renderer.domElement;
    const lose = renderer.getContext().getExtension('WEBGL_lose_context')!;
    const sim = element.controller.simulation;
    const error = vi.spyOn(console, 'error');

    const lost = new Promise((done) => canvas.addEventListener('webglcontextlost', done, { once: true }));
    lose.loseContext();
    await lost;
    const drops = sim.pool.count;
    const time = sim.time;
    const ids = Array.from(sim.pool.id.subarray(0, drops));
    // the simulation stopped with the loop, its drops as they were
    expect(element.controller.player.running).toBe(false);
    expect(sim.pool.count).toBe(drops);
    expect(Array.from(sim.pool.id.subarray(0, drops))).toEqual(ids);

    // the page's renderer is replaced by a fresh one (a canvas off the page never gets its
    // context back), and the same simulation draws on there
    const frames = element.stats().frames;
    await framesAbove(element, frames + 2);
    expect(element.controller.simulation).toBe(sim);
    expect(element.controller.renderer).not.toBe(renderer);
    expect(element.controller.renderer!.getContext().isContextLost()).toBe(false);
    await expect.poll(() => sim.time, { timeout: 30_000 }).toBeGreaterThan(time);
    expect(error).not.toHaveBeenCalled();
  });

  it('does not render off-screen or while the tab is hidden', async () => {
    const element = mount({ rain: '10' });
    await framesAbove(element, 1);
    const settle = () => new Promise((done) => setTimeout(done, 400));

    // scrolled far out of view
    element.style.position = 'absolute';
    element.style.top = '20000px';
    // the IntersectionObserver reports on its own schedule (later on a loaded machine): wait for
    // the loop to stop, then check that no frame is drawn after it
    await expect.poll(() => element.controller.player.running, { timeout: 20_000 }).toBe(false);
    const offscreen = element.stats().frames;
    await settle();
    expect(element.stats().frames).toBe(offscreen);
    element.style.position = '';
    element.style.top = '';
    await framesAbove(element, offscreen);

    // the tab hidden
    Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => 'hidden' });
    document.dispatchEvent(new Event('visibilitychange'));
    const hidden = element.stats().frames;
    await settle();
    expect(element.stats().frames).toBe(hidden);
    delete (document as unknown as Record<string, unknown>).visibilityState;
    document.dispatchEvent(new Event('visibilitychange'));
    await framesAbove(element, hidden);
  });

  it('settles before its first frame by default, within its start-up budget', async () => {
    const warn = vi.spyOn(console, 'warn');
    const mountedAt = performance.now();
    const settled = document.createElement('windshield-rain'); // no settle attribute: the default
    settled.style.width = '240px';
    settled.style.height = '120px';
    document.body.append(settled);
    onCleanup(() => settled.remove());
    const dry = mount({ settle: '0' });
    const bad = mount({ settle: '-3' });
    expect(settled.settle).toBe(20);
    expect(dry.settle).toBe(0);
    expect(bad.settle).toBe(20); // reported, and the default kept
    expect(warn.mock.calls.some((call) => String(call[0]).includes('settle="-3"'))).toBe(true);
    // settle="0": drawn at once, a dry glass
    await framesAbove(dry, 0);
    expect(dry.controller.simulation.time).toBeLessThan(1);
    // the default: its first frame shows the glass after 20 simulated seconds of rain, or after as
    // many as 3 s of the page's time allowed (software WebGL is that slow)
    let firstFrameAt = 0;
    await expect.poll(() => (settled.stats().frames > 0 ? (firstFrameAt ||= performance.now()) : 0), { timeout: 60_000, interval: 20 }).toBeGreaterThan(0);
    const time = settled.controller.simulation.time;
    expect(time).toBeGreaterThan(0.5);
    expect(time >= 20 || firstFrameAt - mountedAt >= 3000).toBe(true);
    expect(settled.stats().drops).toBeGreaterThan(10);
  });

  it('a settle out of its wall-clock budget shows the glass as it is', async () => {
    const box = document.createElement('div');
    box.style.width = '240px';
    box.style.height = '120px';
    document.body.append(box);
    const windshield = createWindshield(box, { settle: 20, settleBudget: 1 });
    try {
      await framesAbove(windshield, 0);
      // the loop's first slice outlasts 1 ms: the rest of the 20 s is skipped
      expect(windshield.simulation.time).toBeGreaterThan(0);
      expect(windshield.simulation.time).toBeLessThan(20);
    } finally {
      windshield.dispose();
      box.remove();
    }
  });

  it('runs several on one page', async () => {
    const elements = [mount({ rain: '5' }), mount({ rain: '15', glass: 'untreated' }), mount({ rain: '25', split: '' })];
    for (const element of elements) await framesAbove(element, 1);
    const sims = new Set(elements.map((e) => e.controller.simulation));
    expect(sims.size).toBe(3);
    expect(elements[2].shadowRoot!.querySelector('.labels')!.hasAttribute('hidden')).toBe(false);
    expect(elements[2].shadowRoot!.querySelector('.label.left')!.textContent).toContain('untreated');
  });

  it('shows a panel in its shadow root with the gui attribute', () => {
    const element = mount({ gui: '' });
    const panel = element.shadowRoot!.querySelector('.lil-gui');
    expect(panel).not.toBeNull();
    expect(document.querySelector('.lil-gui')).toBeNull(); // not in the page
    element.removeAttribute('gui');
    expect(element.shadowRoot!.querySelector('.lil-gui')).toBeNull();
  });
});

describe('createWindshield()', () => {
  it('runs in any element and frees everything on dispose()', async () => {
    const box = document.createElement('div');
    box.style.width = '200px';
    box.style.height = '100px';
    document.body.append(box);
    onCleanup(() => box.remove());
    const windshield = createWindshield(box, { params: { rainRate: 20, carSpeed: 80 }, settle: 0 });
    expect(windshield.params.rainRate).toBe(20);
    expect(windshield.set('recedingAngle', 150).ok).toBe(false); // above θa: rejected, kept
    expect(windshield.params.recedingAngle).toBe(95);
    await framesAbove(windshield, 1);
    windshield.pause();
    const time = windshield.simulation.time;
    windshield.step(24);
    expect(windshield.simulation.time).toBeCloseTo(time + 0.1, 9);
    windshield.resume();
    const gl = windshield.renderer!.getContext();
    windshield.dispose();
    expect(box.querySelector('canvas')).toBeNull();
    expect(gl.isContextLost()).toBe(true);
  });
});
