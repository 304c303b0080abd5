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
 * --warmup SECONDS (default 5), --max-gap SECONDS (the most rain simulated between two frames,
 * default 10), --frames N (the first N only), --format webm|mp4, --bitrate BITS_PER_S,
 * --fov DEGREES.
 *
 * The flags, the input and the output folder are checked before anything starts (a one-line
 * message and exit status 2); a render that fails says why in one line (status 1).
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Plugin } from 'vite';
import type { RenderJob, RenderSummary } from '../src/record/renderPage';
import type { OfflineProgress } from '../src/record/offline';
import { UsageError, checkInput, parseRenderArgs, prepareOutput, type RenderCommand } from './render/args';
import { newToken, renderIo } from './render/server';

const root = resolve(import.meta.dirname, '..');

/** True once the progress line is on the terminal (a message then starts on a line of its own). */
let progressShown = false;

function fail(message: string, code = 2): never {
  if (progressShown) process.stdout.write('\n');
  console.error(`render: ${message.split('\n')[0]}`);
  process.exit(code);
}

// whatever escapes below is still one line and a non-zero status, never a stack
process.on('uncaughtException', (error) => fail((error as Error)?.message ?? String(error), 1));
process.on('unhandledRejection', (error) => fail((error as Error)?.message ?? String(error), 1));

let command: RenderCommand;
try {
  command = parseRenderArgs(process.argv.slice(2));
  if (command.help) {
    console.log(readFileSync(import.meta.filename, 'utf8').split('*/')[0].replace(/^\/\*\*|^ \* ?/gm, ''));
    process.exit(0);
  }
  checkInput(command);
  prepareOutput(command);
} catch (error) {
  fail(error instanceof UsageError ? error.message : `cannot start: ${(error as Error).message}`);
}

const token = newToken();
let origin: string | null = null;

/** Serves the input at /__render/input and writes POST /__render/out/<name> into the output folder, for this run's page only (scripts/render/server.ts). */
function io(): Plugin {
  return {
    name: 'windshield-render-io',
    configureServer(server) {
      server.middlewares.use(
        renderIo({
          inputPath: command.remote ? null : command.inputPath,
          outDir: command.outDir,
          token,
          origin: () => origin,
          log: (message) => console.error(`\nrender: ${message}`),
        }),
      );
    },
  };
}

function clock(seconds: number): string {
  if (!Number.isFinite(seconds)) return '--:--';
  const s = Math.round(seconds);
  return `${Math.floor(s / 60)}:${String(s % 60).padStart(2, '0')}`;
}

let code = 0;
let server: import('vite').ViteDevServer | null = null;
let browser: import('playwright-core').Browser | null = null;
try {
  const { createServer } = await import('vite');
  server = await createServer({ root, configFile: false, logLevel: 'error', server: { host: '127.0.0.1', port: 5290, strictPort: false, hmr: false }, plugins: [io()] });
  await server.listen();
  const base = server.resolvedUrls?.local[0] ?? 'http://127.0.0.1:5290/';
  origin = new URL(base).origin;
  const { chromium } = await import('playwright-core');
  const executablePath = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
  browser = await chromium
    .launch({ executablePath, args: ['--no-sandbox', '--disable-background-networking', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'] })
    .catch((error: unknown) => {
      const why = ((error as Error)?.message ?? String(error)).split('\n')[0].replace(/^browserType\.launch: /, '');
      throw new Error(`Chromium did not start from ${executablePath} (${why}); set CHROMIUM_PATH to a Chromium or Chrome executable`);
    });
  const page = await browser.newPage();
  page.on('console', (message) => {
    if (message.type() === 'warning' || message.type() === 'error') console.error(`\n[page] ${message.text()}`);
  });
  page.on('pageerror', (error) => console.error(`\n[page] ${error.message}`));
  await page.exposeFunction('reportProgress', (p: OfflineProgress) => {
    const bar = p.total ? '#'.repeat(Math.round((30 * p.done) / p.total)).padEnd(30, '.') : '';
    progressShown = true;
    process.stdout.write(`\r${bar} frame ${p.done}${p.total ? `/${p.total}` : ''}  ${p.fps.toFixed(2)} fps  elapsed ${clock(p.elapsed)}  left ${clock(p.remaining)}   `);
  });
  await page.goto(new URL('src/record/render.html', base).href);
  await page.waitForFunction(() => typeof window.renderJob === 'function', undefined, { timeout: 120_000 });
  const job: RenderJob = {
    input: command.remote ? command.input : `/__render/input?token=${token}`,
    inputName: command.input,
    token,
    scene: command.scene,
    width: command.width,
    height: command.height,
    warmup: command.warmup,
    maxGap: command.maxGap,
    format: command.format,
    bitrate: command.bitrate,
    maxFrames: command.frames,
    groundTruth: command.groundTruth,
  };
  const summary: RenderSummary = await page.evaluate((j) => window.renderJob(j), job);
  process.stdout.write('\n');
  console.log(
    `rendered ${summary.frames} frames at ${summary.width}x${summary.height} in ${summary.seconds.toFixed(1)} s (${summary.fps.toFixed(2)} fps): ` +
      `${command.out}/${summary.file} ${(summary.videoBytes / 1e6).toFixed(2)} MB` +
      (job.groundTruth ? `, ground truth ${(summary.groundTruthBytes / 1e6).toFixed(2)} MB (${(summary.groundTruthBytes / summary.frames / 1e6).toFixed(2)} MB per frame)` : ''),
  );
} catch (error) {
  process.stdout.write('\n');
  console.error(`render: ${((error as Error)?.message ?? String(error)).split('\n')[0]}`);
  code = 1;
} finally {
  await browser?.close().catch(() => {});
  await server?.close().catch(() => {});
}
process.exit(code);
