// The README's screenshots: every scene preset at 1280×720 and 1920×1080, a few seconds into the
// demo as a visitor opens it (the glass settled before its first frame, see README "Start-up"),
// without the panel, as JPEG in docs/screenshots/. Builds the site, serves it with `vite preview`
// and opens the demo in headless Chromium.
//   npm run screenshot [-- --presets default,highway-heavy-rain --sizes 1280x720 --seconds 3 --quality 80 --png /tmp/shots]
//   (`--query mistRefillGain=1&wetFilm=2` adds link settings; `--out DIR` writes the JPEGs there instead)
import { mkdirSync, statSync } from 'node:fs';
import { resolve } from 'node:path';
import { SCENE_PRESETS } from '../src/widget/presets';
import { openSite } from '../tests/e2e/harness';

const argv = process.argv.slice(2);
const option = (name: string, fallback: string): string => {
  const i = argv.indexOf(`--${name}`);
  return i >= 0 && argv[i + 1] !== undefined ? argv[i + 1] : fallback;
};
const presets = option('presets', Object.keys(SCENE_PRESETS).join(',')).split(',');
const unknown = presets.filter((name) => !Object.hasOwn(SCENE_PRESETS, name));
if (unknown.length > 0) {
  // the demo would quietly open its default scene under the name asked for
  console.error(`screenshot: no scene preset ${unknown.join(', ')} (there are ${Object.keys(SCENE_PRESETS).join(', ')})`);
  process.exit(2);
}
const sizes = option('sizes', '1280x720,1920x1080').split(',').map((size) => size.split('x').map(Number) as [number, number]);
const seconds = Number(option('seconds', '3'));
const quality = Number(option('quality', '80'));
/** Also save each picture as PNG in this folder (to look at them with a viewer that reads only PNG). */
const pngDir = option('png', '');
/** Extra link settings (a query string without '?'), for trying a look without touching the docs. */
const query = option('query', '');
const outDir = resolve(option('out', resolve(import.meta.dirname, '../docs/screenshots')));
mkdirSync(outDir, { recursive: true });

const site = await openSite();
let total = 0;
try {
  for (const [width, height] of sizes) {
    for (const preset of presets) {
      const page = await site.browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
      page.on('console', (message) => {
        if (message.type() === 'error' || message.type() === 'warning') console.error(`[page ${preset}] ${message.text()}`);
      });
      await page.goto(`${site.base}index.html?preset=${encodeURIComponent(preset)}${query === '' ? '' : `&${query}`}`);
      // the first frame is drawn once the glass has settled (seconds of software WebGL)
      await page.waitForFunction(() => window.windshield?.stats().frames > 0, undefined, { timeout: 300_000 });
      await page.evaluate((s) => {
        const w = window.windshield;
        w.gui.gui.hide();
        document.getElementById('stats')?.style.setProperty('visibility', 'hidden');
        w.pause();
        // software WebGL draws a few frames a second: advance the simulation itself, frame by frame
        // at 15 per second, as the running demo would
        w.advance(s, 1 / 15);
        w.player.renderNow(0);
        const gl = w.renderer!.getContext();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4)); // waits for the GPU
      }, seconds);
      const path = resolve(outDir, `${preset}-${width}x${height}.jpg`);
      await page.screenshot({ path, type: 'jpeg', quality });
      if (pngDir !== '') {
        mkdirSync(pngDir, { recursive: true });
        await page.screenshot({ path: resolve(pngDir, `${preset}-${width}x${height}.png`) });
      }
      const stats = await page.evaluate(() => window.windshield.stats());
      const bytes = statSync(path).size;
      total += bytes;
      console.log(`${path}: ${(bytes / 1024).toFixed(0)} KiB, ${stats.drops} drops at ${stats.time.toFixed(1)} s`);
      await page.close();
    }
  }
} finally {
  await site.close();
}
console.log(`${(total / 1024).toFixed(0)} KiB in all`);
