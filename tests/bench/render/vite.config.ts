import { resolve } from 'node:path';
import { defineConfig } from 'vite';

// Builds the renderer benchmark page (bench/render.html) into dist/bench; scripts/bench-render.ts.
export default defineConfig({
  root: resolve(import.meta.dirname, '..'),
  base: './',
  build: {
    outDir: 'dist/bench',
    emptyOutDir: true,
    rollupOptions: { input: resolve(import.meta.dirname, 'render.html') },
  },
});
