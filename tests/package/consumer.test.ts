// The package as a user gets it: `npm pack`, the tarball installed (npm install, offline) into
// apps in a temporary folder, built and opened in Chromium from a static server that answers 404
// for anything it does not have (no SPA fallback that would answer a missing file with HTML):
//   - a Vite + TypeScript app with the README's bundler and own-three.js-app examples, served
//     under a sub-path, and type-checked under moduleResolution bundler, node16 and nodenext with
//     skipLibCheck false, including a file of typos that must each fail to compile;
//   - a plain page that loads only the standalone file (the README's HTML example);
//   - docs/install.md's import-map page with the oldest and the newest three.js of the peer range;
//   - React 19's JSX types for the tag, as the README declares them;
//   - an app that imports only windshield-rain/sim (its bundle must hold no three.js);
//   - the README's Node examples under plain `node`, and require() from CommonJS.
// three, lil-gui, vite and typescript are linked from this repository's node_modules (the peers
// are not downloaded: the install stays offline and quick, and there is one three.js).
import { execFile } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, statSync, symlinkSync, writeFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, resolve } from 'node:path';
import { promisify } from 'node:util';
import { gzipSync } from 'node:zlib';
import { chromium, type Browser, type Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { WindshieldRainElement } from '../../src/widget/element';
import { RECORD_MODULE_FILE } from '../../src/widget/recorder';
import { baseSceneParams } from '../../src/widget/presets';

const run = promisify(execFile);
const root = resolve(import.meta.dirname, '../..');
const fixtures = resolve(import.meta.dirname, 'fixtures');
const readme = readFileSync(resolve(root, 'README.md'), 'utf8');
/** docs/install.md: the import map, React 19's types and the sizes. */
const install = readFileSync(resolve(root, 'docs/install.md'), 'utf8');
const MINUTES = 60_000;
/** What the README says to copy next to a plain page: the standalone file, the map and the recorder's encoder. */
const STANDALONE_FILES = ['windshield-rain.js', 'microdroplets.webp', RECORD_MODULE_FILE];

/** The code block between `<!-- name:start -->` and `<!-- name:end -->` in a markdown text (the README by default). */
function readmeBlock(name: string, text = readme, where = 'README'): string {
  const block = new RegExp(`<!-- ${name}:start -->\\s*\`\`\`\\w*\\n([\\s\\S]*?)\`\`\`\\s*<!-- ${name}:end -->`).exec(text);
  if (!block) throw new Error(`${where} has no ${name} block`);
  return block[1];
}

async function sh(command: string, args: string[], cwd: string): Promise<string> {
  try {
    const { stdout, stderr } = await run(command, args, { cwd, maxBuffer: 64 * 1024 * 1024, env: { ...process.env, NODE_OPTIONS: '' } });
    return stdout + stderr;
  } catch (error) {
    const e = error as { stdout?: string; stderr?: string; message: string };
    throw new Error(`${command} ${args.join(' ')} (in ${cwd}) failed:\n${e.stdout ?? ''}${e.stderr ?? ''}\n${e.message}`);
  }
}

let work = '';
let tarball = '';
let server: Server;
let base = '';
let browser: Browser;
const served: Array<{ path: string; status: number; type: string }> = [];

const CONTENT_TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.webp': 'image/webp',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
};

/** A static server: URL prefixes to folders, index.html for a folder, 404 for anything else. */
function serve(routes: Record<string, string>): Promise<string> {
  server = createServer((request, response) => {
    const path = decodeURIComponent(new URL(request.url ?? '/', 'http://x').pathname);
    if (path === '/favicon.ico') {
      // the browser's own guess, not the page's: answered empty so that it logs no 404
      response.writeHead(204).end();
      return;
    }
    const prefix = Object.keys(routes).find((p) => path.startsWith(p));
    let file = prefix === undefined ? null : join(routes[prefix], path.slice(prefix.length));
    if (file !== null && path.endsWith('/')) file = join(file, 'index.html');
    const ok = file !== null && !file.includes('..') && existsSync(file) && statSync(file).isFile();
    const type = ok ? (CONTENT_TYPES[extname(file!)] ?? 'application/octet-stream') : 'text/plain';
    served.push({ path, status: ok ? 200 : 404, type });
    response.writeHead(ok ? 200 : 404, { 'content-type': type });
    response.end(ok ? readFileSync(file!) : 'not found');
  });
  return new Promise((done) => server.listen(0, '127.0.0.1', () => done(`http://127.0.0.1:${(server.address() as { port: number }).port}`)));
}

/** Opens `path`, collecting console errors and warnings, page errors and failed responses. */
async function open(path: string): Promise<{ page: Page; problems: string[]; warnings: string[] }> {
  const page = await browser.newPage({ viewport: { width: 720, height: 480 }, deviceScaleFactor: 1 });
  const problems: string[] = [];
  const warnings: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console error: ${message.text()}`);
    if (message.type() === 'warning') warnings.push(message.text());
  });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  page.on('response', (response) => {
    if (response.status() >= 400) problems.push(`${response.status()} ${response.url()}`);
  });
  // generous: software WebGL on a loaded machine can hold a page's main thread for long
  await page.goto(base + path, { waitUntil: 'domcontentloaded', timeout: 3 * MINUTES });
  return { page, problems, warnings };
}

/** Two pictures of `selector` some frames apart differ, and the first is not one flat colour. */
async function expectAnimates(page: Page, selector: string): Promise<void> {
  const picture = () =>
    page.evaluate(async (sel) => {
      const target = document.querySelector(sel)!;
      const canvas = (target instanceof HTMLCanvasElement ? target : target.shadowRoot?.querySelector('canvas') ?? target.querySelector('canvas')) as HTMLCanvasElement | null;
      if (!canvas) return null;
      // the frame on screen, copied through a 2D canvas once the browser has drawn it
      await new Promise(requestAnimationFrame);
      const copy = document.createElement('canvas');
      copy.width = 64;
      copy.height = 32;
      const context = copy.getContext('2d')!;
      context.drawImage(canvas, 0, 0, 64, 32);
      return Array.from(context.getImageData(0, 0, 64, 32).data);
    }, selector);
  await page.waitForFunction(
    (sel) => {
      const target = document.querySelector(sel);
      const canvas = target instanceof HTMLCanvasElement ? target : target?.shadowRoot?.querySelector('canvas') ?? target?.querySelector('canvas');
      return !!canvas && canvas.width > 0;
    },
    selector,
    { timeout: 2 * MINUTES },
  );
  // a fresh glass settles before its first frame (up to 3 s of wall-clock time): blank until then
  const flat = (p: number[]): boolean => {
    const grey = p.filter((_, i) => i % 4 === 0);
    return Math.max(...grey) - Math.min(...grey) <= 8;
  };
  let first = await picture();
  expect(first, `${selector} has a canvas`).not.toBeNull();
  for (let attempt = 0; attempt < 120 && flat(first!); attempt++) {
    await page.waitForTimeout(500);
    first = await picture();
  }
  let changed = false;
  for (let attempt = 0; attempt < 40 && !changed; attempt++) {
    await page.waitForTimeout(500);
    const next = await picture();
    changed = next!.some((v, i) => v !== first![i]);
  }
  expect(changed, `${selector} animates`).toBe(true);
  const grey = first!.filter((_, i) => i % 4 === 0);
  expect(Math.max(...grey) - Math.min(...grey), `${selector} draws more than one flat colour`).toBeGreaterThan(8);
}

/** docs/install.md's import-map page under `prefix`, with its node_modules: `three` from the folder given. */
function importMapRoutes(prefix: string, three: string): Record<string, string> {
  return {
    [`${prefix}node_modules/three/`]: three,
    [`${prefix}node_modules/lil-gui/`]: resolve(root, 'node_modules/lil-gui'),
    [`${prefix}node_modules/windshield-rain/`]: join(work, 'node_modules/windshield-rain'),
    [prefix]: join(work, 'importmap'),
  };
}

/** The map was asked for under `prefix`, answered 200 as image/webp, and nothing 404'd or came back as HTML. */
function expectMapServed(prefix: string): void {
  const map = served.filter((r) => r.path.startsWith(prefix) && /microdroplets[^/]*\.webp$/.test(r.path));
  expect(map.length, `the micro-droplet map was requested under ${prefix}`).toBeGreaterThan(0);
  for (const r of map) expect(r, 'the map is answered as an image').toMatchObject({ status: 200, type: 'image/webp' });
  const missing = served.filter((r) => r.path.startsWith(prefix) && r.status !== 200 && !r.path.endsWith('/favicon.ico'));
  expect(missing).toEqual([]);
}

beforeAll(async () => {
  work = mkdtempSync(join(tmpdir(), 'windshield-rain-consumer-'));
  // what prepack runs (vite builds, declarations, custom-elements.json), then the packing alone
  await sh('npm', ['run', 'build:lib'], root);
  const packed = JSON.parse(await sh('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', work], root)) as Array<{ filename: string }>;
  tarball = join(work, packed[0].filename);

  for (const name of ['app', 'sim-only']) cpSync(join(fixtures, name), join(work, name), { recursive: true });
  writeFileSync(join(work, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  // the tarball alone (its peers are linked below instead of downloaded)
  await sh('npm', ['install', '--offline', '--legacy-peer-deps', '--no-audit', '--no-fund', '--ignore-scripts', tarball], work);
  for (const name of ['three', 'lil-gui', 'vite', 'typescript', '@types/three', '@types/react', 'csstype']) {
    mkdirSync(resolve(work, 'node_modules', name, '..'), { recursive: true });
    symlinkSync(resolve(root, 'node_modules', name), resolve(work, 'node_modules', name), 'dir');
  }
  // the README's examples, as printed
  writeFileSync(join(work, 'app/src/main.ts'), readmeBlock('install-bundler'));
  writeFileSync(join(work, 'app/src/own.ts'), readmeBlock('own-scene'));
  // React 19: docs/install.md's declaration, and a component that uses React's props on the tag
  writeFileSync(join(work, 'app/src/windshield-rain.d.ts'), readmeBlock('react-types', install, 'docs/install.md'));
  mkdirSync(join(work, 'importmap'));
  writeFileSync(join(work, 'importmap/index.html'), readmeBlock('install-importmap', install, 'docs/install.md'));
  // the controller and recorder examples of the README and docs/, type-checked with the app (a module each)
  writeFileSync(join(work, 'app/src/createExample.ts'), readmeBlock('create-windshield'));
  writeFileSync(join(work, 'app/src/widgetDoc.ts'), readmeBlock('widget-controller', readFileSync(resolve(root, 'docs/widget.md'), 'utf8'), 'docs/widget.md'));
  writeFileSync(join(work, 'app/src/record.ts'), readmeBlock('record-canvas', readFileSync(resolve(root, 'docs/recording.md'), 'utf8'), 'docs/recording.md'));
  // windshield-rain/record: docs/recording.md's renderOffline sample, type-checked as a package user's
  writeFileSync(join(work, 'app/src/renderOffline.ts'), readmeBlock('render-offline', readFileSync(resolve(root, 'docs/recording.md'), 'utf8'), 'docs/recording.md'));
  // and docs/datasets.md's: an image sequence through a camera model, instances as COCO
  writeFileSync(join(work, 'app/src/renderDataset.ts'), readmeBlock('render-dataset', readFileSync(resolve(root, 'docs/datasets.md'), 'utf8'), 'docs/datasets.md'));
  mkdirSync(join(work, 'static'));
  writeFileSync(join(work, 'static/index.html'), readmeBlock('install-html'));
  for (const file of STANDALONE_FILES) cpSync(join(work, 'node_modules/windshield-rain/dist/lib', file), join(work, 'static', file));
  // the same page with the two files a page that never records needs
  mkdirSync(join(work, 'static-no-record'));
  for (const file of ['index.html', 'windshield-rain.js', 'microdroplets.webp']) cpSync(join(work, 'static', file), join(work, 'static-no-record', file));
  writeFileSync(join(work, 'install-node.mjs'), readmeBlock('install-node'));
  writeFileSync(join(work, 'sim-api.mjs'), readmeBlock('example'));

  const vite = join(work, 'node_modules/vite/bin/vite.js');
  await Promise.all([sh('node', [vite, 'build'], join(work, 'app')), sh('node', [vite, 'build'], join(work, 'sim-only'))]);

  base = await serve({
    '/sub/app/': join(work, 'app/dist'),
    '/static/': join(work, 'static'),
    '/static-no-record/': join(work, 'static-no-record'),
    '/sim-only/': join(work, 'sim-only/dist'),
    // docs/install.md's import-map page, once with the oldest three of the peer range, once with the newest
    ...importMapRoutes('/r170/', resolve(root, 'node_modules/three-r170')),
    ...importMapRoutes('/latest/', resolve(root, 'node_modules/three-latest')),
  });
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-background-networking', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
}, 8 * MINUTES);

afterAll(async () => {
  await browser?.close();
  await new Promise<void>((done) => (server ? server.close(() => done()) : done()));
  if (work) rmSync(work, { recursive: true, force: true });
});

describe('the packed package, installed into fresh apps', () => {
  it('the Vite + TypeScript app, under a sub-path: element, createWindshield and WindshieldRenderer draw and animate, the map loads, no errors', async () => {
    const { page, problems, warnings } = await open('/sub/app/');
    await page.waitForFunction(() => customElements.get('windshield-rain') !== undefined, undefined, { timeout: 3 * MINUTES });
    await expectAnimates(page, 'windshield-rain');
    await expectAnimates(page, '#glass');
    await expectAnimates(page, '#own');
    expectMapServed('/sub/app/');
    expect(problems).toEqual([]);
    expect(warnings.filter((w) => /Multiple instances of Three\.js/.test(w))).toEqual([]);
    await page.close();
  }, 6 * MINUTES);

  it('the plain page with only the standalone file (no import map): the tag is defined, animates and finds the map beside the file', async () => {
    const { page, problems } = await open('/static/');
    await page.waitForFunction(() => customElements.get('windshield-rain') !== undefined, undefined, { timeout: 3 * MINUTES });
    await expectAnimates(page, 'windshield-rain');
    expectMapServed('/static/');
    expect(served.filter((r) => r.path.startsWith('/static/') && r.type.startsWith('text/javascript')).map((r) => r.path)).toEqual(['/static/windshield-rain.js']);
    expect(problems).toEqual([]);
    await page.close();
  }, 8 * MINUTES);

  it(`the plain page records 2 s with the files the README lists (${STANDALONE_FILES.join(', ')}); without the encoder's file record() names it`, async () => {
    const recordTwoSeconds = (page: Page) =>
      page.evaluate(async () => {
        const element = document.querySelector('windshield-rain') as HTMLElement & { controller: { record(): Promise<void>; stop(): Promise<{ blob: Blob; duration: number; frames: number; mimeType: string }> } };
        try {
          await element.controller.record();
        } catch (error) {
          return { error: (error as Error).message };
        }
        await new Promise((done) => setTimeout(done, 2000));
        const file = await element.controller.stop();
        return { bytes: file.blob.size, duration: file.duration, frames: file.frames, mimeType: file.mimeType };
      });
    const { page, problems } = await open('/static/');
    await page.waitForFunction(() => customElements.get('windshield-rain') !== undefined, undefined, { timeout: 3 * MINUTES });
    await expectAnimates(page, 'windshield-rain');
    const file = await recordTwoSeconds(page);
    expect(file).toMatchObject({ mimeType: expect.stringMatching(/^video\/webm/) });
    expect((file as { duration: number }).duration).toBeGreaterThan(1.5);
    expect((file as { frames: number }).frames).toBeGreaterThan(2);
    expect((file as { bytes: number }).bytes).toBeGreaterThan(1000);
    expect(served.some((r) => r.path === `/static/${RECORD_MODULE_FILE}` && r.status === 200)).toBe(true);
    expect(problems).toEqual([]);
    await page.close();

    const bare = await open('/static-no-record/');
    await bare.page.waitForFunction(() => customElements.get('windshield-rain') !== undefined, undefined, { timeout: 3 * MINUTES });
    await expectAnimates(bare.page, 'windshield-rain');
    const refused = (await recordTwoSeconds(bare.page)) as { error?: string };
    expect(refused.error).toContain(RECORD_MODULE_FILE);
    expect(refused.error).toContain(`/static-no-record/${RECORD_MODULE_FILE}`); // where it looked
    await bare.page.close();
  }, 8 * MINUTES);

  for (const [prefix, folder] of [['/r170/', 'three-r170'], ['/latest/', 'three-latest']] as const) {
    const version = JSON.parse(readFileSync(resolve(root, 'node_modules', folder, 'package.json'), 'utf8')).version as string;
    it(`docs/install.md's import-map page with three ${version} (${folder === 'three-r170' ? 'the low end of the peer range' : 'the newest it admits'}): the tag animates, the map loads`, async () => {
      const { page, problems } = await open(prefix);
      await page.waitForFunction(() => customElements.get('windshield-rain') !== undefined, undefined, { timeout: 3 * MINUTES });
      await expectAnimates(page, 'windshield-rain');
      // three records its revision on the window when it loads
      expect(await page.evaluate(() => (window as unknown as { __THREE__?: string }).__THREE__)).toBe(version.split('.')[1]);
      expect(served.some((r) => r.path === `${prefix}node_modules/three/build/three.module.js` && r.status === 200)).toBe(true);
      expectMapServed(`${prefix}node_modules/windshield-rain/`);
      expect(problems).toEqual([]);
      await page.close();
    }, 4 * MINUTES);
  }

  it('an app that imports only windshield-rain/sim bundles no three.js and runs', async () => {
    const js = readdirSync(join(work, 'sim-only/dist/assets')).filter((f) => f.endsWith('.js'));
    const code = js.map((f) => readFileSync(join(work, 'sim-only/dist/assets', f), 'utf8')).join('\n');
    expect(code).not.toMatch(/three\.js|WebGLRenderer|REVISION/i);
    const { page, problems } = await open('/sim-only/');
    await page.waitForFunction(() => /\d+ drops/.test(document.querySelector('#out')?.textContent ?? ''), undefined, { timeout: MINUTES });
    expect(problems).toEqual([]);
    await page.close();
  }, 2 * MINUTES);

  it("the README's Node examples run under plain node, and CommonJS can require() the package", async () => {
    expect(await sh('node', ['install-node.mjs'], work)).toMatch(/^\d+ drops on the glass after 10\.00 s\n$/);
    const api = await sh('node', ['sim-api.mjs'], work);
    expect(api).toMatch(/\d+ drops; [\d.]+ µL;/);
    expect(api).toContain('rainRate: -1 mm/h is outside [0, 500] mm/h');
    const cjs = await sh(
      'node',
      ['-e', "const sim = require('windshield-rain/sim'); const api = require('windshield-rain'); const s = sim.createSimulation({ seed: 2 }); s.update(0.05); console.log(typeof api.createWindshield, typeof api.WindshieldRenderer, s.time.toFixed(2), require('windshield-rain/package.json').name)"],
      work,
    );
    // (stderr may carry three's own notice that its CommonJS build is deprecated)
    expect(cjs.split('\n')[0]).toBe('function function 0.05 windshield-rain');
  }, 2 * MINUTES);

  it('the app type-checks under moduleResolution bundler, node16 and nodenext with skipLibCheck false, and every typo fails to compile', async () => {
    const tsc = join(work, 'node_modules/typescript/bin/tsc');
    const results = await Promise.allSettled(['bundler', 'node16', 'nodenext'].map((r) => sh('node', [tsc, '-p', `tsconfig.${r}.json`], join(work, 'app'))));
    for (const result of results) if (result.status === 'rejected') throw result.reason;
    // the typo file is really checked: without its expect-error lines it fails once per typo
    const typos = readFileSync(join(work, 'app/src/typos.ts'), 'utf8');
    const expected = typos.match(/@ts-expect-error/g)!.length;
    expect(expected).toBe(10);
    writeFileSync(join(work, 'app/src/typos.ts'), typos.replaceAll('// @ts-expect-error', '// expected error'));
    const failed = await sh('node', [tsc, '-p', 'tsconfig.bundler.json'], join(work, 'app')).then(
      () => '',
      (error: Error) => error.message,
    );
    const lines = new Set(Array.from(failed.matchAll(/src\/typos\.ts\((\d+),\d+\): error/g), (m) => m[1]));
    expect(lines.size).toBe(expected);
    // a misspelt name's error lists the valid names, not a parameter of type 'never'
    expect(failed).not.toMatch(/Argument of type '"(rainRat|monsoon)"' is not assignable to parameter of type 'never'/);
    expect(failed).toMatch(/Argument of type '"monsoon"' is not assignable to parameter of type '"[\w-]+" \| .*"drizzle-parked"/);
    expect(failed).toMatch(/Argument of type '"rainRat"' is not assignable to parameter of type '"\w+" \| .*"carSpeed"/);
    // and a batch's misspelt key is named, with the spelling it was meant to be
    expect(failed).toContain("'rainRat' does not exist in type 'Partial<SimParams>'. Did you mean to write 'rainRate'?");
    expect(failed).not.toContain("'{ rainRat: number; }' is not assignable to parameter of type 'never'");
  }, 4 * MINUTES);

  it('publint and attw --pack report no problems on the tarball', async () => {
    expect(await sh(join(root, 'node_modules/.bin/publint'), ['run', tarball], root)).toContain('All good!');
    expect(await sh(join(root, 'node_modules/.bin/attw'), [tarball, '--format', 'ascii'], root)).toContain('No problems found');
  }, 3 * MINUTES);

  it("the tarball's custom-elements.json declares the tag, every observed attribute with the element's defaults, its event and part", () => {
    const manifest = JSON.parse(readFileSync(join(work, 'node_modules/windshield-rain/custom-elements.json'), 'utf8')) as {
      modules: Array<{ declarations?: Array<{ kind: string; tagName?: string; customElement?: boolean; attributes?: Array<{ name: string; description?: string }>; events?: Array<{ name: string }>; cssParts?: Array<{ name: string }> }> }>;
    };
    const element = manifest.modules.flatMap((m) => m.declarations ?? []).find((d) => d.customElement);
    expect(element?.tagName).toBe('windshield-rain');
    const attributes = element?.attributes ?? [];
    expect(attributes.map((a) => a.name).sort()).toEqual([...WindshieldRainElement.observedAttributes].sort());
    // a default the manifest states is the one the element starts with
    const defaults = baseSceneParams();
    const param: Record<string, unknown> = { rain: defaults.rainRate, speed: defaults.carSpeed, crosswind: defaults.crosswind, wiper: defaults.wiperMode, 'wiper-interval': defaults.wiperInterval, 'time-scale': defaults.timeScale, seed: defaults.seed };
    for (const [name, value] of Object.entries(param)) {
      const stated = /Default ([\w.-]+)\./.exec(attributes.find((a) => a.name === name)?.description ?? '')?.[1];
      expect(stated, name).toBe(String(value));
    }
    expect(element?.events?.map((e) => e.name)).toEqual(['windshield-message']);
    expect(element?.cssParts?.map((p) => p.name)).toEqual(['canvas']);
  });

  it('the tarball holds only what a user needs, and the sizes stay within budget', async () => {
    const listing = (await sh('tar', ['-tzf', tarball], work)).trim().split('\n').map((f) => f.replace(/^package\//, '')).sort();
    for (const file of listing) expect(file).toMatch(/^(package\.json|README\.md|LICENSE|CHANGELOG\.md|custom-elements\.json|dist\/lib\/[\w.-]+\.(js|cjs|d\.ts|d\.cts|webp))$/);
    for (const file of ['LICENSE', 'CHANGELOG.md', 'custom-elements.json', ...STANDALONE_FILES.map((f) => `dist/lib/${f}`)]) expect(listing).toContain(file);

    const lib = join(work, 'node_modules/windshield-rain/dist/lib');
    const gzip = (file: string): number => gzipSync(readFileSync(file), { level: 9 }).length;
    const standalone = gzip(join(lib, 'windshield-rain.js'));
    const map = statSync(join(lib, 'microdroplets.webp')).size;
    const simOnly = readdirSync(join(work, 'sim-only/dist/assets')).filter((f) => f.endsWith('.js')).reduce((sum, f) => sum + gzip(join(work, 'sim-only/dist/assets', f)), 0);
    const app = readdirSync(join(work, 'app/dist/assets')).filter((f) => f.endsWith('.js')).reduce((sum, f) => sum + gzip(join(work, 'app/dist/assets', f)), 0);
    // the widget's app does not carry the offline renderer: windshield-rain/record is an entry of its own
    const appCode = readdirSync(join(work, 'app/dist/assets')).filter((f) => f.endsWith('.js')).map((f) => readFileSync(join(work, 'app/dist/assets', f), 'utf8')).join('\n');
    expect(appCode).not.toContain('Offline rendering needs WebCodecs');
    expect(readFileSync(join(lib, 'record.js'), 'utf8')).toContain('Offline rendering needs WebCodecs');
    const figures = { simOnlyAppGzip: simOnly, viteAppGzip: app, standaloneGzip: standalone, map, standaloneFirstLoad: standalone + map };
    console.log('package sizes (bytes):', JSON.stringify(figures));
    // docs/install.md's figures (KB) in the order it gives them, each within 10 % of what was measured
    const kb = (bytes: number): string => (bytes / 1000).toFixed(1);
    const sizes = /<!-- sizes:start -->([\s\S]*?)<!-- sizes:end -->/.exec(install)?.[1] ?? '';
    const stated = Array.from(sizes.replace(/\[[^\]]*\]/g, '').matchAll(/([\d.]+) KB/g), (m) => Number(m[1]));
    const measured = [simOnly, app, standalone, map, standalone + map];
    expect(stated, `docs/install.md's sizes, now: ${measured.map(kb).join(', ')} KB`).toHaveLength(measured.length);
    for (let k = 0; k < measured.length; k++) {
      expect(Math.abs(stated[k] * 1000 - measured[k]) / measured[k], `docs/install.md size ${stated[k]} KB, measured ${kb(measured[k])} KB (all now: ${measured.map(kb).join(', ')} KB)`).toBeLessThan(0.1);
    }
    expect(simOnly).toBeLessThan(30_000);
    expect(standalone + map).toBeLessThanOrEqual(600_000);
    expect(map).toBeLessThan(300_000);
  });
});
