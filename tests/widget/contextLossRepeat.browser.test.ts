// Ten widgets through thirty context losses in a row (issue 25, item 12): after each, all of them
// come back on one fresh shared renderer with their own simulations, the old context is given
// back (none piles up towards Chromium's limit of about 16), and removing them frees the last one.
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { defineWindshieldElement, type WindshieldRainElement } from '../../src/entries';
import { rendererUsers } from '../../src/widget/sharedRenderer';
import { allFramesAbove } from '../helpers/widgetHelpers';

const WIDGETS = 10;
const LOSSES = 30;
const mounted: HTMLElement[] = [];

beforeAll(() => {
  defineWindshieldElement();
});

afterEach(async () => {
  for (const element of mounted.splice(0)) element.remove();
  await Promise.resolve();
});


describe(`${WIDGETS} widgets, ${LOSSES} context losses`, () => {
  it('every loss brings all of them back on one fresh renderer, the old contexts given back', { timeout: 400_000 }, async () => {
    const box = document.createElement('div');
    document.body.append(box);
    mounted.push(box);
    // a still picture behind the glass: the road scene would be a 3D render per widget and frame
    const picture = document.createElement('canvas');
    picture.width = 16;
    picture.height = 8;
    const context = picture.getContext('2d')!;
    context.fillStyle = '#607080';
    context.fillRect(0, 0, 16, 8);
    const src = picture.toDataURL('image/png');
    const elements: WindshieldRainElement[] = [];
    for (let i = 0; i < WIDGETS; i++) {
      const element = document.createElement('windshield-rain');
      element.style.cssText = 'display: inline-block; width: 32px; height: 16px';
      for (const [name, value] of Object.entries({ settle: '0', rain: '40', src, seed: String(i + 1) })) element.setAttribute(name, value);
      box.append(element);
      elements.push(element);
    }
    await allFramesAbove(elements, elements.map(() => 0));
    const sims = elements.map((e) => e.controller.simulation);
    const contexts: WebGL2RenderingContext[] = [];
    for (let k = 0; k < LOSSES; k++) {
      const renderer = elements[0].controller.renderer!;
      const gl = renderer.getContext() as WebGL2RenderingContext;
      contexts.push(gl);
      const gone = new Promise((done) => renderer.domElement.addEventListener('webglcontextlost', done, { once: true }));
      gl.getExtension('WEBGL_lose_context')!.loseContext();
      await gone;
      await allFramesAbove(elements, elements.map((e) => e.stats().frames));
      const fresh = elements[0].controller.renderer!;
      expect(fresh, `loss ${k}: a fresh renderer`).not.toBe(renderer);
      expect(new Set(elements.map((e) => e.controller.renderer)).size, `loss ${k}: one renderer`).toBe(1);
      expect(rendererUsers(), `loss ${k}: every widget on it`).toBe(WIDGETS);
      expect(elements.map((e) => e.controller.simulation), `loss ${k}: the same simulations`).toEqual(sims);
    }
    // the lost contexts stay lost (given back, not restored behind the page's back); the one in use is live
    expect(contexts.every((gl) => gl.isContextLost())).toBe(true);
    const last = elements[0].controller.renderer!.getContext();
    expect(last.isContextLost()).toBe(false);
    for (const sim of sims) for (let i = 0; i < sim.pool.count; i++) expect(Number.isFinite(sim.pool.posU[i] + sim.pool.posV[i])).toBe(true);
    box.remove();
    mounted.length = 0;
    await Promise.resolve();
    await Promise.resolve();
    expect(rendererUsers()).toBe(0);
    expect(last.isContextLost()).toBe(true);
  });
});
