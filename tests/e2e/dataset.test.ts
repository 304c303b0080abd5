// A dataset from a folder of frames (issue 26): `npm run render` on 20 generated PNG frames writes
// 20 PNG frames and their ground truth, each file decoded here: sizes and bit depths, instance
// ids that are drops.jsonl's, the mask ≥ 128 exactly where an instance is, COCO masks that are the
// instance image's; two shards give the same files, byte for byte, as one run; the manifest's
// checksums are the files'.
import { execFile } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { promisify } from 'node:util';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePng, writePng } from '../helpers/pngFile';

const root = resolve(import.meta.dirname, '../..');
const run = promisify(execFile);
const work = mkdtempSync(join(tmpdir(), 'windshield-dataset-'));
const frames = join(work, 'frames');
const W = 320;
const H = 180;
const N = 20;

/** Frame i: vertical bars that move 3 px a frame over a vertical ramp. */
function frame(i: number): Uint8Array {
  const rgba = new Uint8Array(W * H * 4);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const k = 4 * (y * W + x);
      const bar = Math.floor((x + 3 * i) / 16) % 2;
      rgba.set([60 + 120 * bar, 90 + Math.round((100 * y) / H), 140, 255], k);
    }
  }
  return rgba;
}

async function render(out: string, ...extra: string[]): Promise<string> {
  const args = ['tsx', 'scripts/render.ts', '--input', frames, '--fps', '10', '--out', out, '--preset', 'highway-heavy-rain', '--seed', '5', '--warmup', '2', '--camera-model', 'adas', '--ground-truth', '--output-images', '--format', 'none', ...extra];
  const { stdout } = await run('npx', args, { cwd: root, timeout: 280_000 }).catch((error: Error & { stderr?: string }) => {
    throw new Error(`${error.message}\n${error.stderr ?? ''}`);
  });
  return stdout;
}

const read = (path: string) => decodePng(new Uint8Array(readFileSync(path)));
const stem = (i: number) => String(i).padStart(6, '0');

interface DropLine {
  frame: number;
  drops: { id: number; instance: number; x: number; y: number }[];
}

describe('npm run render on a folder of frames', () => {
  const whole = join(work, 'whole');
  const sharded = join(work, 'sharded');
  beforeAll(() => {
    mkdirSync(frames);
    // names whose text order is not their number order: frame 10 must come after frame 9
    for (let i = 0; i < N; i++) writeFileSync(join(frames, `kitti_${i}.png`), writePng(W, H, frame(i)));
  });
  afterAll(() => rmSync(work, { recursive: true, force: true }));

  it('writes every frame and its ground truth, instances matching drops.jsonl and the mask', async () => {
    const stdout = await render(whole);
    expect(stdout).toMatch(/rendered 20 frames at 320x180/);
    const lines = readFileSync(join(whole, 'drops.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l) as DropLine);
    expect(lines.map((l) => l.frame)).toEqual(Array.from({ length: N }, (_, i) => i));
    const coco = JSON.parse(readFileSync(join(whole, 'coco.json'), 'utf8')) as {
      images: { id: number; file_name: string; width: number; height: number }[];
      annotations: { id: number; image_id: number; segmentation: { size: [number, number]; counts: number[] }; area: number; bbox: number[]; track_id: number; instance: number }[];
      categories: { id: number; name: string }[];
    };
    expect(coco.images.map((i) => i.file_name)).toEqual(Array.from({ length: N }, (_, i) => `frames/${stem(i)}.png`));
    expect(coco.categories).toEqual([{ id: 1, name: 'raindrop', supercategory: 'water' }]);
    let instancePixels = 0;
    let instances = 0;
    for (let i = 0; i < N; i++) {
      const picture = read(join(whole, 'frames', `${stem(i)}.png`));
      expect([picture.width, picture.height, picture.bits, picture.channels]).toEqual([W, H, 8, 3]);
      const shapes: Record<string, [number, number]> = { clean: [8, 3], mask: [8, 1], thickness: [16, 1], normal: [8, 3], density: [8, 1], instance: [16, 1] };
      const gt: Record<string, ReturnType<typeof decodePng>> = {};
      for (const [name, [bits, channels]] of Object.entries(shapes)) {
        gt[name] = read(join(whole, 'gt', `${stem(i)}-${name}.png`));
        expect([gt[name].width, gt[name].height, gt[name].bits, gt[name].channels], name).toEqual([W, H, bits, channels]);
      }
      // the rained frame is written once, in frames/
      expect(readdirSync(join(whole, 'gt')).some((f) => f.endsWith('-rained.png'))).toBe(false);
      const records = new Map(lines[i].drops.map((d) => [d.instance, d]));
      const mask = gt.mask.samples;
      const instance = gt.instance.samples;
      const seen = new Set<number>();
      let disagree = 0;
      for (let p = 0; p < W * H; p++) {
        // the mask and the instances agree pixel for pixel
        if (mask[p] >= 128 !== (instance[p] !== 0)) disagree++;
        if (instance[p] !== 0) {
          seen.add(instance[p]);
          instancePixels++;
        }
      }
      expect(disagree, `frame ${i}: pixels where mask ≥ 128 and instance ≠ 0 disagree`).toBe(0);
      // every instance is a drop of drops.jsonl
      for (const value of seen) expect(records.has(value), `frame ${i}: instance ${value} in drops.jsonl`).toBe(true);
      instances += seen.size;
      // COCO: one annotation per instance, its RLE (column-major, zeros first) the instance's pixels
      const annotations = coco.annotations.filter((a) => a.image_id === i);
      expect(annotations.map((a) => a.instance).sort((a, b) => a - b)).toEqual([...seen].sort((a, b) => a - b));
      for (const a of annotations) {
        expect(a.segmentation.size).toEqual([H, W]);
        expect(a.segmentation.counts.reduce((s, c) => s + c, 0)).toBe(W * H);
        expect(a.track_id).toBe(records.get(a.instance)!.id);
        let at = 0;
        let area = 0;
        let wrong = 0;
        for (const [k, run] of a.segmentation.counts.entries()) {
          for (let j = at; j < at + run; j++) {
            const p = (j % H) * W + Math.floor(j / H);
            if ((instance[p] === a.instance) !== (k % 2 === 1)) wrong++;
          }
          if (k % 2 === 1) area += run;
          at += run;
        }
        expect(wrong, `frame ${i}: annotation ${a.id}'s RLE against the instance image`).toBe(0);
        expect(a.area).toBe(area);
      }
    }
    console.log(`${instances} instances over ${N} frames, ${instancePixels} pixels`);
    expect(instances).toBeGreaterThan(N);
    const scene = JSON.parse(readFileSync(join(whole, 'scene.json'), 'utf8')) as { images: string[]; timestamps: number[]; camera: { focalLength: number } };
    expect(scene.images.slice(8, 12)).toEqual(['kitti_8.png', 'kitti_9.png', 'kitti_10.png', 'kitti_11.png']);
    expect(scene.timestamps[10]).toBeCloseTo(1, 9);
    expect(scene.camera.focalLength).toBe(6);
    // the manifest's checksums are the files'
    const manifest = JSON.parse(readFileSync(join(whole, 'manifest.json'), 'utf8')) as { outputs: { path: string; sha256: string; bytes: number }[]; clips: { seed: number; inputs: { sha256: string }[] }[] };
    expect(manifest.outputs.length).toBe(N * 7 + 3);
    for (const file of manifest.outputs) expect(createHash('sha256').update(readFileSync(join(whole, file.path))).digest('hex'), file.path).toBe(file.sha256);
    expect(manifest.clips[0].inputs).toHaveLength(N);
    expect(manifest.clips[0].seed).toBe(5);
  }, 300_000);

  it('--shard 0/2 and 1/2 give the same frames and ground truth as one run, byte for byte', async () => {
    expect(await render(sharded, '--shard', '0/2')).toMatch(/rendered 10 frames at/);
    expect(await render(sharded, '--shard', '1/2')).toMatch(/rendered 10 frames from frame 10 at/);
    for (const folder of ['frames', 'gt']) {
      const names = readdirSync(join(whole, folder)).sort();
      expect(readdirSync(join(sharded, folder)).sort()).toEqual(names);
      for (const name of names) expect(readFileSync(join(sharded, folder, name)).equals(readFileSync(join(whole, folder, name))), `${folder}/${name}`).toBe(true);
    }
    const joined = ['0of2', '1of2'].map((s) => readFileSync(join(sharded, `drops-shard${s}.jsonl`), 'utf8')).join('');
    expect(joined).toBe(readFileSync(join(whole, 'drops.jsonl'), 'utf8'));
  }, 300_000);
});
