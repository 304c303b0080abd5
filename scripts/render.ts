/**
 * Batch offline rendering: a video through the windshield, frame by frame, with optional ground
 * truth. Serves the project locally (Vite), drives the same renderer in headless Chromium
 * (playwright-core) and writes what the page sends back into --out.
 *
 *   npm run render -- --input clip.mp4 --out out/ --preset highway-heavy-rain --seed 7 \
 *       --size 1280x720 --ground-truth
 *
 * Options: --input FILE|URL (required), --out DIR (default out/), --preset NAME, --seed N,
 * --size WxH (default the input's), --ground-truth, --scene FILE.json (an OfflineScene: preset,
 * params, seed, look, dropPass, fov; flags override it), --param name=value (repeatable),
 * --warmup SECONDS (default 5), --frames N (the first N only), --format webm|mp4,
 * --bitrate BITS_PER_S, --fov DEGREES.
 */
import { createReadStream, existsSync, mkdirSync, readFileSync, statSync } from 'node:fs';
import { writeFile } from 'node:fs/promises';
import { dirname, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { chromium } from 'playwright-core';
import { createServer, type Plugin } from 'vite';
import type { RenderJob, RenderSummary } from '../src/record/renderPage';
import type { OfflineProgress } from '../src/record/offline';
import type { OfflineScene } from '../src/record/scene';

const root = resolve(import.meta.dirname, '..');

function fail(message: string): never {
  console.error(`render: ${message}`);
  process.exit(2);
}

const { values } = parseArgs({
  options: {
    input: { type: 'string' },
    out: { type: 'string', default: 'out' },
    preset: { type: 'string' },
    seed: { type: 'string' },
    size: { type: 'string' },
    'ground-truth': { type: 'boolean', default: false },
    scene: { type: 'string' },
    param: { type: 'string', multiple: true },
    warmup: { type: 'string' },
    frames: { type: 'string' },
    format: { type: 'string' },
    bitrate: { type: 'string' },
    fov: { type: 'string' },
    help: { type: 'boolean', short: 'h' },
  },
  strict: true,
});

if (values.help) {
  console.log(readFileSync(import.meta.filename, 'utf8').split('*/')[0].replace(/^\/\*\*|^ \* ?/gm, ''));
  process.exit(0);
}
if (!values.input) fail('--input FILE or URL is required (see --help)');
const remote = /^https?:\/\//.test(values.input);
const inputPath = remote ? '' : resolve(values.input);
if (!remote && !existsSync(inputPath)) fail(`input ${values.input} does not exist`);
const outDir = resolve(values.out!);

function number(name: string, text: string | undefined): number | undefined {
  if (text === undefined) return undefined;
  const value = Number(text);
  if (!Number.isFinite(value)) fail(`--${name} ${text} is not a number`);
  return value;
}

let scene: OfflineScene = {};
if (values.scene) {
  try {
    scene = JSON.parse(readFileSync(resolve(values.scene), 'utf8')) as OfflineScene;
  } catch (error) {
    fail(`--scene ${values.scene}: ${(error as Error).message}`);
  }
}
if (values.preset) scene.preset = values.preset;
const seed = number('seed', values.seed);
if (seed !== undefined) scene.seed = seed;
const fov = number('fov', values.fov);
if (fov !== undefined) scene.fov = fov;
for (const pair of values.param ?? []) {
  const at = pair.indexOf('=');
  if (at < 1) fail(`--param ${pair} is not name=value`);
  const name = pair.slice(0, at);
  const text = pair.slice(at + 1);
  scene.params = { ...(scene.params ?? {}), [name]: text !== '' && Number.isFinite(Number(text)) ? Number(text) : text };
}
let width: number | undefined;
let height: number | undefined;
if (values.size) {
  const match = /^(\d+)x(\d+)$/.exec(values.size);
  if (!match) fail(`--size ${values.size} is not WIDTHxHEIGHT, e.g. 1280x720`);
  width = Number(match[1]);
  height = Number(match[2]);
}
if (values.format && values.format !== 'webm' && values.format !== 'mp4') fail(`--format ${values.format} is not webm or mp4`);

/** Serves the input at /__render/input and writes POST /__render/out/<path> under the output folder. */
function io(): Plugin {
  return {
    name: 'windshield-render-io',
    configureServer(server) {
      server.middlewares.use('/__render/input', (req, res) => {
        const size = statSync(inputPath).size;
        const range = /bytes=(\d+)-(\d*)/.exec(req.headers.range ?? '');
        res.setHeader('Accept-Ranges', 'bytes');
        res.setHeader('Content-Type', 'application/octet-stream');
        if (range) {
          const start = Number(range[1]);
          const end = range[2] ? Math.min(Number(range[2]), size - 1) : size - 1;
          res.statusCode = 206;
          res.setHeader('Content-Range', `bytes ${start}-${end}/${size}`);
          res.setHeader('Content-Length', String(end - start + 1));
          createReadStream(inputPath, { start, end }).pipe(res);
        } else {
          res.setHeader('Content-Length', String(size));
          createReadStream(inputPath).pipe(res);
        }
      });
      server.middlewares.use('/__render/out/', (req, res) => {
        const name = decodeURIComponent((req.url ?? '').replace(/^\//, ''));
        const path = resolve(outDir, name);
        if (req.method !== 'POST' || !path.startsWith(outDir + '/') || name.includes('..')) {
          res.statusCode = 400;
          res.end('bad output path');
          return;
        }
        const parts: Buffer[] = [];
        req.on('data', (b: Buffer) => parts.push(b));
        req.on('end', () => {
          mkdirSync(dirname(path), { recursive: true });
          writeFile(path, Buffer.concat(parts)).then(
            () => res.end('ok'),
            (error: Error) => {
              res.statusCode = 500;
              res.end(error.message);
            },
          );
        });
      });
    },
  };
}

function clock(seconds: number): string {
  if (!Number.isFinite(seconds)) return '--:--';
  const s = Math.round(seconds);
  return `${Math.floor(s / 60)}:${String(s % 60).padStart(2, '0')}`;
}

mkdirSync(outDir, { recursive: true });
const server = await createServer({ root, configFile: false, logLevel: 'error', server: { host: '127.0.0.1', port: 5290, strictPort: false, hmr: false }, plugins: [io()] });
await server.listen();
const base = server.resolvedUrls?.local[0] ?? 'http://127.0.0.1:5290/';
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-background-networking', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
let code = 0;
try {
  const page = await browser.newPage();
  page.on('console', (message) => {
    if (message.type() === 'warning' || message.type() === 'error') console.error(`\n[page] ${message.text()}`);
  });
  page.on('pageerror', (error) => console.error(`\n[page] ${error.message}`));
  await page.exposeFunction('reportProgress', (p: OfflineProgress) => {
    const bar = p.total ? '#'.repeat(Math.round((30 * p.done) / p.total)).padEnd(30, '.') : '';
    process.stdout.write(`\r${bar} frame ${p.done}${p.total ? `/${p.total}` : ''}  ${p.fps.toFixed(2)} fps  elapsed ${clock(p.elapsed)}  left ${clock(p.remaining)}   `);
  });
  await page.goto(new URL('src/record/render.html', base).href);
  await page.waitForFunction(() => typeof window.renderJob === 'function', undefined, { timeout: 120_000 });
  const job: RenderJob = {
    input: remote ? values.input : '/__render/input',
    scene,
    width,
    height,
    warmup: number('warmup', values.warmup),
    format: values.format as RenderJob['format'],
    bitrate: number('bitrate', values.bitrate),
    maxFrames: number('frames', values.frames),
    groundTruth: values['ground-truth']!,
  };
  const summary: RenderSummary = await page.evaluate((j) => window.renderJob(j), job);
  process.stdout.write('\n');
  console.log(
    `rendered ${summary.frames} frames at ${summary.width}x${summary.height} in ${summary.seconds.toFixed(1)} s (${summary.fps.toFixed(2)} fps): ` +
      `${values.out}/${summary.file} ${(summary.videoBytes / 1e6).toFixed(2)} MB` +
      (job.groundTruth ? `, ground truth ${(summary.groundTruthBytes / 1e6).toFixed(2)} MB (${(summary.groundTruthBytes / summary.frames / 1e6).toFixed(2)} MB per frame)` : ''),
  );
} catch (error) {
  process.stdout.write('\n');
  console.error(`render: ${(error as Error).message.split('\n')[0]}`);
  code = 1;
} finally {
  await browser.close();
  await server.close();
}
process.exit(code);
