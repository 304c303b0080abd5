import { defineConfig } from 'vitest/config';
import { playwright } from '@vitest/browser-playwright';
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { resolve } from 'node:path';

// Three projects: the pure simulation runs in Node; GPU code runs in real Chromium (Debian's build
// renders WebGL2 in software through SwiftShader); `alloc` holds the checks of V8's allocation
// behaviour (npm run test:alloc, not part of npm test: they depend on the engine and on load).
const chromiumPath = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'node',
          environment: 'node',
          include: ['tests/**/*.test.ts'],
          exclude: ['**/*.browser.test.ts', 'tests/alloc/**'],
          testTimeout: 60_000,
        },
      },
      {
        test: {
          name: 'alloc',
          environment: 'node',
          include: ['tests/alloc/**/*.test.ts'],
          testTimeout: 240_000,
          // one child process at a time: the counts are read beside as little load as possible
          fileParallelism: false,
        },
      },
      {
        test: {
          name: 'browser',
          include: ['tests/**/*.browser.test.ts'],
          testTimeout: 120_000,
          browser: {
            enabled: true,
            headless: true,
            provider: playwright({
              launchOptions: {
                executablePath: chromiumPath,
                args: [
                  '--no-sandbox',
                  '--disable-background-networking',
                  '--use-angle=swiftshader',
                  '--enable-unsafe-swiftshader',
                ],
              },
            }),
            instances: [{ browser: 'chromium' }],
            // a server on another origin that sends no CORS header (the CORS-refused video test)
            commands: { serveWithoutCors: () => serveWithoutCors() },
          },
        },
      },
    ],
  },
});

let fixtureServer: Promise<string> | null = null;

/**
 * tests/fixtures served from another origin (127.0.0.1, a port of its own) with no CORS header,
 * as a server that does not allow cross-origin use would; the address of the folder. The server
 * lives as long as the run.
 */
function serveWithoutCors(): Promise<string> {
  const fixtures = resolve(import.meta.dirname, 'tests/fixtures');
  fixtureServer ??= new Promise((done) => {
    const server = createServer((request, response) => {
      const name = (request.url ?? '/').split('?')[0].replace(/^\/+/, '');
      if (!/^[\w.-]+$/.test(name)) return void response.writeHead(404).end();
      readFile(resolve(fixtures, name)).then(
        (body) => response.writeHead(200, { 'content-type': name.endsWith('.mp4') ? 'video/mp4' : 'video/webm' }).end(body),
        () => response.writeHead(404).end(),
      );
    });
    server.listen(0, '127.0.0.1', () => done(`http://127.0.0.1:${(server.address() as { port: number }).port}/`));
    server.unref();
  });
  return fixtureServer;
}
