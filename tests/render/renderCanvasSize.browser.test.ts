// followCanvasSize: the drawing buffer follows the canvas's CSS size and devicePixelRatio changes.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { followCanvasSize } from '../../src/render';

/** A matchMedia whose queries change when the test says so. */
function fakeMatchMedia() {
  const listeners = new Set<() => void>();
  const queries: string[] = [];
  const matchMedia = (query: string): MediaQueryList => {
    queries.push(query);
    return {
      media: query,
      matches: true,
      addEventListener: (_: string, listener: () => void) => listeners.add(listener),
      removeEventListener: (_: string, listener: () => void) => listeners.delete(listener),
    } as unknown as MediaQueryList;
  };
  return { matchMedia, queries, listeners, fire: () => [...listeners].forEach((l) => l()) };
}

describe('followCanvasSize', () => {
  afterEach(() => {
    vi.unstubAllGlobals();
    document.body.replaceChildren();
  });

  it('resizes to the CSS size at the pixel ratio, and again when devicePixelRatio changes', () => {
    const media = fakeMatchMedia();
    vi.stubGlobal('matchMedia', media.matchMedia);
    vi.stubGlobal('devicePixelRatio', 1);
    const canvas = document.createElement('canvas');
    canvas.style.width = '200px';
    canvas.style.height = '100px';
    document.body.appendChild(canvas);
    const ratios: number[] = [];
    const sizes: [number, number][] = [];
    const stop = followCanvasSize(canvas, { setPixelRatio: (r) => ratios.push(r) }, { setSize: (w, h) => sizes.push([w, h]) }, { maxPixelRatio: 2 });
    expect(sizes).toEqual([[200, 100]]);
    expect(ratios).toEqual([1]);
    expect(media.queries).toEqual(['(resolution: 1dppx)']);

    vi.stubGlobal('devicePixelRatio', 1.5); // the window moved to another monitor
    media.fire();
    expect(ratios).toEqual([1, 1.5]);
    expect(sizes).toEqual([[200, 100], [200, 100]]);
    expect(media.queries[1]).toBe('(resolution: 1.5dppx)');
    expect(media.listeners.size).toBe(1); // re-armed, not stacked

    vi.stubGlobal('devicePixelRatio', 3); // capped at maxPixelRatio
    media.fire();
    expect(ratios).toEqual([1, 1.5, 2]);

    stop();
    expect(media.listeners.size).toBe(0);
  });
});
