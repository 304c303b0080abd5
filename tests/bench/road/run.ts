// Road-scene cost breakdown in headless Chromium (SwiftShader unless CHROMIUM_ARGS says otherwise):
//   npx tsx tests/bench/road/run.ts [--variants full,empty,no-sky,...] [--rounds 4] [--frames 4]
//                                   [--size 1024x512] [--screenshot FILE (the last variant's picture)]
// Prints one JSON line per variant: median and min ms per frame (to GPU completion), draw calls,
// triangles, and ms saved against `full` when it is listed. See road.ts for the edits.
import { resolve } from 'node:path';
import { build, preview } from 'vite';
import { chromium } from 'playwright-core';

const argv = process.argv.slice(2);
const option = (name: string, fallback: string): string => {
  const i = argv.indexOf(`--${name}`);
  return i >= 0 && argv[i + 1] ? argv[i + 1] : fallback;
};
const configFile = resolve(import.meta.dirname, 'vite.config.ts');
const size = option('size', '1024x512');
const screenshot = option('screenshot', '');
const [width, height] = size.split('x').map(Number);
const query = new URLSearchParams({
  variants: option('variants', 'full,empty'),
  rounds: option('rounds', '4'),
  frames: option('frames', '4'),
  size,
  ...(screenshot ? { show: '1' } : {}),
  ...(argv.includes('--raw') ? { raw: '1' } : {}),
});

await build({ configFile, logLevel: 'warn' });
const server = await preview({ configFile, preview: { port: 4189, strictPort: false }, logLevel: 'warn' });
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: (process.env.CHROMIUM_ARGS ?? '--no-sandbox --disable-background-networking --use-angle=swiftshader --enable-unsafe-swiftshader').split(' '),
});
type RoadWindow = { roadResult?: unknown; roadError?: string };
try {
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
  page.on('console', (m) => (m.type() === 'error' || m.type() === 'warning') && console.error(`[page] ${m.text()}`));
  const base = server.resolvedUrls?.local[0] ?? 'http://localhost:4189/';
  await page.goto(`${base}tests/bench/road/road.html?${query}`);
  await page.waitForFunction(() => (window as unknown as RoadWindow).roadResult !== undefined || (window as unknown as RoadWindow).roadError, undefined, { timeout: 600_000 });
  const error = await page.evaluate(() => (window as unknown as RoadWindow).roadError);
  if (error) throw new Error(error);
  const results = (await page.evaluate(() => (window as unknown as RoadWindow).roadResult)) as unknown[];
  for (const r of results) console.log(JSON.stringify(r));
  if (screenshot) await page.locator('canvas').screenshot({ path: screenshot });
} finally {
  await browser.close();
  server.httpServer.close();
}
