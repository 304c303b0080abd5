// Every windshield on a page uses one copy of a micro-droplet map (issue 27, item 13): one fetch,
// one decode, one texture, disposed with its last user; a failed load is asked for again.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { MicroDropletMap, heldMicroDropletMaps } from '../../src/render/microDroplets';

async function pictureUrl(): Promise<string> {
  const canvas = new OffscreenCanvas(32, 32);
  const context = canvas.getContext('2d')!;
  context.fillStyle = 'rgb(128, 140, 60)';
  context.fillRect(0, 0, 32, 32);
  return URL.createObjectURL(await canvas.convertToBlob({ type: 'image/png' }));
}

const arrived = (map: MicroDropletMap): boolean => map.texelsPerTile === 32;

afterEach(() => {
  vi.restoreAllMocks();
});

describe('the page-wide micro-droplet map', () => {
  it('three maps of one address: one fetch, one texture, disposed with the last', async () => {
    const url = await pictureUrl();
    const fetches = vi.spyOn(globalThis, 'fetch');
    const maps = [0, 1, 2].map(() => new MicroDropletMap({ url }));
    await expect.poll(() => maps.every(arrived), { timeout: 30_000 }).toBe(true);
    expect(fetches.mock.calls.filter(([input]) => String(input) === url)).toHaveLength(1);
    const texture = maps[0].texture;
    expect(maps[1].texture).toBe(texture);
    expect(maps[2].texture).toBe(texture);
    let disposed = 0;
    texture.addEventListener('dispose', () => disposed++);
    maps[0].dispose();
    maps[1].dispose();
    maps[1].dispose();
    expect(disposed).toBe(0);
    expect(heldMicroDropletMaps()).toBe(1);
    maps[2].dispose();
    await expect.poll(() => disposed).toBe(1);
    expect(heldMicroDropletMaps()).toBe(0);
    URL.revokeObjectURL(url);
  });

  it('a map that moves to another address gives the first back; a superseded load is not kept', async () => {
    const [first, second] = [await pictureUrl(), await pictureUrl()];
    const a = new MicroDropletMap({ url: first });
    const b = new MicroDropletMap({ url: first });
    await expect.poll(() => arrived(a) && arrived(b), { timeout: 30_000 }).toBe(true);
    const old = a.texture;
    let disposed = 0;
    old.addEventListener('dispose', () => disposed++);
    b.load(second);
    b.load(first); // back before the second arrived: the second is dropped
    b.load(second);
    await expect.poll(() => b.texture !== old, { timeout: 30_000 }).toBe(true);
    expect(disposed).toBe(0); // a still shows it
    expect(heldMicroDropletMaps()).toBe(2);
    a.dispose();
    await expect.poll(() => disposed).toBe(1);
    b.dispose();
    await expect.poll(() => heldMicroDropletMaps()).toBe(0);
    URL.revokeObjectURL(first);
    URL.revokeObjectURL(second);
  });

  it('a failed load is reported to each map and asked for again by the next', async () => {
    const missing = URL.createObjectURL(new Blob([new Uint8Array([1, 2, 3])], { type: 'image/png' }));
    const errors: string[] = [];
    const maps = [0, 1].map(() => new MicroDropletMap({ url: missing, onError: (text) => errors.push(text) }));
    await expect.poll(() => errors.length, { timeout: 30_000 }).toBe(2);
    expect(heldMicroDropletMaps()).toBe(0);
    const fetches = vi.spyOn(globalThis, 'fetch');
    const again = new MicroDropletMap({ url: missing, onError: (text) => errors.push(text) });
    await expect.poll(() => errors.length, { timeout: 30_000 }).toBe(3);
    expect(fetches.mock.calls.filter(([input]) => String(input) === missing)).toHaveLength(1);
    for (const map of [...maps, again]) map.dispose();
    URL.revokeObjectURL(missing);
  });
});
