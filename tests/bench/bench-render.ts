// Renderer benchmark: builds bench/render.html, opens it in headless Chromium (SwiftShader WebGL2
// unless CHROMIUM_ARGS says otherwise) at 1280×720 and prints one JSON line per case:
// {drops, fps, msPerFrame, ...} for 0, 1k and 10k drops with the physics running.
//   npm run bench:render [-- --seconds 4 --background picture|road --drops 0,1000,10000]
import { resolve } from 'node:path';
import { build, preview } from 'vite';
import { chromium } from 'playwright-core';

type BenchWindow = { benchResult?: unknown; benchError?: string };

const argv = process.argv.slice(2);
const option = (name: string, fallback: string): string => {
  const i = argv.indexOf(`--${name}`);
  return i >= 0 && argv[i + 1] ? argv[i + 1] : fallback;
};
const seconds = Number(option('seconds', '4'));
const background = option('background', 'picture');
const cases = option('drops', '0,1000,10000').split(',').map(Number);
const configFile = resolve(import.meta.dirname, '../bench/vite.config.ts');

await build({ configFile, logLevel: 'warn' });
const server = await preview({ configFile, preview: { port: 4179, strictPort: false }, logLevel: 'warn' });
const base = server.resolvedUrls?.local[0] ?? 'http://localhost:4179/';

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: (process.env.CHROMIUM_ARGS ?? '--no-sandbox --disable-background-networking --use-angle=swiftshader --enable-unsafe-swiftshader').split(' '),
});
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  page.on('console', (message) => {
    if (message.type() === 'error') console.error(`[page] ${message.text()}`);
  });
  const renderer = await (async () => {
    await page.goto(`${base}bench/render.html?drops=0&seconds=0.1`);
    await page.waitForFunction(() => (window as unknown as BenchWindow).benchResult || (window as unknown as BenchWindow).benchError, undefined, { timeout: 60_000 });
    return page.evaluate(() => {
      const gl = document.createElement('canvas').getContext('webgl2');
      const info = gl?.getExtension('WEBGL_debug_renderer_info');
      return info && gl ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : 'unknown';
    });
  })();
  console.error(`WebGL renderer: ${renderer}`);
  for (const drops of cases) {
    await page.goto(`${base}bench/render.html?drops=${drops}&seconds=${seconds}&background=${background}`);
    await page.waitForFunction(() => (window as unknown as BenchWindow).benchResult || (window as unknown as BenchWindow).benchError, undefined, { timeout: (seconds + 60) * 1000 });
    const error = await page.evaluate(() => (window as unknown as BenchWindow).benchError);
    if (error) throw new Error(error);
    const result = await page.evaluate(() => (window as unknown as BenchWindow).benchResult);
    console.log(JSON.stringify(result));
  }
} finally {
  await browser.close();
  server.httpServer.close();
}
