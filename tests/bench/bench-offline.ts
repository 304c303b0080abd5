// Offline throughput (issue 26, item 5): `npm run render` on a folder of 1280×720 PNG frames, once
// to a video only and once with ground truth (and the frames as PNGs), printing frames per second
// and where each frame's time goes (decode, simulation, passes, read-back, ground truth, encode,
// files). With --profile the first frame's passes are timed one by one as well.
//   npm run bench:offline [-- --frames 20 --size 1280x720 --preset highway-heavy-rain --profile]
import { execFile } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { cpus, tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { promisify } from 'node:util';
import { writePng } from '../helpers/pngFile';

const argv = process.argv.slice(2);
const option = (name: string, fallback: string): string => {
  const i = argv.indexOf(`--${name}`);
  return i >= 0 && argv[i + 1] && !argv[i + 1].startsWith('--') ? argv[i + 1] : fallback;
};
const frames = Number(option('frames', '20'));
const [W, H] = option('size', '1280x720').split('x').map(Number);
const preset = option('preset', 'highway-heavy-rain');
const profile = argv.includes('--profile');
const root = resolve(import.meta.dirname, '../..');
const work = mkdtempSync(join(tmpdir(), 'windshield-bench-offline-'));
const input = join(work, 'in');
mkdirSync(input);

// a moving road-like picture: a sky-to-asphalt ramp, lane marks that come closer every frame
for (let i = 0; i < frames; i++) {
  const rgba = new Uint8Array(W * H * 4);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const k = 4 * (y * W + x);
      const road = y > H / 2;
      const mark = road && Math.abs(x - W / 2) < 4 + (y - H / 2) / 20 && Math.floor((y * 8) / H + i / 3) % 2 === 0;
      const level = mark ? 230 : road ? 70 + (40 * (H - y)) / H : 150 + (80 * (H / 2 - y)) / H;
      rgba[k] = level;
      rgba[k + 1] = level + (road ? 0 : 8);
      rgba[k + 2] = level + (road ? 4 : 25);
      rgba[k + 3] = 255;
    }
  }
  writeFileSync(join(input, `${String(i).padStart(4, '0')}.png`), writePng(W, H, rgba));
}

const run = promisify(execFile);
const cases: [string, string[]][] = [
  ['video only', ['--format', 'webm']],
  ['ground truth + PNG frames + video', ['--format', 'webm', '--ground-truth', '--output-images']],
];
console.log(`${frames} frames of ${W}×${H} PNG, preset ${preset}, ${cpus().length} cores, Chromium software WebGL2 unless CHROMIUM_PATH says otherwise`);
try {
  for (const [name, flags] of cases) {
    const out = join(work, `out-${name.replace(/\W+/g, '-')}`);
    const { stdout } = await run('npx', ['tsx', 'scripts/render.ts', '--input', input, '--fps', '10', '--out', out, '--preset', preset, '--seed', '3', '--warmup', '2', ...flags, ...(profile ? ['--profile'] : [])], { cwd: root, timeout: 1_800_000, maxBuffer: 1 << 26 });
    const summary = /rendered (\d+) frames .* \(([\d.]+) fps\)/.exec(stdout);
    const split = /ms per frame: (.*)/.exec(stdout);
    const passes = /passes, ms: (.*)/.exec(stdout);
    console.log(JSON.stringify({ case: name, frames: Number(summary?.[1]), fps: Number(summary?.[2]), msPerFrame: Object.fromEntries((split?.[1] ?? '').split(', ').map((p) => { const at = p.lastIndexOf(' '); return [p.slice(0, at), Number(p.slice(at + 1))]; })), ...(passes ? { firstFramePasses: passes[1] } : {}) }));
  }
} finally {
  rmSync(work, { recursive: true, force: true });
}
