// Allocation per frame of the running product in the browser. Serves the demo with Vite's dev
// server (each module keeps its own URL, so allocation can be attributed to its owner), opens it
// in headless Chromium started with --enable-precise-memory-info, lets it warm up, then reads
// performance.memory.usedJSHeapSize at every animation frame: a frame's heap growth is what it
// allocated (frames in which a GC ran are left out). That disturbs nothing, unlike a profiler.
// Prints one JSON line per case: frames, the median and mean growth per frame, and the same for
// the `floor` case (an empty page running only the probe: the probe's own cost).
//   npm run bench:alloc [-- --warmup 30 --seconds 15 --cases floor,demo,heavy,split,road --sites]
// Allow the warm-up: V8 compiles hot code in tiers over tens of seconds, and the early tiers box
// floats (the renderer alone, same build: ~11 KB a frame after 10 s, 2.7 KB after 30 s, twice).
// Cases: floor = the probe alone; demo = the demo's default scene (moderate rain) over a still
// picture; heavy = the highway-heavy-rain preset with the wiper on; split = the coating-vs-untreated
// split view; road = the demo as it opens, over the procedural road scene.
// --sites: afterwards, V8's sampling heap profiler names the allocating functions (three windows,
// the third reported: starting the profiler discards optimised code, so its first window shows the
// interpreter boxing numbers). The profiler slows the page, so its bytes are indicative only; the
// heap-counter figures are the measurement.
import { resolve } from 'node:path';
import { createServer } from 'vite';
import { chromium, type Page } from 'playwright-core';

const argv = process.argv.slice(2);
const option = (name: string, fallback: string): string => {
  const i = argv.indexOf(`--${name}`);
  return i >= 0 && argv[i + 1] && !argv[i + 1].startsWith('--') ? argv[i + 1] : fallback;
};
const warmup = Number(option('warmup', '30'));
const seconds = Number(option('seconds', '15'));
const cases = option('cases', 'floor,demo,heavy,split,road').split(',');
const sites = argv.includes('--sites');
const top = Number(option('top', '12'));
const root = resolve(import.meta.dirname, '../..');

// a still picture behind the glass (the README screenshot) except in `road`, so that software
// rendering runs enough frames; `road` measures the procedural road scene as the demo opens
const PICTURE = 'bg=screenshot.png';
const QUERY: Record<string, string> = {
  demo: `?${PICTURE}`,
  heavy: `?preset=highway-heavy-rain&wiperMode=low&${PICTURE}`,
  split: `?preset=coating-vs-untreated&${PICTURE}`,
  road: '',
};

interface ProfileNode {
  id: number;
  callFrame: { functionName: string; url: string; lineNumber: number };
  children: ProfileNode[];
}
interface SamplingProfile {
  head: ProfileNode;
  samples: { size: number; nodeId: number }[];
}

const server = await createServer({
  root,
  configFile: resolve(root, 'vite.config.ts'),
  server: { port: 4181, strictPort: false, host: '127.0.0.1', hmr: false },
  logLevel: 'warn',
});
await server.listen();
const base = server.resolvedUrls?.local[0] ?? 'http://127.0.0.1:4181/';
const defaultArgs = '--no-sandbox --disable-background-networking --use-angle=swiftshader --enable-unsafe-swiftshader';
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: [...(process.env.CHROMIUM_ARGS ?? defaultArgs).split(' '), '--enable-precise-memory-info'],
});

// The probe: a preallocated array of heap sizes, one per frame (a string, not a function: tsx
// would wrap a function's inner closures in its __name helper).
const PROBE = `(() => {
  const sizes = new Float64Array(100000);
  let n = 0;
  let on = false;
  const tick = () => {
    if (on && n < sizes.length) sizes[n++] = performance.memory.usedJSHeapSize;
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  window.benchProbe = {
    start() { n = 0; on = true; },
    stop() { on = false; return Array.from(sizes.subarray(0, n)); },
  };
})()`;

interface Growth {
  frames: number;
  /** Frames with a GC in them (heap shrank), left out. */
  gcFrames: number;
  medianBytes: number;
  meanBytes: number;
}

async function measure(page: Page): Promise<Growth> {
  await page.evaluate('window.benchProbe.start()');
  await page.waitForTimeout(seconds * 1000);
  const sizes = (await page.evaluate('window.benchProbe.stop()')) as number[];
  const growth: number[] = [];
  let gcFrames = 0;
  for (let i = 1; i < sizes.length; i++) {
    const d = sizes[i] - sizes[i - 1];
    if (d < 0) gcFrames++;
    else growth.push(d);
  }
  growth.sort((a, b) => a - b);
  const mean = growth.reduce((s, d) => s + d, 0) / Math.max(growth.length, 1);
  return { frames: sizes.length - 1, gcFrames, medianBytes: growth[Math.floor(growth.length / 2)] ?? 0, meanBytes: Math.round(mean) };
}

/** Whose code a script URL is. */
function owner(url: string): string {
  if (url.includes('/src/sim/')) return 'sim';
  if (url.includes('/src/')) return 'ours';
  if (url.includes('three')) return 'three';
  if (url.includes('lil-gui')) return 'lil-gui';
  return url ? 'other' : 'browser';
}

/** The profiler's bytes per allocating function and per owner, per frame. */
async function allocationSites(page: Page): Promise<{ byOwner: Record<string, number>; top: [string, number][] }> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.enable');
  let profile: SamplingProfile | null = null;
  let frames = 0;
  for (let window = 0; window < 3; window++) {
    await cdp.send('HeapProfiler.startSampling', { samplingInterval: 256, includeObjectsCollectedByMajorGC: true, includeObjectsCollectedByMinorGC: true });
    await page.evaluate('window.benchProbe.start()');
    await page.waitForTimeout(seconds * 1000);
    frames = ((await page.evaluate('window.benchProbe.stop()')) as number[]).length;
    profile = ((await cdp.send('HeapProfiler.stopSampling')) as unknown as { profile: SamplingProfile }).profile;
  }
  const where = new Map<number, [string, string]>();
  const visit = (node: ProfileNode): void => {
    const { functionName, url, lineNumber } = node.callFrame;
    const file = url ? url.slice(url.lastIndexOf('/') + 1).replace(/\?.*$/, '') : '';
    where.set(node.id, [`${functionName || '(anonymous)'}${file ? ` (${file}:${lineNumber + 1})` : ''}`, owner(url)]);
    for (const child of node.children) visit(child);
  };
  visit(profile!.head);
  const perFunction = new Map<string, number>();
  const byOwner: Record<string, number> = {};
  for (const s of profile!.samples) {
    const [name, who] = where.get(s.nodeId) ?? ['?', 'browser'];
    perFunction.set(name, (perFunction.get(name) ?? 0) + s.size);
    byOwner[who] = (byOwner[who] ?? 0) + s.size;
  }
  const per = (bytes: number): number => Math.round(bytes / Math.max(frames, 1));
  for (const key of Object.keys(byOwner)) byOwner[key] = per(byOwner[key]);
  const sorted = [...perFunction].sort((a, b) => b[1] - a[1]).slice(0, top);
  return { byOwner, top: sorted.map(([name, bytes]) => [name, per(bytes)]) };
}

try {
  const probePage = await browser.newPage();
  const renderer = await probePage.evaluate(`(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
    return info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : 'unknown';
  })()`);
  await probePage.close();
  console.error(`WebGL renderer: ${String(renderer)}; warm-up ${warmup} s, ${seconds} s measured per case`);

  for (const name of cases) {
    if (name !== 'floor' && !(name in QUERY)) {
      console.error(`unknown case ${name}; known: floor, ${Object.keys(QUERY).join(', ')}`);
      continue;
    }
    const page = await browser.newPage({ viewport: { width: 960, height: 540 }, deviceScaleFactor: 1 });
    page.on('pageerror', (error) => console.error(`[page] ${error.message}`));
    if (name !== 'floor') {
      await page.goto(`${base}index.html${QUERY[name]}`);
      await page.waitForFunction('window.windshield !== undefined && typeof window.windshield.stats === "function"', undefined, { timeout: 60_000 });
    }
    await page.evaluate(PROBE);
    await page.waitForTimeout((name === 'floor' ? 2 : warmup) * 1000);
    const growth = await measure(page);
    const stats = name === 'floor' ? null : ((await page.evaluate('window.windshield.stats()')) as { drops: number; twinDrops?: number });
    const line: Record<string, unknown> = {
      case: name,
      frames: growth.frames,
      fps: +(growth.frames / seconds).toFixed(1),
      drops: (stats?.drops ?? 0) + (stats?.twinDrops ?? 0),
      medianBytesPerFrame: growth.medianBytes,
      meanBytesPerFrame: growth.meanBytes,
      gcFrames: growth.gcFrames,
    };
    if (sites && name !== 'floor') Object.assign(line, await allocationSites(page));
    console.log(JSON.stringify(line));
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}
