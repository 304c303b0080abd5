import { tmpdir } from 'node:os';
import { resolve } from 'node:path';
import { defineConfig } from 'vite';

// Builds the renderer benchmark pages (ours: render.html, the competitor: raindrop-fx.html) into a
// temporary folder (not dist/, which the product build empties); run by tests/bench/bench-render.ts. The renderer finds the
// micro-droplet map beside its module (import.meta.url), as the package does.
const here = import.meta.dirname;

export default defineConfig({
  root: resolve(here, '../../..'),
  base: '/',
  publicDir: resolve(here, '../../../public'),
  build: {
    outDir: resolve(tmpdir(), 'windshield-rain-bench-render'),
    emptyOutDir: true,
    rollupOptions: {
      input: {
        render: resolve(here, 'render.html'),
        raindropFx: resolve(here, 'raindrop-fx.html'),
      },
    },
  },
});
