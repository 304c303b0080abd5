// End to end: the built site (vite build + vite preview) in headless Chromium through
// playwright-core. The demo loads cleanly and animates, the panel drives the simulation, a link
// restores a scene, the split view sheds more on the coated half, a video file shows through the
// glass, a broken video falls back to the road, and the embed page runs under its CSP.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { e2eOutDir, openPage, openSite, type Site } from './harness';

const root = resolve(import.meta.dirname, '../..');
let site: Site;

// each test opens a page of software WebGL: room for a loaded machine (a fast one takes seconds)
vi.setConfig({ testTimeout: 240_000 });
const POLL = { timeout: 30_000 };

beforeAll(async () => {
  site = await openSite();
}, 180_000);

afterAll(async () => {
  await site?.close();
});

/** Waits until the demo has drawn more than `frames` frames. */
async function framesAbove(page: Page, frames: number): Promise<void> {
  await page.waitForFunction((n) => (window.windshield?.stats().frames ?? 0) > n, frames, { timeout: 90_000, polling: 100 });
}

/** Draws a frame now and returns the canvas as a coarse grid of RGB sums (same task: the buffer is intact). */
async function sampleCanvas(page: Page): Promise<number[]> {
  return page.evaluate(() => {
    const w = window.windshield;
    w.player.renderNow(0);
    const gl = w.renderer!.getContext();
    const width = gl.drawingBufferWidth;
    const height = gl.drawingBufferHeight;
    const pixels = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const cells: number[] = [];
    const nx = 16;
    const ny = 9;
    for (let cy = 0; cy < ny; cy++) {
      for (let cx = 0; cx < nx; cx++) {
        let sum = 0;
        for (let y = Math.floor((cy * height) / ny); y < Math.floor(((cy + 1) * height) / ny); y += 2) {
          for (let x = Math.floor((cx * width) / nx); x < Math.floor(((cx + 1) * width) / nx); x += 2) {
            const i = (y * width + x) * 4;
            sum += pixels[i] + pixels[i + 1] + pixels[i + 2];
          }
        }
        cells.push(sum);
      }
    }
    return cells;
  });
}

const difference = (a: number[], b: number[]): number => a.reduce((total, value, i) => total + Math.abs(value - b[i]), 0) / a.reduce((t, v) => t + v, 1);

describe('the demo', () => {
  it('loads without console errors and animates', async () => {
    const { page, errors } = await openPage(site, 'index.html');
    try {
      await framesAbove(page, 2);
      const first = await page.evaluate(() => window.windshield.stats());
      await page.waitForFunction((n) => window.windshield.stats().frames > n + 2, first.frames, { timeout: 60_000 });
      const later = await page.evaluate(() => window.windshield.stats());
      expect(later.time).toBeGreaterThan(first.time);
      expect(later.budget.rainedCount).toBeGreaterThan(first.budget.rainedCount);
      expect(later.drops).toBeGreaterThan(0);
      // the default scene
      const params = await page.evaluate(() => window.windshield.params);
      expect([params.rainRate, params.carSpeed, params.advancingAngle, params.recedingAngle, params.wiperMode]).toEqual([8, 60, 115, 95, 'off']);
      expect(await page.locator('#stats').textContent()).toMatch(/fps · \d+ drops · sim [\d.]+ ms · render [\d.]+ ms/);

      // keyboard: space pauses, w cycles the wiper, g hides the panel
      await page.keyboard.press(' ');
      expect(await page.evaluate(() => window.windshield.paused)).toBe(true);
      await page.keyboard.press(' ');
      expect(await page.evaluate(() => window.windshield.paused)).toBe(false);
      await page.keyboard.press('w');
      expect(await page.evaluate(() => window.windshield.params.wiperMode)).toBe('intermittent');
      await page.keyboard.press('g');
      expect(await page.locator('.lil-gui.lil-root').isVisible()).toBe(false);
      await page.keyboard.press('g');
      expect(await page.locator('.lil-gui.lil-root').isVisible()).toBe(true);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('drives the simulation from the panel, reverts a rejected value, and restores a shared link', async () => {
    const { page, errors } = await openPage(site, 'index.html');
    try {
      await framesAbove(page, 0);
      const field = (label: string) => page.getByRole('textbox', { name: label, exact: true });
      await field('rain rate (mm/h)').fill('25');
      await field('rain rate (mm/h)').press('Enter');
      expect(await page.evaluate(() => window.windshield.params.rainRate)).toBe(25);
      await field('car speed (km/h)').fill('110');
      await field('car speed (km/h)').press('Enter');
      await page.getByRole('combobox', { name: 'coating', exact: true }).selectOption({ label: 'untreated glass (40°/8°)' });
      const params = await page.evaluate(() => window.windshield.params);
      expect([params.carSpeed, params.advancingAngle, params.recedingAngle, params.dropShape]).toEqual([110, 40, 8, 'cap']);

      // receding above advancing: rejected with a message, the control shows the value in force
      await field('receding θr (°)').fill('60');
      await field('receding θr (°)').press('Enter');
      expect(await page.evaluate(() => window.windshield.params.recedingAngle)).toBe(8);
      await expect.poll(() => field('receding θr (°)').inputValue(), POLL).toBe('8');
      await expect.poll(() => page.locator('.toast').allTextContents(), POLL).toEqual(expect.arrayContaining([expect.stringContaining('must not exceed')]));

      // the link (written after a short pause) holds only what differs from the base scene
      await page.waitForFunction(() => location.search.includes('rainRate=25'), undefined, { timeout: 10_000 });
      const link = await page.evaluate(() => window.windshield.shareUrl());
      expect(link).toContain('carSpeed=110');
      expect(link).not.toContain('tilt=');
      await page.evaluate(() => window.windshield.pause()); // leave the software GPU to the new page
      const reopened = await site.browser.newPage({ viewport: { width: 320, height: 180 } });
      try {
        await reopened.goto(link, { waitUntil: 'domcontentloaded' });
        await reopened.waitForFunction(() => window.windshield !== undefined);
        const restored = await reopened.evaluate(() => window.windshield.params);
        expect(restored).toEqual(params);
      } finally {
        await reopened.close();
      }
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('warns about bad link values and keeps the defaults', async () => {
    const page = await site.browser.newPage({ viewport: { width: 320, height: 180 } });
    const warnings: string[] = [];
    page.on('console', (m) => {
      if (m.type() === 'warning') warnings.push(m.text());
    });
    try {
      await page.goto(`${site.base}index.html?rainRate=lots&carSpeed=9999&bogus=1&wiperMode=turbo&crosswind=12`, { waitUntil: 'domcontentloaded' });
      await page.waitForFunction(() => window.windshield !== undefined);
      const params = await page.evaluate(() => window.windshield.params);
      expect([params.rainRate, params.carSpeed, params.wiperMode, params.crosswind]).toEqual([8, 60, 'off', 12]);
      expect(warnings.some((w) => w.includes('rainRate'))).toBe(true);
      expect(warnings.some((w) => w.includes('carSpeed'))).toBe(true);
      expect(warnings.some((w) => w.includes('bogus'))).toBe(true);
      expect(warnings.some((w) => w.includes('wiperMode'))).toBe(true);
    } finally {
      await page.close();
    }
  });

  it('a link with bg=webcam asks before using the camera, and uses it only after a click', async () => {
    const page = await site.browser.newPage({ viewport: { width: 640, height: 360 } });
    try {
      // count the camera requests (headless Chromium has no camera: each request fails, which is fine here)
      await page.addInitScript(() => {
        const w = window as unknown as { cameraRequests: number };
        w.cameraRequests = 0;
        const media = navigator.mediaDevices;
        const original = media.getUserMedia.bind(media);
        media.getUserMedia = (constraints) => {
          w.cameraRequests++;
          return original(constraints);
        };
      });
      await page.goto(`${site.base}index.html?bg=webcam&rainRate=20`, { waitUntil: 'domcontentloaded' });
      await framesAbove(page, 2);
      const before = await page.evaluate(() => ({
        requests: (window as unknown as { cameraRequests: number }).cameraRequests,
        kind: window.windshield.player.backgroundRequest.kind,
        rain: window.windshield.params.rainRate,
      }));
      expect(before).toEqual({ requests: 0, kind: 'road', rain: 20 });
      const question = page.locator('.toast.ask');
      await expect.poll(() => question.textContent(), POLL).toContain('This link shows your camera behind the glass. Use the camera?');
      await page.screenshot({ path: resolve(root, 'test-results/screenshots/demo-ask-camera.png') });
      await question.getByRole('button', { name: 'Use the camera' }).click();
      await expect.poll(() => page.evaluate(() => (window as unknown as { cameraRequests: number }).cameraRequests), POLL).toBe(1);
      expect(await question.count()).toBe(0);
    } finally {
      await page.close();
    }
  });

  it('a garbage link warns, falls back to the defaults, injects nothing and still animates', async () => {
    const garbage = await site.browser.newPage({ viewport: { width: 320, height: 180 } });
    const warnings: string[] = [];
    const pageErrors: string[] = [];
    garbage.on('console', (m) => {
      if (m.type() === 'warning') warnings.push(m.text());
      if (m.type() === 'error') pageErrors.push(m.text());
    });
    garbage.on('pageerror', (e) => pageErrors.push(`pageerror: ${e.message}`));
    let dialogs = 0;
    garbage.on('dialog', (d) => {
      dialogs++;
      void d.dismiss();
    });
    try {
      const query = new URLSearchParams({
        rainRate: 'abc',
        carSpeed: '0x10',
        glass: '<script>window.__injected = 1</script>',
        debugView: '<img src=x id=injected onerror="window.__injected = 2">',
        brightness: '99',
        mist: 'maybe',
        bg: '<b id=injectedBg>clip</b>',
      });
      await garbage.goto(`${site.base}index.html?${query}`, { waitUntil: 'domcontentloaded' });
      // the toasts say it as text, as the page loads (they leave after a few seconds, which a
      // loaded machine may spend on the first frames)
      await expect.poll(() => garbage.locator('.toast').count(), POLL).toBeGreaterThan(0);
      await framesAbove(garbage, 0);
      const state = await garbage.evaluate(() => ({ params: window.windshield.params, settings: { ...window.windshield.settings } }));
      expect([state.params.rainRate, state.params.carSpeed, state.params.advancingAngle, state.params.recedingAngle]).toEqual([8, 60, 115, 95]);
      expect(state.settings).toEqual({ refractionContrast: 1.25, brightness: 1.3, mist: true, specular: true, debugView: 'none', mistRefillGain: 1, wetFilm: 1, toneMapping: 'none', exposure: 0, bloomStrength: 0, bloomThreshold: 1, bloomRadius: 0.03, focus: 'glass', aperture: 4, sceneDistance: 20, shutterAngle: 180 });
      for (const key of ['rainRate', 'carSpeed', 'glass', 'debugView', 'brightness', 'mist']) {
        expect(warnings.some((w) => w.includes(key)), key).toBe(true);
      }
      expect(await garbage.locator('#injected, #injectedBg, .toast script, .toast img').count()).toBe(0);
      expect(await garbage.evaluate(() => (window as unknown as { __injected?: number }).__injected)).toBeUndefined();
      expect(dialogs).toBe(0);
      // the address that is not a video falls back to the road; the loop draws on without errors
      await expect.poll(() => garbage.evaluate(() => window.windshield.player.backgroundSource?.fellBack), { timeout: 30_000 }).toBe(true);
      const frames = await garbage.evaluate(() => window.windshield.stats().frames);
      await framesAbove(garbage, frames + 2);
      expect(pageErrors.filter((e) => !/404|Failed to load resource/.test(e))).toEqual([]);
    } finally {
      await garbage.close();
    }
  });

  it('the panel answers text typed into a number field with a message, keeping the value', async () => {
    const { page, errors } = await openPage(site, 'index.html');
    try {
      await framesAbove(page, 0);
      const field = page.getByRole('textbox', { name: 'rain rate (mm/h)', exact: true });
      await field.fill('heavy');
      await field.press('Enter');
      expect(await page.evaluate(() => window.windshield.params.rainRate)).toBe(8);
      await expect.poll(() => field.inputValue(), POLL).toBe('8');
      await expect.poll(() => page.locator('.toast').allTextContents(), POLL).toEqual(
        expect.arrayContaining([expect.stringMatching(/rain rate \(mm\/h\): "heavy" is not a number; keeping 8/)]),
      );
      // beyond the slider (0–150) but within the simulation's range (0–500): taken as typed
      await field.fill('320');
      await field.press('Enter');
      expect(await page.evaluate(() => window.windshield.params.rainRate)).toBe(320);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('sheds more drops on the coated half of the split view at 110 km/h', async () => {
    const { page, errors } = await openPage(site, 'index.html?split=1&carSpeed=110&rainRate=12');
    try {
      await framesAbove(page, 0);
      await expect.poll(() => page.locator('#labels').isVisible(), POLL).toBe(true);
      expect(await page.locator('#label-left').textContent()).toContain('untreated');
      expect(await page.locator('#label-right').textContent()).toContain('FAS');
      // deterministic: both glasses restarted and stepped the same 4 s, whatever the frame rate
      const result = await page.evaluate(() => {
        const w = window.windshield;
        w.pause();
        w.reset();
        w.step(Math.round(4 / w.params.timeStep));
        const s = w.stats();
        return { coated: s.budget, untreated: s.twinBudget, drops: s.drops, twinDrops: s.twinDrops };
      });
      expect(result.coated.rainedCount).toBe(result.untreated.rainedCount); // same rain on both
      // drops that ran off (about 2.6× as many in node at these settings; the untreated glass's
      // running drops also give themselves to its film)
      expect(result.coated.removedCount).toBeGreaterThan(2 * (result.untreated.removedCount - result.untreated.filmCount));
      expect(result.twinDrops).toBeGreaterThan(result.drops);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('shows a video file through the glass, and falls back to the road from a broken one', async () => {
    const { page, errors } = await openPage(site, 'index.html?rainRate=30&carSpeed=0');
    try {
      await framesAbove(page, 0);
      // freeze the glass and the road: only the video can change the picture
      await page.evaluate(() => {
        window.windshield.step(240);
        window.windshield.set('timeScale', 0);
      });
      const stillA = await sampleCanvas(page);
      await page.waitForTimeout(400);
      const stillB = await sampleCanvas(page);
      expect(difference(stillA, stillB)).toBeLessThan(1e-3);

      await page.locator('#file').setInputFiles(resolve(root, 'tests/fixtures/road.webm'));
      await page.waitForFunction(() => window.windshield.player.backgroundSource?.ready === true && window.windshield.player.backgroundRequest.kind === 'video', undefined, { timeout: 30_000 });
      const videoA = await sampleCanvas(page);
      expect(difference(videoA, stillB)).toBeGreaterThan(0.01); // not the road any more
      // and it plays: a later frame differs (polled: a loaded machine may take a while to draw one)
      await expect.poll(async () => difference(videoA, await sampleCanvas(page)), { timeout: 30_000, interval: 700 }).toBeGreaterThan(1e-3);
      expect(await page.evaluate(() => window.windshield.player.backgroundSource?.fellBack)).toBe(false);

      // a broken address: a short message (as text) and the road scene again, still animating
      await page.evaluate(() => window.windshield.setBackground('/missing/<b id="injected">clip</b>.mp4'));
      await expect.poll(() => page.locator('.toast').allTextContents(), { timeout: 30_000 }).toEqual(
        expect.arrayContaining([expect.stringMatching(/road scene/i)]),
      );
      expect(await page.locator('#injected').count()).toBe(0);
      expect(await page.evaluate(() => window.windshield.player.backgroundSource?.fellBack)).toBe(true);
      await page.evaluate(() => window.windshield.set('timeScale', 1));
      const frames = await page.evaluate(() => window.windshield.stats().frames);
      await framesAbove(page, frames + 1);
      // the only errors: the browser's own line for the missing file
      expect(errors.filter((e) => !/404|Failed to load resource/.test(e))).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe('the embed page', () => {
  it('has no inline script in any built page', () => {
    for (const page of ['index.html', 'src/pages/embed.html', 'src/pages/validation.html']) {
      const html = readFileSync(resolve(e2eOutDir, page), 'utf8');
      const scripts = html.match(/<script\b[^>]*>/g) ?? [];
      for (const tag of scripts) expect(tag, `${page}: ${tag}`).toMatch(/\bsrc=/);
      expect(html, page).not.toMatch(/\son[a-z]+\s*=/i);
    }
    expect(readFileSync(resolve(e2eOutDir, 'src/pages/embed.html'), 'utf8')).toContain('Content-Security-Policy');
  });

  it('runs two widgets under its CSP without violations', async () => {
    const page = await site.browser.newPage({ viewport: { width: 640, height: 900 } });
    const errors: string[] = [];
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(m.text());
    });
    page.on('pageerror', (e) => errors.push(e.message));
    try {
      await page.addInitScript(() => {
        (window as unknown as { violations: string[] }).violations = [];
        document.addEventListener('securitypolicyviolation', (e) => (window as unknown as { violations: string[] }).violations.push(`${e.violatedDirective} ${e.blockedURI}`));
      });
      await page.goto(`${site.base}src/pages/embed.html`, { waitUntil: 'domcontentloaded' });
      await page.waitForFunction(() => document.querySelectorAll('windshield-rain').length === 2);
      await page.waitForFunction(() => document.querySelector('windshield-rain')!.stats().frames > 0, undefined, { timeout: 90_000 });
      const state = await page.evaluate(() =>
        [...document.querySelectorAll('windshield-rain')].map((e) => ({ rain: e.rain, speed: e.speed, split: e.split, gui: e.shadowRoot!.querySelector('.lil-gui') !== null })),
      );
      expect(state).toEqual([
        { rain: 6, speed: 50, split: false, gui: false },
        { rain: 14, speed: 110, split: true, gui: true },
      ]);
      expect(await page.evaluate(() => (window as unknown as { violations: string[] }).violations)).toEqual([]);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('starts paused with a play button for visitors who prefer reduced motion', async () => {
    const page = await site.browser.newPage({ viewport: { width: 640, height: 900 }, reducedMotion: 'reduce' });
    try {
      await page.goto(`${site.base}src/pages/embed.html`, { waitUntil: 'domcontentloaded' });
      await page.waitForFunction(() => document.querySelectorAll('windshield-rain').length === 2);
      expect(await page.evaluate(() => [...document.querySelectorAll('windshield-rain')].map((e) => e.paused))).toEqual([true, true]);
      const play = page.locator('#town').getByRole('button', { name: 'Play the rain animation' });
      await play.click();
      expect(await page.evaluate(() => document.querySelector<HTMLElementTagNameMap['windshield-rain']>('#town')!.paused)).toBe(false);
      await expect.poll(() => play.isVisible(), POLL).toBe(false);
    } finally {
      await page.close();
    }
  });
});
