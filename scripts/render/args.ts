/**
 * The render command's flags, read and checked before anything starts: what it is asked to do
 * (parseRenderArgs), that the input is a readable file (checkInput), and that the output folder
 * is a folder it can write, made if missing (prepareOutput). Each refusal is a UsageError with a
 * one-line message; scripts/render.ts prints it and exits with status 2.
 */
import * as nodeFs from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import type { OfflineScene } from '../../src/record/scene';

/** A flag or file the command refuses: its message is one line, for the terminal. */
export class UsageError extends Error {
  override name = 'UsageError';
}

export interface RenderCommand {
  help: boolean;
  /** The first --input as given (a path or an http(s) URL). */
  input: string;
  /** Every --input as given (several: clips, or one per camera of a rig is not supported: clips). */
  inputs: string[];
  remote: boolean;
  /** The input's absolute path ('' for a URL). */
  inputPath: string;
  /** --out as given, and absolute. */
  out: string;
  outDir: string;
  scene: OfflineScene;
  width?: number;
  height?: number;
  warmup?: number;
  maxGap?: number;
  frames?: number;
  format?: 'webm' | 'mp4' | 'none';
  bitrate?: number;
  groundTruth: boolean;
  /** Frames per second of an image sequence, or its frames' times (s) from --timestamps. */
  fps?: number;
  timestamps?: number[];
  /** Write the rained frames as PNG images (frames/NNNNNN.png). */
  outputImages: boolean;
  /** The camera model (--camera-model, --camera-param), and the rig's offsets (--camera). */
  camera?: Record<string, number | string>;
  rig?: { across: number; up: number }[];
  /** This run's shard, i of n (--shard i/n). */
  shard?: { index: number; count: number };
  /** Print the renderer's passes' times after the first frame (--profile; benchmarks). */
  profile: boolean;
}

const OPTIONS = {
  input: { type: 'string', multiple: true },
  fps: { type: 'string' },
  timestamps: { type: 'string' },
  'output-images': { type: 'boolean', default: false },
  'camera-model': { type: 'string' },
  'camera-param': { type: 'string', multiple: true },
  camera: { type: 'string', multiple: true },
  shard: { type: 'string' },
  profile: { type: 'boolean', default: false },
  out: { type: 'string', default: 'out' },
  preset: { type: 'string' },
  seed: { type: 'string' },
  size: { type: 'string' },
  'ground-truth': { type: 'boolean', default: false },
  scene: { type: 'string' },
  param: { type: 'string', multiple: true },
  warmup: { type: 'string' },
  'max-gap': { type: 'string' },
  frames: { type: 'string' },
  format: { type: 'string' },
  bitrate: { type: 'string' },
  fov: { type: 'string' },
  help: { type: 'boolean', short: 'h' },
} as const;

/** The largest --scene file read, bytes. */
const MAX_SCENE_BYTES = 1 << 20;

/** Why a file operation failed, in words, from its error code. */
export function fsReason(error: unknown): string {
  const code = (error as NodeJS.ErrnoException | null)?.code;
  switch (code) {
    case 'ENOENT':
      return 'does not exist';
    case 'EISDIR':
      return 'is a folder, not a file';
    case 'ENOTDIR':
      return 'has a file where a folder should be on its path';
    case 'EACCES':
    case 'EPERM':
      return 'is not allowed (permission denied)';
    case 'EROFS':
      return 'is on a read-only file system';
    case 'ENOSPC':
      return 'is on a full disk';
    case 'EEXIST':
      return 'already exists';
    case 'ELOOP':
      return 'has a loop of symbolic links on its path';
    case 'ENAMETOOLONG':
      return 'is too long a name';
    default:
      return (error instanceof Error ? error.message : String(error)).split('\n')[0];
  }
}

/** `--name value` where value starts with a dash and a digit (a negative number) as `--name=value`, so it reaches the checks below rather than parseArgs' ambiguity error. */
function joinNegativeValues(argv: readonly string[]): string[] {
  const out: string[] = [];
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    const name = arg.startsWith('--') ? arg.slice(2) : '';
    const option = (OPTIONS as Record<string, { type: string }>)[name];
    if (option?.type === 'string' && i + 1 < argv.length && /^-[\d.]/.test(argv[i + 1])) {
      out.push(`${arg}=${argv[i + 1]}`);
      i++;
    } else {
      out.push(arg);
    }
  }
  return out;
}

function number(name: string, text: string | undefined): number | undefined {
  if (text === undefined) return undefined;
  const value = text.trim() === '' ? NaN : Number(text);
  if (!Number.isFinite(value)) throw new UsageError(`--${name} ${text} is not a number`);
  return value;
}

function clip(text: string): string {
  return text.length > 80 ? `${text.slice(0, 79)}…` : text;
}

/** The flags as parseArgs reads them (throws its own errors). */
function parseFlags(argv: readonly string[]) {
  return parseArgs({ args: joinNegativeValues(argv), options: OPTIONS, strict: true }).values;
}

/**
 * The command asked for by `argv` (the arguments after the script), relative paths against `cwd`.
 * Reads the --scene file; touches nothing else. Throws a UsageError.
 */
export function parseRenderArgs(argv: readonly string[], cwd = process.cwd(), fs: Pick<typeof nodeFs, 'readFileSync' | 'statSync'> = nodeFs): RenderCommand {
  let values: ReturnType<typeof parseFlags>;
  try {
    values = parseFlags(argv);
  } catch (error) {
    throw new UsageError(`${(error as Error).message.split('\n')[0]} (see --help)`);
  }
  const command: RenderCommand = { help: values.help === true, input: '', inputs: [], remote: false, inputPath: '', out: values.out ?? 'out', outDir: '', scene: {}, groundTruth: values['ground-truth'] === true, outputImages: values['output-images'] === true, profile: values.profile === true };
  if (command.help) return command;
  if (!values.input || values.input.length === 0) throw new UsageError('--input FILE or URL is required (see --help)');
  command.inputs = values.input;
  command.input = values.input[0];
  command.remote = /^https?:\/\//i.test(command.input);
  command.inputPath = command.remote ? '' : resolve(cwd, command.input);
  if (command.out.trim() === '') throw new UsageError('--out is empty: name a folder');
  command.outDir = resolve(cwd, command.out);

  if (values.scene) {
    let text: string;
    try {
      const info = fs.statSync(resolve(cwd, values.scene));
      if (info.isDirectory()) throw new UsageError(`--scene ${clip(values.scene)} is a folder, not a JSON file`);
      if (info.size > MAX_SCENE_BYTES) throw new UsageError(`--scene ${clip(values.scene)} is ${info.size} bytes, more than a scene file's ${MAX_SCENE_BYTES}`);
      text = fs.readFileSync(resolve(cwd, values.scene), 'utf8');
    } catch (error) {
      if (error instanceof UsageError) throw error;
      throw new UsageError(`--scene ${clip(values.scene)} ${fsReason(error)}`);
    }
    let scene: unknown;
    try {
      scene = JSON.parse(text);
    } catch (error) {
      throw new UsageError(`--scene ${clip(values.scene)} is not JSON: ${(error as Error).message.split('\n')[0]}`);
    }
    if (typeof scene !== 'object' || scene === null || Array.isArray(scene)) throw new UsageError(`--scene ${clip(values.scene)} is not a JSON object (a scene: preset, params, seed, look…)`);
    command.scene = scene as OfflineScene;
  }
  const scene = command.scene;
  if (values.preset) scene.preset = values.preset;
  const seed = number('seed', values.seed);
  if (seed !== undefined) scene.seed = seed;
  const fov = number('fov', values.fov);
  if (fov !== undefined) scene.fov = fov;
  for (const pair of values.param ?? []) {
    const at = pair.indexOf('=');
    if (at < 1) throw new UsageError(`--param ${clip(pair)} is not name=value`);
    const name = pair.slice(0, at);
    const text = pair.slice(at + 1);
    const params = typeof scene.params === 'object' && scene.params !== null && !Array.isArray(scene.params) ? scene.params : {};
    scene.params = { ...params, [name]: text !== '' && Number.isFinite(Number(text)) ? Number(text) : text };
  }
  if (values.size) {
    const match = /^(\d+)x(\d+)$/.exec(values.size);
    if (!match) throw new UsageError(`--size ${clip(values.size)} is not WIDTHxHEIGHT, e.g. 1280x720`);
    const [width, height] = [Number(match[1]), Number(match[2])];
    for (const side of [width, height]) {
      // a video's sides are even; frames alone (--format none) may be any size
      const even = values.format !== 'none';
      if (side < 16 || side > 4096 || (even && side % 2 !== 0)) throw new UsageError(`--size ${values.size}: each side must be ${even ? 'an even' : 'a whole'} number of pixels in [16, 4096]${even ? ' (odd sides with --format none)' : ''}`);
    }
    command.width = width;
    command.height = height;
  }
  const warmup = number('warmup', values.warmup);
  if (warmup !== undefined && !(warmup >= 0 && warmup <= 600)) throw new UsageError(`--warmup ${values.warmup} must be seconds in [0, 600]`);
  command.warmup = warmup;
  const maxGap = number('max-gap', values['max-gap']);
  if (maxGap !== undefined && !(maxGap > 0 && maxGap <= 600)) throw new UsageError(`--max-gap ${values['max-gap']} must be seconds in (0, 600]`);
  command.maxGap = maxGap;
  const frames = number('frames', values.frames);
  if (frames !== undefined && !(Number.isInteger(frames) && frames >= 1)) throw new UsageError(`--frames ${values.frames} must be a whole number of frames, at least 1`);
  command.frames = frames;
  const bitrate = number('bitrate', values.bitrate);
  if (bitrate !== undefined && !(bitrate >= 1000 && bitrate <= 1e9)) throw new UsageError(`--bitrate ${values.bitrate} must be bits per second in [1000, 1e9]`);
  command.bitrate = bitrate;
  if (values.format !== undefined) {
    if (values.format !== 'webm' && values.format !== 'mp4' && values.format !== 'none') throw new UsageError(`--format ${clip(values.format)} is not webm, mp4 or none`);
    command.format = values.format;
  }
  if (command.format === 'none' && !command.outputImages && !command.groundTruth) throw new UsageError('--format none writes no video: ask for --output-images or --ground-truth');
  const fps = number('fps', values.fps);
  if (fps !== undefined && !(fps > 0 && fps <= 1000)) throw new UsageError(`--fps ${values.fps} must be frames per second in (0, 1000]`);
  command.fps = fps;
  if (values.timestamps !== undefined) command.timestamps = readTimestamps(values.timestamps, cwd, fs);
  if (values['camera-model'] !== undefined || values['camera-param'] !== undefined || values.camera !== undefined) {
    const camera: Record<string, number | string> = { preset: values['camera-model'] ?? 'dashcam' };
    for (const pair of values['camera-param'] ?? []) {
      const at = pair.indexOf('=');
      const value = Number(pair.slice(at + 1));
      if (at < 1 || pair.slice(at + 1).trim() === '' || !Number.isFinite(value)) throw new UsageError(`--camera-param ${clip(pair)} is not name=number`);
      camera[pair.slice(0, at)] = value;
    }
    command.camera = camera;
  }
  if (values.camera !== undefined) {
    command.rig = values.camera.map((text) => {
      const parts = text.split(',').map((t) => (t.trim() === '' ? NaN : Number(t)));
      if (parts.length > 2 || !parts.every(Number.isFinite)) throw new UsageError(`--camera ${clip(text)} is not ACROSS[,UP]: metres across and a share of the glass's height up`);
      return { across: parts[0], up: parts[1] ?? 0 };
    });
    if (command.rig.length > 8) throw new UsageError(`--camera is given ${command.rig.length} times: a rig has at most 8 cameras`);
  }
  if (values.shard !== undefined) {
    const match = /^(\d+)\/(\d+)$/.exec(values.shard.trim());
    const [index, count] = match ? [Number(match[1]), Number(match[2])] : [NaN, NaN];
    if (!match || !(count >= 1 && index < count)) throw new UsageError(`--shard ${clip(values.shard)} is not i/n with 0 ≤ i < n (e.g. 0/4)`);
    command.shard = { index, count };
  }
  return command;
}

/** The frame times of --timestamps FILE: one number of seconds per line (or a JSON array), increasing. */
function readTimestamps(name: string, cwd: string, fs: Pick<typeof nodeFs, 'readFileSync' | 'statSync'>): number[] {
  let text: string;
  try {
    if (fs.statSync(resolve(cwd, name)).size > 64 << 20) throw new UsageError(`--timestamps ${clip(name)} is larger than 64 MB`);
    text = fs.readFileSync(resolve(cwd, name), 'utf8');
  } catch (error) {
    if (error instanceof UsageError) throw error;
    throw new UsageError(`--timestamps ${clip(name)} ${fsReason(error)}`);
  }
  let times: unknown[];
  try {
    times = text.trim().startsWith('[') ? (JSON.parse(text) as unknown[]) : text.split(/\r?\n/).map((l) => l.trim()).filter((l) => l !== '' && !l.startsWith('#')).map((l) => Number(l.split(/[\s,]+/)[0]));
  } catch (error) {
    throw new UsageError(`--timestamps ${clip(name)} is not JSON: ${(error as Error).message.split('\n')[0]}`);
  }
  if (!Array.isArray(times) || times.length === 0) throw new UsageError(`--timestamps ${clip(name)} holds no times`);
  for (let i = 0; i < times.length; i++) {
    const t = times[i];
    if (typeof t !== 'number' || !Number.isFinite(t)) throw new UsageError(`--timestamps ${clip(name)}: entry ${i + 1} is not a number of seconds`);
    if (i > 0 && !(t > (times[i - 1] as number))) throw new UsageError(`--timestamps ${clip(name)}: entry ${i + 1} (${t} s) does not come after the one before`);
  }
  return times as number[];
}

/** The image files a sequence folder is read from, by extension. */
export const IMAGE_FILE = /\.(?:png|jpe?g|webp|bmp|gif|avif)$/i;
/** The video files a folder of clips is read from. */
const VIDEO_FILE = /\.(?:mp4|m4v|mov|webm|mkv)$/i;

/** One clip of a run: a video (a path or URL) or a sequence of images, and the folder its output goes in. */
export interface Clip {
  /** The folder under --out (empty for a run of one clip). */
  name: string;
  kind: 'video' | 'images';
  /** The video's path or URL, or the images' paths in name order. */
  files: string[];
  /** How the command line named it. */
  label: string;
}

const byName = (a: string, b: string): number => a.localeCompare(b, 'en', { numeric: true });

/**
 * The clips of the run: each --input a video file or URL, a folder of images (one image sequence,
 * in name order, numbers by value: 2 before 10) or a folder of clips (its videos and image
 * folders, in name order). Throws a UsageError for an input that is none of these.
 */
export function resolveClips(command: Pick<RenderCommand, 'inputs'>, cwd = process.cwd(), fs: Pick<typeof nodeFs, 'statSync' | 'readdirSync' | 'openSync' | 'closeSync'> = nodeFs): Clip[] {
  const clips: Clip[] = [];
  const imagesOf = (folder: string): string[] =>
    (fs.readdirSync(folder) as string[]).filter((f) => IMAGE_FILE.test(f)).sort(byName).map((f) => join(folder, f));
  for (const input of command.inputs) {
    if (/^https?:\/\//i.test(input)) {
      clips.push({ name: '', kind: 'video', files: [input], label: input });
      continue;
    }
    const path = resolve(cwd, input);
    const label = `--input ${clip(input)}`;
    let info: nodeFs.Stats;
    try {
      info = fs.statSync(path);
    } catch (error) {
      throw new UsageError(`${label} ${fsReason(error)}`);
    }
    if (!info.isDirectory()) {
      checkInput({ input, inputPath: path, remote: false }, fs);
      clips.push({ name: '', kind: 'video', files: [path], label: input });
      continue;
    }
    let images: string[];
    try {
      images = imagesOf(path);
    } catch (error) {
      throw new UsageError(`${label} cannot be listed: it ${fsReason(error)}`);
    }
    if (images.length > 0) {
      clips.push({ name: '', kind: 'images', files: images, label: input });
      continue;
    }
    // a folder of clips
    const found = (fs.readdirSync(path) as string[]).sort(byName);
    for (const entry of found) {
      const full = join(path, entry);
      const stem = entry.replace(/\.[^.]*$/, '');
      if (VIDEO_FILE.test(entry) && fs.statSync(full).isFile()) clips.push({ name: stem, kind: 'video', files: [full], label: join(input, entry) });
      else if (fs.statSync(full).isDirectory()) {
        const inner = imagesOf(full);
        if (inner.length > 0) clips.push({ name: entry, kind: 'images', files: inner, label: join(input, entry) });
      }
    }
    if (clips.length === 0) throw new UsageError(`${label} is a folder with no images (.png, .jpg, .webp…) and no clips (videos or folders of images)`);
  }
  if (clips.length > 1) {
    // every clip its own folder, named after it (made unique)
    const seen = new Map<string, number>();
    for (const [k, c] of clips.entries()) {
      const base = (c.name || c.label.replace(/\/+$/, '').split('/').pop()!.replace(/\.[^.]*$/, '') || `clip${k}`).replace(/[^\w.-]+/g, '_').replace(/^[.]+/, '_').slice(0, 90);
      const n = seen.get(base) ?? 0;
      seen.set(base, n + 1);
      c.name = n === 0 ? base : `${base}_${n}`;
    }
  } else {
    clips[0].name = '';
  }
  return clips;
}

/** The input (a local path) is a regular file this process can read; throws a UsageError. */
export function checkInput(command: Pick<RenderCommand, 'input' | 'inputPath' | 'remote'>, fs: Pick<typeof nodeFs, 'statSync' | 'openSync' | 'closeSync'> = nodeFs): void {
  if (command.remote) return;
  const label = `--input ${clip(command.input)}`;
  let info: nodeFs.Stats;
  try {
    info = fs.statSync(command.inputPath);
  } catch (error) {
    throw new UsageError(`${label} ${fsReason(error)}`);
  }
  if (info.isDirectory()) throw new UsageError(`${label} is a folder, not a video file`);
  if (!info.isFile()) throw new UsageError(`${label} is not a regular file (a device, pipe or socket cannot be read in ranges)`);
  if (info.size === 0) throw new UsageError(`${label} is empty`);
  try {
    fs.closeSync(fs.openSync(command.inputPath, 'r'));
  } catch (error) {
    throw new UsageError(`${label} cannot be read: it ${fsReason(error)}`);
  }
}

/** The kernel's virtual file systems: no place for output (and Node's recursive mkdir spins on /proc). */
const VIRTUAL = ['/proc', '/sys'];

function inside(path: string, folder: string): boolean {
  return path === folder || path.startsWith(folder + '/');
}

export type OutputFs = Pick<typeof nodeFs, 'statSync' | 'mkdirSync' | 'writeFileSync' | 'unlinkSync' | 'realpathSync'>;

/**
 * Makes the output folder (and gt/ with ground truth) if missing and checks that a file can be
 * written there, before anything renders; throws a UsageError. The folder is made one level at a
 * time from its nearest existing parent (never a recursive mkdir, which spins on /proc), and a
 * folder under /proc or /sys, an existing file in its place, or a file system that refuses writes
 * is refused.
 */
export function prepareOutput(command: Pick<RenderCommand, 'out' | 'outDir' | 'groundTruth'>, fs: OutputFs = nodeFs): void {
  const label = `--out ${clip(command.out)}`;
  // the nearest part of the path that exists, with its links resolved
  const missing: string[] = [];
  let existing = command.outDir;
  for (;;) {
    try {
      fs.statSync(existing);
      break;
    } catch (error) {
      const code = (error as NodeJS.ErrnoException).code;
      if (code !== 'ENOENT') throw new UsageError(`${label} cannot be used: ${existing} ${fsReason(error)}`);
      const parent = dirname(existing);
      if (parent === existing) throw new UsageError(`${label} cannot be used: no part of its path exists`);
      missing.unshift(existing);
      existing = parent;
    }
  }
  let real: string;
  try {
    real = fs.realpathSync(existing);
  } catch (error) {
    throw new UsageError(`${label} cannot be used: ${existing} ${fsReason(error)}`);
  }
  const virtual = VIRTUAL.find((folder) => inside(real, folder) || inside(command.outDir, folder));
  if (virtual !== undefined) throw new UsageError(`${label} is inside ${virtual}, a kernel file system, not a place for files: choose a folder on a disk`);
  if (!fs.statSync(existing).isDirectory()) {
    throw new UsageError(missing.length === 0 ? `${label} is a file, not a folder` : `${label} cannot be made: ${existing} is a file, not a folder`);
  }
  const folders = [...missing];
  if (command.groundTruth) folders.push(join(command.outDir, 'gt'));
  for (const folder of folders) {
    try {
      fs.mkdirSync(folder);
    } catch (error) {
      const code = (error as NodeJS.ErrnoException).code;
      if (code === 'EEXIST' && safeIsDirectory(fs, folder)) continue;
      if (code === 'EEXIST') throw new UsageError(`${label} cannot be used: ${folder} is a file, not a folder`);
      throw new UsageError(`${label} cannot be made: ${folder} ${fsReason(error)}`);
    }
  }
  // a file the render would write, tried now rather than after the last frame
  const probe = join(command.outDir, `.render-write-check-${process.pid}`);
  try {
    fs.writeFileSync(probe, 'windshield-rain render: checking that this folder takes files\n', { flag: 'w' });
  } catch (error) {
    throw new UsageError(`${label} is not writable: it ${fsReason(error)}`);
  }
  try {
    fs.unlinkSync(probe);
  } catch {
    // a probe left behind is harmless
  }
}

function safeIsDirectory(fs: OutputFs, path: string): boolean {
  try {
    return fs.statSync(path).isDirectory();
  } catch {
    return false;
  }
}
