// Saves public/screenshot.png (1280×720): builds the site, serves it with `vite preview`, opens the
// demo in headless Chromium, lets the rain build up and takes the picture without the panel.
//   npm run screenshot [-- --seconds 12 --query "rainRate=12&carSpeed=90"]
import { mkdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { openSite } from '../tests/e2e/harness';

const argv = process.argv.slice(2);
const option = (name: string, fallback: string): string => {
  const i = argv.indexOf(`--${name}`);
  return i >= 0 && argv[i + 1] !== undefined ? argv[i + 1] : fallback;
};
const seconds = Number(option('seconds', '14'));
const query = option('query', '');
const out = resolve(import.meta.dirname, '../public/screenshot.png');

const site = await openSite();
try {
  const page = await site.browser.newPage({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  page.on('console', (message) => {
    if (message.type() === 'error' || message.type() === 'warning') console.error(`[page] ${message.text()}`);
  });
  await page.goto(`${site.base}index.html${query ? `?${query}` : ''}`);
  await page.waitForFunction(() => window.windshield?.stats().frames > 0, undefined, { timeout: 120_000 });
  // software WebGL draws a few frames a second: advance the simulation itself to a settled glass,
  // with the road moving as it would, then let a few real frames draw it
  await page.evaluate(() => {
    window.windshield.gui.gui.hide();
    window.windshield.pause();
  });
  for (let t = 0; t < seconds; t++) {
    await page.evaluate(() => {
      const w = window.windshield;
      w.advance(1, 0.1);
      // wait for the GPU (software WebGL queues draws far behind the script)
      const gl = w.renderer!.getContext();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    });
  }
  await page.evaluate(() => window.windshield.resume());
  const frames = await page.evaluate(() => window.windshield.stats().frames);
  await page.waitForFunction((n) => window.windshield.stats().frames > n + 2, frames, { timeout: 120_000 });
  mkdirSync(resolve(out, '..'), { recursive: true });
  // the stats readout shows software WebGL's frame rate, which says nothing about the picture
  await page.evaluate(() => document.getElementById('stats')?.style.setProperty('visibility', 'hidden'));
  await page.screenshot({ path: out });
  const stats = await page.evaluate(() => window.windshield.stats());
  console.log(`saved ${out}: ${stats.drops} drops, ${stats.fps.toFixed(1)} fps`);
} finally {
  await site.close();
}
