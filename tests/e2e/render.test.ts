// The batch command end to end: `npm run render` on the road fixture writes the rained video with
// the input's frame times, and ground truth files for every frame in the documented formats.
import { execFile } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { promisify } from 'node:util';
import { afterAll, describe, expect, it } from 'vitest';
import { ALL_FORMATS, BufferSource, EncodedPacketSink, Input } from 'mediabunny';

const root = resolve(import.meta.dirname, '../..');
const run = promisify(execFile);
const out = mkdtempSync(join(tmpdir(), 'windshield-render-'));

/** Timestamps (s) of every packet of a file's video track. */
async function frameTimes(bytes: Uint8Array): Promise<{ times: number[]; width: number; height: number }> {
  const input = new Input({ source: new BufferSource(bytes), formats: ALL_FORMATS });
  const track = (await input.getPrimaryVideoTrack())!;
  const times: number[] = [];
  for await (const packet of new EncodedPacketSink(track).packets()) times.push(packet.timestamp);
  times.sort((a, b) => a - b);
  return { times, width: track.displayWidth, height: track.displayHeight };
}

function pngSize(bytes: Uint8Array): { width: number; height: number; bits: number; colour: number } {
  expect([...bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const view = new DataView(bytes.buffer, bytes.byteOffset);
  return { width: view.getUint32(16), height: view.getUint32(20), bits: bytes[24], colour: bytes[25] };
}

describe('npm run render', () => {
  afterAll(() => rmSync(out, { recursive: true, force: true }));

  it('renders the first frames of a clip with ground truth', async () => {
    const input = resolve(root, 'tests/fixtures/road.webm');
    const { stdout } = await run(
      'npx',
      ['tsx', 'scripts/render.ts', '--input', input, '--out', out, '--preset', 'highway-heavy-rain', '--seed', '7', '--size', '192x108', '--frames', '4', '--warmup', '0.5', '--ground-truth'],
      { cwd: root, timeout: 280_000 },
    ).catch((error: Error & { stderr?: string }) => {
      throw new Error(`${error.message}\n${error.stderr ?? ''}`);
    });
    expect(stdout).toMatch(/rendered 4 frames at 192x108/);
    expect(stdout).toMatch(/frame 4\/4/); // progress on the terminal

    const source = await frameTimes(new Uint8Array(readFileSync(input)));
    const rained = await frameTimes(new Uint8Array(readFileSync(join(out, 'rained.webm'))));
    expect(rained.width).toBe(192);
    expect(rained.height).toBe(108);
    expect(rained.times.length).toBe(4);
    for (let i = 0; i < 4; i++) expect(rained.times[i]).toBeCloseTo(source.times[i], 3);

    const lines = readFileSync(join(out, 'drops.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l) as { frame: number; time: number; drops: { x: number; y: number; radiusMm: number }[] });
    expect(lines.map((l) => l.frame)).toEqual([0, 1, 2, 3]);
    for (const line of lines) {
      expect(line.drops.length).toBeGreaterThan(0);
      for (const d of line.drops) {
        expect(d.x).toBeGreaterThanOrEqual(0);
        expect(d.x).toBeLessThan(192);
        expect(d.radiusMm).toBeGreaterThan(0);
      }
    }
    const scene = JSON.parse(readFileSync(join(out, 'scene.json'), 'utf8')) as { preset: string; params: { seed: number; rainRate: number }; frames: number };
    expect(scene.preset).toBe('highway-heavy-rain');
    expect(scene.params.seed).toBe(7);
    expect(scene.params.rainRate).toBe(35);
    expect(scene.frames).toBe(4);
    for (let i = 0; i < 4; i++) {
      const stem = join(out, 'gt', String(i).padStart(6, '0'));
      for (const [suffix, bits, colour] of [['rained', 8, 2], ['clean', 8, 2], ['mask', 8, 0], ['thickness', 16, 0], ['normal', 8, 2], ['density', 8, 0]] as const) {
        const file = `${stem}-${suffix}.png`;
        expect(existsSync(file), file).toBe(true);
        expect(pngSize(new Uint8Array(readFileSync(file)))).toEqual({ width: 192, height: 108, bits, colour });
      }
    }
  }, 300_000);

  it('refuses bad flags with a message', async () => {
    const result = await run('npx', ['tsx', 'scripts/render.ts', '--input', 'tests/fixtures/road.webm', '--size', '12by7'], { cwd: root }).catch((e: { code: number; stderr: string }) => e);
    expect((result as { code: number }).code).toBe(2);
    expect((result as { stderr: string }).stderr).toContain('--size 12by7 is not WIDTHxHEIGHT');
  });
});
