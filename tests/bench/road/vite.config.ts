import { tmpdir } from 'node:os';
import { resolve } from 'node:path';
import { defineConfig } from 'vite';

// Builds the road-scene measurement page (tests/bench/road/road.html) into a temporary folder; run
// by tests/bench/road/run.ts.
const here = import.meta.dirname;

export default defineConfig({
  root: resolve(here, '../../..'),
  base: '/',
  publicDir: false,
  build: {
    outDir: resolve(tmpdir(), 'windshield-rain-bench-road'),
    emptyOutDir: true,
    rollupOptions: { input: { road: resolve(here, 'road.html') } },
  },
});
