// What a windshield costs in memory: opens the widget in headless Chromium (SwiftShader unless
// CHROMIUM_ARGS says otherwise) from the Vite dev server, makes one windshield (the shared renderer,
// the modules and the map are per page), then ten more of 64 × 32 px in the default scene with
// `settle: 0`, draws a few frames, forces a garbage collection and prints the JS heap per
// windshield (the DevTools protocol's Runtime.getHeapUsage: used heap plus ArrayBuffer backing
// stores), for the default and the split view.
//   npm run bench:memory [-- --count 10 --markdown]
import { createServer } from 'vite';
import { chromium, type CDPSession, type Page } from 'playwright-core';
import { fixed, markdownTable, MARKDOWN, printMarkdown } from './markdown';

const argv = process.argv.slice(2);
const countAt = argv.indexOf('--count');
const COUNT = countAt >= 0 ? Math.max(1, Number(argv[countAt + 1]) || 10) : 10;

const server = await createServer({ logLevel: 'warn', server: { port: 4183, strictPort: false } });
await server.listen();
const base = server.resolvedUrls?.local[0] ?? 'http://localhost:4183/';
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: (process.env.CHROMIUM_ARGS ?? '--no-sandbox --disable-background-networking --use-angle=swiftshader --enable-unsafe-swiftshader').split(' '),
});

/** Used JS heap plus ArrayBuffer backing stores after a full collection, bytes. */
async function heap(cdp: CDPSession): Promise<{ used: number; backing: number }> {
  for (let i = 0; i < 3; i++) await cdp.send('HeapProfiler.collectGarbage');
  const usage = (await cdp.send('Runtime.getHeapUsage')) as { usedSize: number; backingStorageSize?: number };
  return { used: usage.usedSize, backing: usage.backingStorageSize ?? 0 };
}

/** Adds `count` windshields with `options` and waits until each drew a few frames. */
async function add(page: Page, count: number, split: boolean): Promise<void> {
  await page.evaluate(
    async ({ count, split }) => {
      // the dev server's module path (a string, so that TypeScript does not resolve it from disk)
      const entry: string = '/src/entries/index.ts';
      const { createWindshield } = (await import(/* @vite-ignore */ entry)) as typeof import('../../src/entries/index');
      const made: Array<{ stats(): { frames: number } }> = ((window as unknown as { made?: [] }).made ??= []);
      for (let i = 0; i < count; i++) {
        const box = document.createElement('div');
        box.style.cssText = 'width:64px;height:32px;display:inline-block';
        document.body.append(box);
        made.push(createWindshield(box, { settle: 0, split }) as never);
      }
      const start = performance.now();
      while (made.some((w) => w.stats().frames < 3) && performance.now() - start < 60_000) await new Promise((r) => setTimeout(r, 100));
    },
    { count, split },
  );
}

type Row = { view: string; usedMb: number; backingMb: number; totalMb: number };
const rows: Row[] = [];
try {
  for (const split of [false, true]) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    page.on('pageerror', (error) => console.error(`[page] ${error.message}`));
    await page.goto(new URL('/tests/bench/memory.html', base).href);
    const cdp = await page.context().newCDPSession(page);
    await add(page, 1, split);
    const before = await heap(cdp);
    await add(page, COUNT, split);
    const after = await heap(cdp);
    const row: Row = {
      view: split ? 'split' : 'default',
      usedMb: (after.used - before.used) / COUNT / 1e6,
      backingMb: (after.backing - before.backing) / COUNT / 1e6,
      totalMb: (after.used + after.backing - before.used - before.backing) / COUNT / 1e6,
    };
    rows.push(row);
    console.log(JSON.stringify({ bench: 'memory', count: COUNT, ...row }));
    await page.close();
  }
  if (MARKDOWN) {
    const table = markdownTable<Row>(
      [
        { title: 'view', cell: (r) => r.view },
        { title: 'JS heap, MB per windshield', cell: (r) => fixed(r.usedMb, 1) },
        { title: 'ArrayBuffers, MB', cell: (r) => fixed(r.backingMb, 1) },
        { title: 'total, MB', cell: (r) => fixed(r.totalMb, 1) },
      ],
      rows,
    );
    printMarkdown(table, 'npm run bench:memory -- --markdown');
  }
} finally {
  await browser.close();
  await server.close();
}
