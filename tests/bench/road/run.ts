// Road-scene cost breakdown in headless Chromium (SwiftShader unless CHROMIUM_ARGS says otherwise):
//   npx tsx tests/bench/road/run.ts [--variants full,empty,no-sky,...] [--rounds 4] [--frames 4]
//                                   [--size 1024x512] [--screenshot FILE (the last variant's picture)]
//                                   [--cpu (time by Chromium's process CPU time, robust to load)]
//                                   [--raw (raw WebGL costs: MSAA resolve, mipmaps, sRGB writes)]
//                                   [--compare A,B --positions N --step M (largest picture difference)]
// Prints one JSON line per variant: median and min ms per frame (to GPU completion), draw calls,
// triangles, and ms saved against `full` when it is listed. See road.ts for the edits.
import { readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { build, preview } from 'vite';
import { chromium } from 'playwright-core';

const argv = process.argv.slice(2);
const option = (name: string, fallback: string): string => {
  const i = argv.indexOf(`--${name}`);
  return i >= 0 && argv[i + 1] ? argv[i + 1] : fallback;
};
const configFile = resolve(import.meta.dirname, 'vite.config.ts');
const size = option('size', '1024x512');
const screenshot = option('screenshot', '');
const [width, height] = size.split('x').map(Number);
const query = new URLSearchParams({
  variants: option('variants', 'full,empty'),
  rounds: option('rounds', '4'),
  frames: option('frames', '4'),
  size,
  ...(screenshot ? { show: '1' } : {}),
  ...(argv.includes('--raw') ? { raw: '1' } : {}),
  ...(argv.includes('--cpu') ? { driven: '1' } : {}),
  ...(option('compare', '') ? { compare: option('compare', ''), positions: option('positions', '20'), step: option('step', '3.1') } : {}),
});

await build({ configFile, logLevel: 'warn' });
const server = await preview({ configFile, preview: { port: 4189, strictPort: false }, logLevel: 'warn' });
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: (process.env.CHROMIUM_ARGS ?? '--no-sandbox --disable-background-networking --use-angle=swiftshader --enable-unsafe-swiftshader').split(' '),
});
type RoadWindow = { roadResult?: unknown; roadError?: string; roadDriven?: { names: string[]; batch(index: number, frames: number): number } };

/** Chromium's processes started by this script: pid by --type (gpu-process, renderer). */
function chromiumProcesses(): Map<string, number[]> {
  const parent = new Map<number, number>();
  const command = new Map<number, string>();
  for (const entry of readdirSync('/proc')) {
    if (!/^\d+$/.test(entry)) continue;
    try {
      const stat = readFileSync(`/proc/${entry}/stat`, 'utf8');
      parent.set(Number(entry), Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]));
      command.set(Number(entry), readFileSync(`/proc/${entry}/cmdline`, 'utf8'));
    } catch {
      // gone
    }
  }
  const mine = (pid: number): boolean => {
    for (let p = pid; p > 1; p = parent.get(p) ?? 0) if (p === process.pid) return true;
    return false;
  };
  const byType = new Map<string, number[]>();
  for (const [pid, cmd] of command) {
    const type = /--type=([a-z-]+)/.exec(cmd)?.[1];
    if (type && mine(pid)) byType.set(type, [...(byType.get(type) ?? []), pid]);
  }
  return byType;
}

/** User + system CPU time of `pids` (all threads), ms. */
function cpuMs(pids: number[]): number {
  let ticks = 0;
  for (const pid of pids) {
    const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
    const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
    ticks += Number(fields[11]) + Number(fields[12]); // utime, stime
  }
  return ticks * 10; // USER_HZ 100
}

/**
 * --cpu: each variant's frames timed by the CPU time of Chromium's GPU process (SwiftShader's
 * threads) and renderer process (three.js), so that other load on the machine does not count.
 */
async function cpuTimed(page: import('playwright-core').Page): Promise<void> {
  const processes = chromiumProcesses();
  const gpu = processes.get('gpu-process') ?? [];
  const renderers = processes.get('renderer') ?? [];
  if (gpu.length === 0) throw new Error('no GPU process found');
  const names = await page.evaluate(() => (window as unknown as RoadWindow).roadDriven!.names);
  const frames = Number(option('frames', '4'));
  const rounds = Number(option('rounds', '4'));
  const totals = names.map(() => ({ gpu: [] as number[], renderer: 0, wall: [] as number[], frames: 0 }));
  for (let round = 0; round < rounds; round++) {
    for (let index = 0; index < names.length; index++) {
      const g0 = cpuMs(gpu);
      const r0 = cpuMs(renderers);
      const wall = await page.evaluate(([i, n]) => (window as unknown as RoadWindow).roadDriven!.batch(i, n), [index, frames] as const);
      totals[index].gpu.push((cpuMs(gpu) - g0) / frames);
      totals[index].renderer += cpuMs(renderers) - r0;
      totals[index].wall.push(wall / frames);
      totals[index].frames += frames;
    }
  }
  names.forEach((name, i) => {
    const t = totals[i];
    const walls = [...t.wall].sort((a, b) => a - b);
    const gpuTimes = [...t.gpu].sort((a, b) => a - b);
    console.log(JSON.stringify({
      variant: name,
      gpuProcessCpuMs: +(gpuTimes.reduce((a, b) => a + b, 0) / gpuTimes.length).toFixed(1),
      gpuProcessCpuMedianMs: +gpuTimes[Math.floor(gpuTimes.length / 2)].toFixed(1),
      rendererCpuMs: +(t.renderer / t.frames).toFixed(1),
      wallMinMs: +walls[0].toFixed(1),
      wallMedianMs: +walls[Math.floor(walls.length / 2)].toFixed(1),
    }));
  });
}
try {
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
  page.on('console', (m) => (m.type() === 'error' || m.type() === 'warning') && console.error(`[page] ${m.text()}`));
  const base = server.resolvedUrls?.local[0] ?? 'http://localhost:4189/';
  await page.goto(`${base}tests/bench/road/road.html?${query}${option('query', '') ? `&${option('query', '')}` : ''}`);
  await page.waitForFunction(() => (window as unknown as RoadWindow).roadResult !== undefined || (window as unknown as RoadWindow).roadError, undefined, { timeout: 600_000 });
  const error = await page.evaluate(() => (window as unknown as RoadWindow).roadError);
  if (error) throw new Error(error);
  const results = (await page.evaluate(() => (window as unknown as RoadWindow).roadResult)) as unknown[];
  if (argv.includes('--cpu')) await cpuTimed(page);
  else for (const r of results) console.log(JSON.stringify(r));
  if (screenshot) await page.locator('canvas').screenshot({ path: screenshot });
} finally {
  await browser.close();
  server.httpServer.close();
}
