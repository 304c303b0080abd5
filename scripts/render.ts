/**
 * Batch offline rendering: a video or a folder of frames through the windshield, frame by frame,
 * with optional ground truth. Serves the project locally (Vite), drives the same renderer in
 * headless Chromium (playwright-core) and writes what the page sends back into --out, with a
 * manifest (inputs, scene, seed, commit, a checksum of every file written).
 *
 *   npm run render -- --input clip.mp4 --out out/ --preset highway-heavy-rain --seed 7 \
 *       --size 1280x720 --ground-truth
 *   npm run render -- --input frames/ --fps 10 --output-images --format none --ground-truth \
 *       --camera-model dashcam --out out/
 *
 * Input: --input FILE|URL|FOLDER (repeatable): a video; a folder of images (one sequence, in name
 * order, --fps N (default 30) or --timestamps FILE, one time in seconds per line); or a folder of
 * clips (videos and folders of images, each rendered into its own folder under --out, clip k with
 * the seed + k).
 * Output: --out DIR (default out/), --format webm|mp4|none, --bitrate BITS_PER_S,
 * --output-images (the rained frames as frames/NNNNNN.png), --ground-truth (gt/, drops.jsonl,
 * coco.json).
 * Scene: --preset NAME, --seed N, --param name=value (repeatable), --scene FILE.json (an
 * OfflineScene: preset, params, seed, look, dropPass, fov; flags override it), --fov DEGREES,
 * --size WxH (default the input's), --warmup SECONDS (default 5), --max-gap SECONDS (the most rain
 * simulated between two frames, default 10), --frames N (the first N only).
 * Camera: --camera-model dashcam|adas, --camera-param name=value (focalLength mm, fNumber,
 * focusDistance m, sensorWidth/sensorHeight mm, glassDistance m, pitch °, across m, up, k1, k2, p1,
 * p2, exposureTime s), --camera ACROSS[,UP] (repeatable: a rig, each camera moved across by ACROSS m and up by UP of
 * the glass's height, ground truth per camera in cam0/, cam1/…).
 * --profile: print the renderer's passes' times after the first frame (for benchmarks: it changes
 * the frames after it).
 * Batch: --shard i/n: this run's share of the work, for a Kubernetes Indexed Job, a Slurm array or
 * GNU parallel: every n-th clip from the i-th, or, with one clip, its i-th n-th of the frames
 * (the glass at the range's start as the whole run has it; the run's own files named -shardIofN).
 *
 * The flags, the input and the output folder are checked before anything starts (a one-line
 * message and exit status 2); a render that fails says why in one line (status 1).
 */
import { readFileSync } from 'node:fs';
import { basename, resolve } from 'node:path';
import type { Plugin } from 'vite';
import type { RenderJob, RenderSummary } from '../src/record/renderPage';
import type { OfflineProgress } from '../src/record/offline';
import { UsageError, parseRenderArgs, prepareOutput, resolveClips, type Clip, type RenderCommand } from './render/args';
import { writeManifest } from './render/manifest';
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
let clips: Clip[];
try {
  command = parseRenderArgs(process.argv.slice(2));
  if (command.help) {
    console.log(readFileSync(import.meta.filename, 'utf8').split('*/')[0].replace(/^\/\*\*|^ \* ?/gm, ''));
    process.exit(0);
  }
  clips = resolveClips(command);
  prepareOutput(command);
} catch (error) {
  fail(error instanceof UsageError ? error.message : `cannot start: ${(error as Error).message}`);
}

const token = newToken();
let origin: string | null = null;
/** The clip being rendered: what /__render/input?i=N serves. */
let current: Clip = clips[0];
const written: string[] = [];

/** Serves the input at /__render/input and writes POST /__render/out/<name> into the output folder, for this run's page only (scripts/render/server.ts). */
function io(): Plugin {
  return {
    name: 'windshield-render-io',
    configureServer(server) {
      server.middlewares.use(
        renderIo({
          inputPath: command.remote ? null : command.inputPath,
          inputFiles: () => current.files,
          onWritten: (name) => written.push(name),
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
  // with several clips a shard takes every n-th clip; with one, its n-th of the frames
  const shard = command.shard;
  const mine = clips.filter((_, k) => shard === undefined || clips.length === 1 || k % shard.count === shard.index);
  const suffix = shard && clips.length === 1 ? `-shard${shard.index}of${shard.count}` : '';
  const baseSeed = command.scene.seed ?? (command.scene.params as { seed?: number } | undefined)?.seed ?? 1;
  const summaries: { clip: Clip; summary: RenderSummary; seed: number }[] = [];
  for (const clip of mine) {
    current = clip;
    const k = clips.indexOf(clip);
    const seed = clips.length > 1 ? baseSeed + k : baseSeed;
    const input = clip.kind === 'video' && /^https?:/i.test(clip.files[0]) ? clip.files[0] : `/__render/input?token=${token}&i=0`;
    const job: RenderJob = {
      input,
      images: clip.kind === 'images' ? clip.files.map((_, i) => `/__render/input?token=${token}&i=${i}`) : undefined,
      imageNames: clip.kind === 'images' ? clip.files.map((f) => basename(f)) : undefined,
      fps: command.fps,
      timestamps: command.timestamps,
      inputName: clip.label,
      token,
      prefix: clip.name,
      suffix,
      scene: clips.length > 1 ? { ...command.scene, seed } : command.scene,
      width: command.width,
      height: command.height,
      warmup: command.warmup,
      maxGap: command.maxGap,
      format: command.format,
      bitrate: command.bitrate,
      maxFrames: command.frames,
      shard: shard && clips.length === 1 ? shard : undefined,
      groundTruth: command.groundTruth,
      outputImages: command.outputImages,
      camera: command.camera as RenderJob['camera'],
      rig: command.rig,
      profile: command.profile,
    };
    if (mine.length > 1) console.log(`clip ${clip.name} (${clip.label})`);
    const summary: RenderSummary = await page.evaluate((j) => window.renderJob(j), job);
    process.stdout.write('\n');
    progressShown = false;
    summaries.push({ clip, summary, seed });
    const at = clip.name ? `${command.out}/${clip.name}` : command.out;
    console.log(
      `rendered ${summary.frames} frames${summary.firstFrame > 0 ? ` from frame ${summary.firstFrame}` : ''} at ${summary.width}x${summary.height} in ${summary.seconds.toFixed(1)} s (${summary.fps.toFixed(2)} fps): ` +
        (summary.files.length > 0 ? `${summary.files.map((f) => `${command.out}/${f}`).join(', ')} ${(summary.videoBytes / 1e6).toFixed(2)} MB` : `no video`) +
        (command.outputImages ? `, frames in ${at}/frames ${(summary.imageBytes / 1e6).toFixed(2)} MB` : '') +
        (job.groundTruth ? `, ground truth ${(summary.groundTruthBytes / 1e6).toFixed(2)} MB (${(summary.groundTruthBytes / summary.frames / 1e6).toFixed(2)} MB per frame)` : ''),
    );
    const perFrame = (s: number): string => `${((1000 * s) / summary.frames).toFixed(1)}`;
    const t = summary.timings;
    if (summary.profile) console.log(`passes, ms: ${Object.entries(summary.profile).map(([k, v]) => `${k} ${v}`).join(', ')}`);
    console.log(`ms per frame: decode ${perFrame(t.decode)}, simulation ${perFrame(t.simulation)}, passes ${perFrame(t.passes)}, read-back ${perFrame(t.readback)}, ground truth ${perFrame(t.groundTruth)}, encode ${perFrame(t.encode)}, files ${perFrame(t.onFrame)}`);
  }
  if (mine.length === 0) console.log(`shard ${shard!.index}/${shard!.count}: none of the ${clips.length} clips is this shard's`);
  const manifest = await writeManifest({ root, outDir: command.outDir, argv: process.argv.slice(2), suffix, written, clips: summaries.map(({ clip, seed, summary }) => ({ name: clip.name, label: clip.label, files: clip.files, seed, frames: summary.frames, firstFrame: summary.firstFrame })) });
  console.log(`manifest: ${command.out}/${manifest} (${written.length} files, sha256)`);
} catch (error) {
  process.stdout.write('\n');
  console.error(`render: ${((error as Error)?.message ?? String(error)).split('\n')[0]}`);
  code = 1;
} finally {
  await browser?.close().catch(() => {});
  await server?.close().catch(() => {});
}
process.exit(code);
