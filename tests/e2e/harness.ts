// End-to-end harness: builds the site once, serves it with `vite preview` and opens headless
// Chromium (Debian's, SwiftShader WebGL2) through playwright-core. Never downloads a browser.
import { resolve } from 'node:path';
import { build, preview, type PreviewServer } from 'vite';
import { chromium, type Browser, type ConsoleMessage, type Page } from 'playwright-core';

const root = resolve(import.meta.dirname, '../..');
/** Where the end-to-end build goes: not dist/, so a test run leaves `npm run build`'s output alone. */
export const e2eOutDir = resolve(root, 'node_modules/.cache/e2e-dist');

/** How long a page may take to load or to answer a wait, ms. */
export const PAGE_TIMEOUT_MS = 90_000;

export interface Site {
  browser: Browser;
  base: string;
  close(): Promise<void>;
}

/** Builds dist/ (unless `skipBuild`), starts the preview server and the browser. */
export async function openSite(options: { skipBuild?: boolean } = {}): Promise<Site> {
  const configFile = resolve(root, 'vite.config.ts');
  if (!options.skipBuild) await build({ root, configFile, logLevel: 'warn', build: { outDir: e2eOutDir, emptyOutDir: true } });
  const server: PreviewServer = await preview({
    root,
    configFile,
    build: { outDir: e2eOutDir },
    preview: { port: 4180, strictPort: false, host: '127.0.0.1' },
    logLevel: 'warn',
  });
  const base = server.resolvedUrls?.local[0] ?? 'http://127.0.0.1:4180/';
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-background-networking', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--autoplay-policy=no-user-gesture-required'],
  });
  // on a loaded 2-core machine software WebGL can hold a page's main thread for tens of seconds:
  // waits and navigations get room beyond playwright's 30 s default
  const newPage = browser.newPage.bind(browser);
  browser.newPage = async (...args: Parameters<Browser['newPage']>) => {
    const page = await newPage(...args);
    page.setDefaultTimeout(PAGE_TIMEOUT_MS);
    page.setDefaultNavigationTimeout(PAGE_TIMEOUT_MS);
    return page;
  };
  return {
    browser,
    base,
    async close() {
      await browser.close();
      await new Promise<void>((done) => server.httpServer.close(() => done()));
    },
  };
}

/** A page that records console errors, page errors and CSP violations. */
export async function openPage(site: Site, path: string, viewport = { width: 480, height: 270 }): Promise<{ page: Page; errors: string[] }> {
  const page = await site.browser.newPage({ viewport, deviceScaleFactor: 1 });
  const errors: string[] = [];
  page.on('console', (message: ConsoleMessage) => {
    if (message.type() === 'error') errors.push(`${message.text()} @ ${message.location().url}`);
  });
  page.on('pageerror', (error) => errors.push(`pageerror: ${error.message}`));
  // not 'load': software WebGL can hold the page's main thread long enough to delay it
  await page.goto(site.base + path, { waitUntil: 'domcontentloaded' });
  return { page, errors };
}
