import { describe, expect, it, vi } from 'vitest';
import { page } from 'vitest/browser';
import { WindshieldRenderer } from '../../src/render';
import { addDrop, createTestPicture, createTestRenderer, createTestSim, TextureBackground } from './renderHelpers';

describe('smoke', () => {
  it('renders', async () => {
    const errors = vi.spyOn(console, 'error');
    const renderer = createTestRenderer(320, 180);
    const sim = createTestSim();
    for (let i = 0; i < 40; i++) addDrop(sim.pool, -0.4 + 0.8 * Math.random(), 0.05 + 0.4 * Math.random(), 0.001 + 0.003 * Math.random());
    const w = new WindshieldRenderer(renderer, sim, { microDroplets: { url: null } });
    w.setBackground(new TextureBackground(createTestPicture(), 16 / 9));
    w.render(1 / 60);
    w.render(1 / 60);
    await page.screenshot({ element: renderer.domElement, path: '../../test-results/screenshots/smoke.png' });
    expect(errors).not.toHaveBeenCalled();
  });
});
