// Renderer benchmark: builds tests/bench/render/ (our page and the raindrop-fx page), serves the
// production build, opens it in headless Chromium (SwiftShader WebGL2 unless CHROMIUM_ARGS says
// otherwise) at 1280×720 and prints one JSON line per implementation and drop count (0, 1k, 10k by
// default, physics on, both given tests/bench/render/road.png as the background), then one line
// per drop count with the frame-rate ratio ours / raindrop-fx.
//   npm run bench:render [-- --seconds 4 --drops 0,1000,10000 --impl both|windshield-rain|raindrop-fx
//                            --sizes matched|default --background image|picture|road|night --profile
//                            --capture-background --screenshots DIR --size 1280x720 --query 'k=v&…'
//                            --repeat N]
// --profile adds per-pass timings of ours (each pass run to completion); --capture-background
// re-renders road.png from the procedural road scene; --screenshots saves each case's last frame.
// --markdown then also prints the results as a markdown table (markdown.ts), for docs/performance.md.
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { build, preview } from 'vite';
import { chromium, type Page } from 'playwright-core';
import { grouped, MARKDOWN, markdownTable, printMarkdown } from './markdown';

type BenchWindow = { benchResult?: Record<string, unknown> | null; benchError?: string };

const argv = process.argv.slice(2);
const option = (name: string, fallback: string): string => {
  const i = argv.indexOf(`--${name}`);
  return i >= 0 && argv[i + 1] && !argv[i + 1].startsWith('--') ? argv[i + 1] : fallback;
};
const flag = (name: string): boolean => argv.includes(`--${name}`);
const seconds = Number(option('seconds', '4'));
const background = option('background', 'image');
const sizes = option('sizes', 'matched');
const impl = option('impl', 'both');
const cases = option('drops', '0,1000,10000').split(',').map(Number);
const configFile = resolve(import.meta.dirname, 'render/vite.config.ts');
const roadPicture = resolve(import.meta.dirname, 'render/road.png');
const screenshots = option('screenshots', '');
// --query 'a=1&b=2': extra query parameters for our page (e.g. roadSamples=0, see render/render.ts)
const extraQuery = option('query', '') ? `&${option('query', '')}` : '';
// --size WxH, e.g. 3840x2160 for the 4K check on a real GPU
const [WIDTH, HEIGHT] = option('size', '1280x720').split('x').map(Number);

// a 1×1 grey PNG, so the pages build before the first capture
const PLACEHOLDER_PNG = Buffer.from(
  'iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNkaGhoAAAEAQGAk3C0KQAAAABJRU5ErkJggg==',
  'base64',
);
const capture = flag('capture-background') || !existsSync(roadPicture);
if (!existsSync(roadPicture)) writeFileSync(roadPicture, PLACEHOLDER_PNG);

await build({ configFile, logLevel: 'warn' });
let server = await preview({ configFile, preview: { port: 4179, strictPort: false }, logLevel: 'warn' });
const baseOf = (s: typeof server): string => s.resolvedUrls?.local[0] ?? 'http://localhost:4179/';

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: (process.env.CHROMIUM_ARGS ?? '--no-sandbox --disable-background-networking --use-angle=swiftshader --enable-unsafe-swiftshader').split(' '),
});

async function result(page: Page, url: string, timeoutSeconds: number): Promise<Record<string, unknown> | null> {
  await page.goto(url, { waitUntil: 'commit' });
  await page.waitForFunction(
    () => (window as unknown as BenchWindow).benchResult !== undefined || (window as unknown as BenchWindow).benchError,
    undefined,
    { timeout: timeoutSeconds * 1000 },
  );
  const error = await page.evaluate(() => (window as unknown as BenchWindow).benchError);
  if (error) throw new Error(`${url}: ${error}`);
  return page.evaluate(() => (window as unknown as BenchWindow).benchResult ?? null);
}

async function shoot(page: Page, name: string): Promise<void> {
  if (!screenshots) return;
  mkdirSync(screenshots, { recursive: true });
  await page.screenshot({ path: resolve(screenshots, `${name}.png`) });
}

try {
  const page = await browser.newPage({ viewport: { width: WIDTH, height: HEIGHT }, deviceScaleFactor: 1 });
  page.on('console', (message) => {
    if (message.type() === 'error' || message.type() === 'warning') console.error(`[page] ${message.text()}`);
  });
  page.on('pageerror', (error) => console.error(`[page] ${error.message}`));

  if (capture) {
    await result(page, `${baseOf(server)}tests/bench/render/render.html?capture=1`, 60);
    writeFileSync(roadPicture, await page.locator('canvas').screenshot({ type: 'png' }));
    console.error(`wrote ${roadPicture}`);
    server.httpServer.close();
    await build({ configFile, logLevel: 'warn' });
    server = await preview({ configFile, preview: { port: 4179, strictPort: false }, logLevel: 'warn' });
  }
  const base = baseOf(server);

  const renderer = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    const info = gl?.getExtension('WEBGL_debug_renderer_info');
    return info && gl ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : 'unknown';
  });
  console.error(`WebGL renderer: ${renderer}`);

  const timeout = seconds + 90;
  // --markdown: one row per drop count, every round's figures in it
  const rows: { drops: number; visible: unknown; ours: number[]; theirs: number[]; ratios: number[] }[] = [];
  // --repeat N: N alternating pairs per drop count (ours, theirs, ours, …), and the median ratio;
  // on a machine shared with other work, alternating keeps both sides under the same load
  const repeat = Math.max(1, Math.floor(Number(option('repeat', '1'))) || 1);
  for (const drops of cases) {
    const ratios: number[] = [];
    const row = { drops, visible: undefined as unknown, ours: [] as number[], theirs: [] as number[], ratios };
    rows.push(row);
    for (let round = 0; round < repeat; round++) {
      let ours: Record<string, unknown> | null = null;
      let theirs: Record<string, unknown> | null = null;
      if (impl !== 'raindrop-fx') {
        const profile = flag('profile') ? '&profile=1' : '';
        ours = await result(page, `${base}tests/bench/render/render.html?drops=${drops}&seconds=${seconds}&background=${background}${profile}${extraQuery}`, timeout);
        console.log(JSON.stringify(ours));
        if (ours) {
          row.ours.push(Number(ours.fps));
          row.visible = ours.dropsVisible;
        }
        await shoot(page, `windshield-rain-${drops}`);
      }
      if (impl !== 'windshield-rain') {
        theirs = await result(page, `${base}tests/bench/render/raindrop-fx.html?drops=${drops}&seconds=${seconds}&sizes=${sizes}`, timeout);
        console.log(JSON.stringify(theirs));
        if (theirs) row.theirs.push(Number(theirs.fps));
        await shoot(page, `raindrop-fx-${drops}`);
      }
      if (ours && theirs) {
        const ratio = Number(ours.fps) / Math.max(Number(theirs.fps), 1e-6);
        ratios.push(ratio);
        console.log(JSON.stringify({ ratio: +ratio.toFixed(2), drops, 'windshield-rain': ours.fps, 'raindrop-fx': theirs.fps, target: 2, pass: ratio >= 2 }));
      }
    }
    if (ratios.length > 1) {
      const sorted = [...ratios].sort((a, b) => a - b);
      const median = sorted.length % 2 ? sorted[(sorted.length - 1) / 2] : (sorted[sorted.length / 2 - 1] + sorted[sorted.length / 2]) / 2;
      console.log(JSON.stringify({ drops, medianRatio: +median.toFixed(2), ratios: ratios.map((r) => +r.toFixed(2)), target: 2, pass: median >= 2 }));
    }
  }
  if (MARKDOWN) {
    const fps = (list: number[]): string => (list.length ? list.map((f) => f.toFixed(2)).join(' / ') + ` (≈ ${Math.round(1000 / (list.reduce((a, b) => a + b, 0) / list.length))} ms)` : '–');
    const median = (list: number[]): string => {
      if (!list.length) return '–';
      const sorted = [...list].sort((a, b) => a - b);
      const m = sorted.length % 2 ? sorted[(sorted.length - 1) / 2] : (sorted[sorted.length / 2 - 1] + sorted[sorted.length / 2]) / 2;
      return `${list.map((r) => r.toFixed(2)).join(', ')} (**${m.toFixed(2)}**)`;
    };
    const table = markdownTable<(typeof rows)[number]>(
      [
        { title: 'drops', cell: (r) => (r.visible === undefined ? grouped(r.drops) : `${grouped(r.drops)} (${grouped(r.visible)} visible)`) },
        { title: 'windshield-rain FPS (ms/frame)', cell: (r) => fps(r.ours) },
        { title: 'raindrop-fx FPS (ms/frame)', cell: (r) => fps(r.theirs) },
        { title: 'ratios (median)', cell: (r) => median(r.ratios) },
      ],
      rows,
    );
    printMarkdown(table, `npm run bench:render -- ${argv.join(' ')}`.trim(), `WebGL: ${renderer}, ${WIDTH}×${HEIGHT}, background ${background}`);
  }
} finally {
  await browser.close();
  server.httpServer.close();
}
