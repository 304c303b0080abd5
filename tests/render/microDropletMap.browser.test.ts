// The micro-droplet map's address: the shipped map by default, another one through the option, the
// controller and the element's `micro-droplet-url` attribute, and a map that does not load reported
// once through the message path (as a broken video is), with the glass kept as it was.
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { defineWindshieldElement, type WindshieldRainElement } from '../../src/entries';
import { MicroDropletMap, defaultMicroDropletUrl } from '../../src/render/microDroplets';
import { cleanup, mountWindshield } from '../helpers/widgetHelpers';

beforeAll(() => {
  defineWindshieldElement();
});

afterEach(cleanup);

/** Whether the page asked for `url` (the resource timing entries name every fetched address). */
const requested = (url: string): boolean =>
  performance.getEntriesByType('resource').some((entry) => entry.name === new URL(url, location.href).href);

describe('MicroDropletMap.load()', () => {
  it('loads the shipped map, keeps it when another address fails, and goes dry on null', async () => {
    const errors: string[] = [];
    const map = new MicroDropletMap({ onError: (text) => errors.push(text) });
    expect(map.texelsPerTile).toBe(1); // the 1×1 stand-in until the map arrives
    await expect.poll(() => map.texelsPerTile, { timeout: 30_000 }).toBe(512);
    const shipped = map.texture;

    map.load('/no-such-micro-droplet-map.webp');
    await expect.poll(() => errors.length, { timeout: 30_000 }).toBe(1);
    expect(errors[0]).toContain('/no-such-micro-droplet-map.webp');
    expect(map.texture).toBe(shipped); // the failure keeps the map in use

    map.load(null);
    expect(map.texelsPerTile).toBe(1);
    map.dispose();
  });

  it('drops an answer for an address no longer asked for', async () => {
    const map = new MicroDropletMap({ url: null });
    map.load(`${defaultMicroDropletUrl()}?late=1`);
    map.load(null); // asked for nothing while the first one is on its way
    await expect.poll(() => requested(`${defaultMicroDropletUrl()}?late=1`), { timeout: 30_000 }).toBe(true);
    await new Promise((done) => setTimeout(done, 200));
    expect(map.texelsPerTile).toBe(1);
    map.dispose();
  });
});

describe('<windshield-rain micro-droplet-url>', () => {
  function mount(attributes: Record<string, string>): { element: WindshieldRainElement; messages: string[] } {
    const messages: string[] = [];
    const element = mountWindshield(attributes, { width: 160, height: 90, messages });
    return { element, messages };
  }

  it('a map that does not load is said once, in the split view too, and a good one is fetched', async () => {
    const { element, messages } = mount({ 'micro-droplet-url': '/missing-map.webp', split: '' });
    await expect.poll(() => messages.filter((m) => m.includes('micro-droplet map')).length, { timeout: 60_000 }).toBe(1);
    // both halves load the address, and turning the split view on again builds the left half anew: still one message
    element.split = false;
    element.split = true;
    await expect.poll(() => element.controller.stats().frames, { timeout: 60_000 }).toBeGreaterThan(2);
    await new Promise((done) => setTimeout(done, 500));
    expect(messages.filter((m) => m.includes('micro-droplet map'))).toHaveLength(1);
    expect(messages[0]).toContain('/missing-map.webp');

    const good = `${defaultMicroDropletUrl()}?attribute=1`;
    element.microDropletUrl = good;
    expect(element.getAttribute('micro-droplet-url')).toBe(good);
    await expect.poll(() => requested(good), { timeout: 30_000 }).toBe(true);
    await new Promise((done) => setTimeout(done, 300));
    expect(messages.filter((m) => m.includes('micro-droplet map'))).toHaveLength(1);

    element.setAttribute('micro-droplet-url', '/another-missing-map.webp');
    await expect.poll(() => messages.some((m) => m.includes('/another-missing-map.webp')), { timeout: 30_000 }).toBe(true);
  });
});
