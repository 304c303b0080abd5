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
  /** As given (a path or an http(s) URL). */
  input: string;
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
  format?: 'webm' | 'mp4';
  bitrate?: number;
  groundTruth: boolean;
}

const OPTIONS = {
  input: { type: 'string' },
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
  const command: RenderCommand = { help: values.help === true, input: '', remote: false, inputPath: '', out: values.out ?? 'out', outDir: '', scene: {}, groundTruth: values['ground-truth'] === true };
  if (command.help) return command;
  if (!values.input) throw new UsageError('--input FILE or URL is required (see --help)');
  command.input = values.input;
  command.remote = /^https?:\/\//i.test(values.input);
  command.inputPath = command.remote ? '' : resolve(cwd, values.input);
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
      if (side < 16 || side > 4096 || side % 2 !== 0) throw new UsageError(`--size ${values.size}: each side must be an even number of pixels in [16, 4096]`);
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
    if (values.format !== 'webm' && values.format !== 'mp4') throw new UsageError(`--format ${clip(values.format)} is not webm or mp4`);
    command.format = values.format;
  }
  return command;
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
