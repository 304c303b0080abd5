// The element's newer attributes under hostile values (issue 25, item 11): `settle` out of range
// or not a number, `micro-droplet-url` pointing at a page, a script address or nothing, and a
// thousand attribute changes in one task. Each bad value is one message and a fallback; nothing
// throws, nothing runs, the glass goes on drawing.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { SCENE_SETTLE } from '../../src/widget/playerOptions';
import { cleanup, framesAbove, mountWindshield } from '../helpers/widgetHelpers';

afterEach(async () => {
  await cleanup();
  vi.restoreAllMocks();
});

describe('<windshield-rain> attributes under hostile values', () => {
  it('settle of 1e9, NaN, −5 or text: one console warning each naming it, and the default settle', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const element = mountWindshield();
    for (const value of ['1e9', 'NaN', '-5', 'twenty']) {
      element.setAttribute('settle', value);
      expect(element.settle).toBe(SCENE_SETTLE);
    }
    // attribute warnings go to the console, as the README says ("a bad value logs one warning")
    const said = warn.mock.calls.map((args) => String(args[0])).filter((m) => m.includes('settle='));
    expect(said).toHaveLength(4);
    for (const [k, value] of ['1e9', 'NaN', '-5', 'twenty'].entries()) expect(said[k]).toContain(value);
    element.setAttribute('settle', '3');
    expect(element.settle).toBe(3);
  });

  it('micro-droplet-url of a script address or an HTML page: said once each, nothing runs, the glass draws on', async () => {
    const alert = vi.spyOn(window, 'alert').mockImplementation(() => {});
    const messages: string[] = [];
    const element = mountWindshield({}, { messages });
    await framesAbove(element, 0);
    const href = location.href;
    element.setAttribute('micro-droplet-url', 'javascript:alert(1)');
    await expect.poll(() => messages.filter((m) => m.includes('micro-droplet map')).length, { timeout: 60_000 }).toBe(1);
    element.setAttribute('micro-droplet-url', location.href); // this page: HTML, not a picture
    await expect.poll(() => messages.filter((m) => m.includes('micro-droplet map')).length, { timeout: 60_000 }).toBe(2);
    const said = messages.filter((m) => m.includes('micro-droplet map'));
    expect(said[0]).toContain('javascript:alert(1)');
    expect(said[1]).toContain('did not load');
    expect(alert).not.toHaveBeenCalled();
    expect(location.href).toBe(href);
    const frames = element.stats().frames;
    await framesAbove(element, frames);
  });

  it('a thousand attribute changes in one task: the last value wins, the simulation stays finite, the glass draws on', async () => {
    const messages: string[] = [];
    const element = mountWindshield({ rain: '5' }, { messages });
    await framesAbove(element, 0);
    const names = ['rain', 'speed', 'crosswind', 'wiper', 'glass', 'time-scale'];
    const values: Record<string, (k: number) => string> = {
      rain: (k) => String(k % 200),
      speed: (k) => String((k * 7) % 300),
      crosswind: (k) => String((k % 100) - 50),
      wiper: (k) => ['off', 'intermittent', 'low', 'high'][k % 4],
      glass: (k) => ['untreated', 'silicone', 'fas', 'ods', 'superhydrophobic'][k % 5],
      'time-scale': (k) => String(1 + (k % 3)),
    };
    for (let k = 0; k < 1000; k++) element.setAttribute(names[k % names.length], values[names[k % names.length]](k));
    // k = 996 … 999 set the last rain, speed, crosswind and wiper; 994, 995 the last glass and time scale
    const sim = element.controller.simulation;
    expect(sim.params.rainRate).toBe(Number(values.rain(996)));
    expect(sim.params.carSpeed).toBe(Number(values.speed(997)));
    expect(sim.params.crosswind).toBe(Number(values.crosswind(998)));
    expect(sim.params.wiperMode).toBe(values.wiper(999));
    expect(messages).toEqual([]);
    const frames = element.stats().frames;
    await framesAbove(element, frames + 2);
    const pool = sim.pool;
    for (let i = 0; i < pool.count; i++) expect(Number.isFinite(pool.posU[i] + pool.posV[i] + pool.velU[i] + pool.velV[i])).toBe(true);
  });
});
