// The render command refuses what it cannot do before it starts (issue 27, item 10): an input
// that is a folder, an output that is a file, on a read-only file system or inside /proc, a
// negative frame count; each is one line and a non-zero exit, never a stack or a spin. The checks
// (scripts/render/args.ts) in Node, then the command itself on the cases that stop before it starts.
import { execFile } from 'node:child_process';
import * as fs from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { UsageError, checkInput, parseRenderArgs, prepareOutput, resolveClips, type OutputFs } from '../../scripts/render/args';

const root = resolve(import.meta.dirname, '../..');
const folder = fs.mkdtempSync(join(tmpdir(), 'windshield-render-args-'));
const video = join(folder, 'clip.webm');
fs.writeFileSync(video, Buffer.from('not really a video, but a file'));

afterAll(() => fs.rmSync(folder, { recursive: true, force: true }));

/** The UsageError message `run` throws (it must throw one). */
function refusal(run: () => unknown): string {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(UsageError);
    const message = (error as Error).message;
    expect(message.split('\n')).toHaveLength(1);
    return message;
  }
  throw new Error('no refusal');
}

describe('the flags', () => {
  it('reads a full command', () => {
    const command = parseRenderArgs(['--input', 'clip.webm', '--out', 'o', '--preset', 'night', '--seed', '7', '--size', '640x360', '--frames', '12', '--warmup', '0.5', '--max-gap', '3', '--param', 'rainRate=20', '--ground-truth'], folder);
    expect(command).toMatchObject({ input: 'clip.webm', inputPath: video, outDir: join(folder, 'o'), width: 640, height: 360, frames: 12, warmup: 0.5, maxGap: 3, groundTruth: true, remote: false });
    expect(command.scene).toEqual({ preset: 'night', seed: 7, params: { rainRate: 20 } });
    expect(parseRenderArgs(['--input', 'https://example.com/a.mp4']).remote).toBe(true);
  });

  it('--frames -1 is a message about the frame count, not a parseArgs stack', () => {
    expect(refusal(() => parseRenderArgs(['--input', video, '--frames', '-1']))).toBe('--frames -1 must be a whole number of frames, at least 1');
    expect(refusal(() => parseRenderArgs(['--input', video, '--frames=-1']))).toBe('--frames -1 must be a whole number of frames, at least 1');
    expect(refusal(() => parseRenderArgs(['--input', video, '--frames', '2.5']))).toMatch(/^--frames 2\.5 must be a whole number/);
    expect(refusal(() => parseRenderArgs(['--input', video, '--frames', 'many']))).toBe('--frames many is not a number');
  });

  it('flags it does not know, or values missing, are one line', () => {
    expect(refusal(() => parseRenderArgs(['--input', video, '--fast']))).toMatch(/Unknown option '--fast'.*\(see --help\)$/);
    expect(refusal(() => parseRenderArgs(['--input']))).toMatch(/--input/);
    expect(refusal(() => parseRenderArgs(['--input', video, 'stray']))).toMatch(/stray/);
    expect(refusal(() => parseRenderArgs(['--out', 'o']))).toBe('--input FILE or URL is required (see --help)');
    expect(refusal(() => parseRenderArgs(['--input', video, '--warmup', '-2']))).toMatch(/^--warmup -2 must be seconds in \[0, 600\]/);
    expect(refusal(() => parseRenderArgs(['--input', video, '--max-gap', '0']))).toMatch(/^--max-gap 0 must be seconds/);
    expect(refusal(() => parseRenderArgs(['--input', video, '--size', '15x9']))).toMatch(/even number of pixels/);
    expect(parseRenderArgs(['--input', video, '--size', '1242x375', '--format', 'none', '--output-images'])).toMatchObject({ width: 1242, height: 375 });
    expect(refusal(() => parseRenderArgs(['--input', video, '--bitrate', '-5']))).toMatch(/^--bitrate -5/);
    expect(refusal(() => parseRenderArgs(['--input', video, '--format', 'gif']))).toBe('--format gif is not webm, mp4 or none');
    expect(refusal(() => parseRenderArgs(['--input', video, '--format', 'none']))).toMatch(/--output-images or --ground-truth/);
    expect(refusal(() => parseRenderArgs(['--input', video, '--shard', '2/2']))).toMatch(/^--shard 2\/2 is not i\/n with 0 ≤ i < n/);
    expect(refusal(() => parseRenderArgs(['--input', video, '--camera', '0.1,x']))).toMatch(/^--camera 0\.1,x is not ACROSS\[,UP\]/);
    expect(refusal(() => parseRenderArgs(['--input', video, '--camera-param', 'k1']))).toBe('--camera-param k1 is not name=number');
    expect(refusal(() => parseRenderArgs(['--input', video, '--fps', '0']))).toMatch(/^--fps 0 must be frames per second/);
  });

  it('a --scene that is a folder, not JSON or not an object is one line', () => {
    fs.writeFileSync(join(folder, 'five.json'), '5');
    fs.writeFileSync(join(folder, 'broken.json'), '{"preset":');
    expect(refusal(() => parseRenderArgs(['--input', video, '--scene', folder]))).toMatch(/is a folder, not a JSON file$/);
    expect(refusal(() => parseRenderArgs(['--input', video, '--scene', join(folder, 'five.json'), '--preset', 'night']))).toMatch(/is not a JSON object/);
    expect(refusal(() => parseRenderArgs(['--input', video, '--scene', join(folder, 'broken.json')]))).toMatch(/is not JSON: /);
    expect(refusal(() => parseRenderArgs(['--input', video, '--scene', join(folder, 'missing.json')]))).toMatch(/missing\.json does not exist$/);
  });
});

describe('the input', () => {
  it('a folder is refused in words (not EISDIR out of a read)', () => {
    expect(refusal(() => checkInput(parseRenderArgs(['--input', folder])))).toBe(`--input ${folder} is a folder, not a video file`);
  });

  it('reads a folder of images in name order (numbers by value), a folder of clips, and refuses an empty one', () => {
    const frames = join(folder, 'seq');
    fs.mkdirSync(frames);
    for (const name of ['f10.png', 'f2.png', 'f1.jpg', 'notes.txt']) fs.writeFileSync(join(frames, name), 'x');
    const [clip] = resolveClips(parseRenderArgs(['--input', frames], folder), folder);
    expect(clip.kind).toBe('images');
    expect(clip.files.map((f) => f.slice(frames.length + 1))).toEqual(['f1.jpg', 'f2.png', 'f10.png']);
    const clips = join(folder, 'clips');
    fs.mkdirSync(clips);
    fs.mkdirSync(join(clips, 'b-seq'));
    fs.writeFileSync(join(clips, 'b-seq', '0.png'), 'x');
    fs.writeFileSync(join(clips, 'a.webm'), 'x');
    fs.mkdirSync(join(clips, 'empty'));
    const found = resolveClips(parseRenderArgs(['--input', clips], folder), folder);
    expect(found.map((c) => [c.name, c.kind])).toEqual([['a', 'video'], ['b-seq', 'images']]);
    expect(refusal(() => resolveClips(parseRenderArgs(['--input', join(clips, 'empty')], folder), folder))).toMatch(/is a folder with no images .* and no clips/);
  });

  it('reads the camera, the rig, the shard and the timestamps', () => {
    fs.writeFileSync(join(folder, 'times.txt'), '# s\n0\n0.1 extra\n0.25\n');
    const command = parseRenderArgs(['--input', video, '--camera-model', 'adas', '--camera-param', 'fNumber=2.8', '--camera', '-0.06', '--camera', '0.06,0.01', '--shard', '1/4', '--timestamps', 'times.txt', '--output-images'], folder);
    expect(command.camera).toEqual({ preset: 'adas', fNumber: 2.8 });
    expect(command.rig).toEqual([{ across: -0.06, up: 0 }, { across: 0.06, up: 0.01 }]);
    expect(command.shard).toEqual({ index: 1, count: 4 });
    expect(command.timestamps).toEqual([0, 0.1, 0.25]);
    fs.writeFileSync(join(folder, 'back.txt'), '0\n0.2\n0.1\n');
    expect(refusal(() => parseRenderArgs(['--input', video, '--timestamps', 'back.txt'], folder))).toMatch(/entry 3 \(0\.1 s\) does not come after/);
  });

  it('a missing or empty file is refused; a file is taken', () => {
    expect(refusal(() => checkInput(parseRenderArgs(['--input', join(folder, 'nothing.mp4')])))).toMatch(/nothing\.mp4 does not exist$/);
    fs.writeFileSync(join(folder, 'empty.mp4'), '');
    expect(refusal(() => checkInput(parseRenderArgs(['--input', join(folder, 'empty.mp4')])))).toMatch(/is empty$/);
    expect(() => checkInput(parseRenderArgs(['--input', video]))).not.toThrow();
  });
});

describe('the output folder', () => {
  const command = (out: string, groundTruth = false) => ({ out, outDir: resolve(folder, out), groundTruth });

  it('is made, gt/ with it, and left holding nothing but them', () => {
    prepareOutput(command('made/deeper', true));
    expect(fs.statSync(join(folder, 'made', 'deeper', 'gt')).isDirectory()).toBe(true);
    expect(fs.readdirSync(join(folder, 'made', 'deeper'))).toEqual(['gt']);
    prepareOutput(command('made/deeper', true)); // again: it exists, fine
  });

  it('an existing file is refused in words (not a raw EEXIST)', () => {
    expect(refusal(() => prepareOutput(command(video)))).toBe(`--out ${video} is a file, not a folder`);
    expect(refusal(() => prepareOutput(command(join(video, 'below'))))).toMatch(/ (is a file, not a folder|has a file where a folder should be on its path)$/);
    // a file where gt/ must go, with ground truth
    fs.mkdirSync(join(folder, 'gtfile'));
    fs.writeFileSync(join(folder, 'gtfile', 'gt'), 'x');
    expect(refusal(() => prepareOutput(command('gtfile', true)))).toMatch(/gt is a file, not a folder$/);
  });

  it('a file system that refuses writes is refused before anything renders', () => {
    // the read-only mount, as the probe write meets it (root in a container can write anywhere else)
    const readOnly: OutputFs = {
      ...fs,
      mkdirSync: ((path: fs.PathLike) => {
        throw Object.assign(new Error(`EROFS: read-only file system, mkdir '${String(path)}'`), { code: 'EROFS' });
      }) as OutputFs['mkdirSync'],
      writeFileSync: ((path: fs.PathOrFileDescriptor) => {
        throw Object.assign(new Error(`EROFS: read-only file system, open '${String(path)}'`), { code: 'EROFS' });
      }) as OutputFs['writeFileSync'],
    };
    fs.mkdirSync(join(folder, 'mounted'));
    expect(refusal(() => prepareOutput(command('mounted'), readOnly))).toBe('--out mounted is not writable: it is on a read-only file system');
    expect(refusal(() => prepareOutput(command('mounted/new'), readOnly))).toMatch(/^--out mounted\/new cannot be made: .*new is on a read-only file system$/);
  });

  it('a folder inside /proc or /sys is refused, even through a link', () => {
    expect(refusal(() => prepareOutput(command('/proc/self/windshield-out/frames')))).toMatch(/is inside \/proc, a kernel file system/);
    expect(refusal(() => prepareOutput(command('/sys/kernel/windshield')))).toMatch(/is inside \/sys/);
    fs.symlinkSync('/proc/self', join(folder, 'link'));
    expect(refusal(() => prepareOutput(command('link/out')))).toMatch(/is inside \/proc/);
  });
});

describe('the command', () => {
  /** Runs the command; what it printed and how it ended (killed after a while: the old /proc case spun for ever). */
  function render(args: string[]): Promise<{ code: number | null; signal: string | null; stderr: string; stdout: string }> {
    return new Promise((done) => {
      execFile(process.execPath, ['--import', 'tsx', 'scripts/render.ts', ...args], { cwd: root, timeout: 45_000, killSignal: 'SIGKILL' }, (error, stdout, stderr) => {
        const e = error as (Error & { code?: number | string; signal?: string }) | null;
        done({ code: e ? (typeof e.code === 'number' ? e.code : null) : 0, signal: e?.signal ?? null, stderr, stdout });
      });
    });
  }

  const cases: [string, string[], RegExp][] = [
    ['an input folder with nothing to render', ['--input', fs.mkdtempSync(join(folder, 'nothing-'))], /^render: --input .* is a folder with no images .* and no clips/],
    ['an output file', ['--input', video, '--out', video], /^render: --out .* is a file, not a folder$/],
    ['a negative frame count', ['--input', video, '--frames', '-1'], /^render: --frames -1 must be a whole number of frames, at least 1$/],
    ['an output inside /proc', ['--input', video, '--out', '/proc/self/windshield-out/x'], /^render: --out \/proc\/self\/windshield-out\/x is inside \/proc/],
  ];
  it.each(cases)('%s: one line and status 2', async (_, args, message) => {
    const result = await render(args);
    expect(result.signal).toBeNull();
    expect(result.code).toBe(2);
    const lines = result.stderr.trim().split('\n');
    expect(lines, result.stderr).toHaveLength(1);
    expect(lines[0]).toMatch(message);
  }, 60_000);
});
