// Many widgets on one page: they share one WebGL renderer (a page gets about 16 contexts, and
// Chromium evicts the oldest beyond that), each shows its own picture, each animates, and a
// context loss and restore brings every one back.
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import { defineWindshieldElement, type WindshieldRainElement } from '../../src/entries';
import { rendererUsers } from '../../src/widget/sharedRenderer';
import { allFramesAbove } from '../helpers/widgetHelpers';

const COUNT = 30;
const mounted: HTMLElement[] = [];

beforeAll(() => {
  defineWindshieldElement();
});

afterEach(async () => {
  for (const element of mounted.splice(0)) element.remove();
  await Promise.resolve();
});

/** What a canvas shows: its pixels' luminance, one value per pixel. */
function picture(element: WindshieldRainElement): Float64Array {
  const canvas = element.shadowRoot!.querySelector('canvas')!;
  const { data } = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height);
  const out = new Float64Array(data.length / 4);
  for (let i = 0; i < out.length; i++) out[i] = 0.2126 * data[4 * i] + 0.7152 * data[4 * i + 1] + 0.0722 * data[4 * i + 2];
  return out;
}

const spread = (a: Float64Array): number => {
  const mean = a.reduce((s, v) => s + v, 0) / a.length;
  return Math.sqrt(a.reduce((s, v) => s + (v - mean) ** 2, 0) / a.length);
};
const meanDifference = (a: Float64Array, b: Float64Array): number => a.reduce((s, v, i) => s + Math.abs(v - b[i]), 0) / a.length;


describe(`${COUNT} widgets on one page`, () => {
  it('share one renderer, each animates its own picture, and all come back after a context loss', { timeout: 300_000 }, async () => {
    const t0 = performance.now();
    const stage = (name: string): void => console.log(`${name}: ${((performance.now() - t0) / 1000).toFixed(1)} s`);
    const box = document.createElement('div');
    box.style.cssText = 'display: grid; grid-template-columns: repeat(6, 48px); gap: 2px';
    document.body.append(box);
    mounted.push(box);
    // a small still picture behind the glass (the road scene would add a 3D render per widget and
    // frame, which software WebGL on a loaded machine cannot afford 30 times)
    const picture0 = document.createElement('canvas');
    picture0.width = 32;
    picture0.height = 16;
    const context = picture0.getContext('2d')!;
    const gradient = context.createLinearGradient(0, 0, 32, 16);
    gradient.addColorStop(0, '#203040');
    gradient.addColorStop(1, '#c0c8d0');
    context.fillStyle = gradient;
    context.fillRect(0, 0, 32, 16);
    const src = picture0.toDataURL('image/png');
    const elements: WindshieldRainElement[] = [];
    for (let i = 0; i < COUNT; i++) {
      const element = document.createElement('windshield-rain');
      element.style.width = '48px';
      element.style.height = '24px';
      element.setAttribute('settle', '0'); // 30 settles would be minutes of software WebGL
      element.setAttribute('rain', '60');
      element.setAttribute('src', src);
      element.setAttribute('seed', String(i + 1));
      // every other one has the wiper sweeping: pictures that differ by more than the drops
      if (i % 2 === 1) element.setAttribute('wiper', 'high');
      box.append(element);
      elements.push(element);
    }
    await allFramesAbove(elements, elements.map(() => 1), 200_000);
    stage('all drew 2 frames');

    const renderer = elements[0].controller.renderer!;
    expect(new Set(elements.map((e) => e.controller.renderer)).size).toBe(1);
    expect(rendererUsers()).toBe(COUNT);
    let lost = 0;
    renderer.domElement.addEventListener('webglcontextlost', () => lost++);

    // each canvas shows a picture (not one flat colour) that changes as it animates
    const before = elements.map(picture);
    const frames = elements.map((e) => e.stats().frames);
    await allFramesAbove(elements, frames.map((f) => f + 2), 200_000);
    const after = elements.map(picture);
    stage('all drew 2 more');
    await page.screenshot({ element: box, path: '../../test-results/screenshots/many-widgets.png' });
    for (let i = 0; i < COUNT; i++) {
      expect(spread(after[i]), `widget ${i} shows a picture`).toBeGreaterThan(3);
      expect(meanDifference(before[i], after[i]), `widget ${i} animates`).toBeGreaterThan(0.05);
    }
    // its own picture: neighbours (another seed, another wiper) differ
    for (let i = 1; i < COUNT; i++) expect(meanDifference(after[i], after[i - 1]), `widgets ${i - 1} and ${i}`).toBeGreaterThan(0.05);
    expect(lost).toBe(0);

    // a context loss stops them all; every one comes back on a fresh renderer with its drops
    const sims = elements.map((e) => e.controller.simulation);
    const extension = renderer.getContext().getExtension('WEBGL_lose_context')!;
    const gone = new Promise((done) => renderer.domElement.addEventListener('webglcontextlost', done, { once: true }));
    extension.loseContext();
    await gone;
    const drops = sims.map((s) => s.pool.count);
    expect(elements.every((e) => !e.controller.player.running)).toBe(true);
    await allFramesAbove(elements, elements.map((e) => e.stats().frames), 200_000);
    const fresh = elements[0].controller.renderer!;
    expect(fresh).not.toBe(renderer);
    expect(new Set(elements.map((e) => e.controller.renderer)).size).toBe(1);
    expect(rendererUsers()).toBe(COUNT);
    stage('all drew after the restore');
    for (let i = 0; i < COUNT; i++) {
      expect(elements[i].controller.simulation).toBe(sims[i]);
      expect(sims[i].pool.count).toBeGreaterThanOrEqual(Math.min(drops[i], 1));
      expect(spread(picture(elements[i])), `widget ${i} after the restore`).toBeGreaterThan(3);
    }

    // the last one removed gives the context back
    const gl = fresh.getContext();
    box.remove();
    await Promise.resolve();
    await Promise.resolve();
    expect(rendererUsers()).toBe(0);
    expect(gl.isContextLost()).toBe(true);
  });
});
