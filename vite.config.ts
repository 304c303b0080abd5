import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig } from 'vite';

// Two builds:
//   vite build            → dist/      the demo site: index.html, src/pages/embed.html,
//                                      src/pages/validation.html
//   vite build --mode lib → dist/lib/  the ES module library (src/lib.ts); three and lil-gui stay
//                                      imports, so the host application's copies are used.
const root = import.meta.dirname;
const pages: Record<string, string> = {};
for (const [name, path] of [['index', 'index.html'], ['embed', 'src/pages/embed.html'], ['validation', 'src/pages/validation.html']]) {
  const file = resolve(root, path);
  if (existsSync(file)) pages[name] = file;
}

export default defineConfig(({ mode }) =>
  mode === 'lib'
    ? {
        publicDir: false,
        build: {
          outDir: 'dist/lib',
          emptyOutDir: true,
          sourcemap: true,
          target: 'es2022',
          lib: { entry: resolve(root, 'src/lib.ts'), formats: ['es'], fileName: () => 'windshield-rain.js' },
          rolldownOptions: { external: [/^three(\/.*)?$/, 'lil-gui'] },
        },
      }
    : {
        // relative asset URLs: the site works from any folder (GitHub Pages, a CDN, file servers)
        base: './',
        build: {
          outDir: 'dist',
          target: 'es2022',
          chunkSizeWarningLimit: 1024, // three.js is most of it
          // no inline scripts or data: modules: the pages run under a strict CSP
          assetsInlineLimit: (file: string) => (file.endsWith('.js') ? false : undefined),
          rolldownOptions: { input: pages },
        },
      },
);
