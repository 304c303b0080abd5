// Benchmark page of scripts/bench-render.ts: the full frame (physics + renderer) at the canvas's
// size, with `drops` drops kept on the glass. ?drops=N&seconds=S&background=picture|road
import { DataTexture, RGBAFormat, SRGBColorSpace, UnsignedByteType, WebGLRenderer } from 'three';
import type { BackgroundSource } from '../src/background/types';
import { RoadSceneSource } from '../src/background/roadScene';
import { WindshieldRenderer, followCanvasSize } from '../src/render';
import { createSimulation } from '../src/sim';

export interface BenchResult {
  drops: number;
  liveDrops: number;
  frames: number;
  fps: number;
  msPerFrame: number;
  /** CPU time of sim.update + render() per frame (the WebGL calls, not the GPU's work), ms. */
  cpuMsPerFrame: number;
  width: number;
  height: number;
  background: string;
}

declare global {
  interface Window {
    benchResult?: BenchResult;
    benchError?: string;
  }
}

function picture(): BackgroundSource {
  const w = 256;
  const h = 144;
  const data = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const k = 4 * (y * w + x);
      const t = y / (h - 1);
      const checker = ((x >> 4) + (y >> 4)) & 1;
      data[k] = 60 + 120 * t + 30 * checker;
      data[k + 1] = 70 + 110 * t + 30 * checker;
      data[k + 2] = 90 + 140 * t;
      data[k + 3] = 255;
    }
  }
  const texture = new DataTexture(data, w, h, RGBAFormat, UnsignedByteType);
  texture.colorSpace = SRGBColorSpace;
  texture.needsUpdate = true;
  return { texture, aspect: w / h, ready: true, update() {}, dispose: () => texture.dispose() };
}

async function run(): Promise<BenchResult> {
  const query = new URLSearchParams(location.search);
  const target = Number(query.get('drops') ?? 0);
  const seconds = Number(query.get('seconds') ?? 4);
  const backgroundKind = query.get('background') ?? 'picture';
  const canvas = document.getElementById('view') as HTMLCanvasElement;
  const renderer = new WebGLRenderer({ canvas, antialias: false, powerPreference: 'high-performance' });
  const sim = createSimulation({ carSpeed: 40, rainRate: 0 }, { capacity: Math.max(1024, target * 2) });
  const view = new WindshieldRenderer(renderer, sim);
  const background = backgroundKind === 'road' ? new RoadSceneSource() : picture();
  view.setBackground(background);
  const stop = followCanvasSize(canvas, renderer, view, { maxPixelRatio: 1 });

  let seed = 12345;
  const random = (): number => ((seed = (seed * 16807) % 2147483647) / 2147483647);
  const topUp = (): void => {
    // keep `target` drops on the glass (the wind carries some off): diameters 1…5 mm
    for (let n = sim.pool.count; n < target; n++) {
      const r = 0.0005 + 0.002 * random() ** 2;
      sim.addDrop({ u: -0.49 + 0.98 * random(), v: 0.01 + 0.48 * random(), volume: (2 / 3) * Math.PI * r ** 3 });
    }
  };

  if (query.get('profile')) {
    // time each stage to completion (a 1-pixel readPixels waits for the GPU)
    const gl = renderer.getContext();
    const pixel = new Uint8Array(4);
    const sync = (): void => {
      renderer.setRenderTarget(null);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    };
    topUp();
    view.render(1 / 60);
    const time = (f: () => void): number => {
      sync();
      const t0 = performance.now();
      for (let i = 0; i < 5; i++) {
        f();
        sync();
      }
      return +((performance.now() - t0) / 5).toFixed(2);
    };
    const profile = {
      clearOnly: time(() => {
        renderer.setRenderTarget(null);
        renderer.clear();
      }),
      dropMap: time(() => view.dropNormals.render(renderer, view.camera)),
      trail: time(() => view.trail.update(renderer, 1 / 60, 0.1, 1, sim.wiper, (view as unknown as { glass: never }).glass)),
      composite: time(() => {
        renderer.setRenderTarget(null);
        renderer.render((view as unknown as { scene: never }).scene, view.camera);
      }),
      compositeDebugTrail: time(() => {
        view.settings.debugView = 'trail';
        view.render(0);
        view.settings.debugView = 'none';
      }),
      blur: time(() => (view as unknown as { blur: { update(r: unknown, t: unknown, a: number): void } }).blur.update(renderer, background.texture, background.aspect)),
      frame: time(() => view.render(1 / 60)),
    };
    renderer.setRenderTarget(null);
    console.log(JSON.stringify(profile));
    (window as unknown as { benchProfile: unknown }).benchProfile = profile;
  }

  let frames = 0;
  let cpu = 0;
  let live = 0;
  let last = performance.now();
  let startedAt = 0;
  const warmup = 1000;
  const begin = last;
  return new Promise((resolve) => {
    const frame = (now: number): void => {
      const dt = Math.min(Math.max(now - last, 0) / 1000, 0.1);
      last = now;
      const t0 = performance.now();
      topUp();
      sim.update(dt);
      view.render(dt);
      const t1 = performance.now();
      if (now - begin > warmup) {
        if (startedAt === 0) startedAt = now;
        else {
          frames++;
          cpu += t1 - t0;
          live += sim.pool.count;
        }
      }
      if (startedAt > 0 && now - startedAt >= seconds * 1000) {
        const elapsed = now - startedAt;
        stop();
        const size = { width: renderer.domElement.width, height: renderer.domElement.height };
        view.dispose();
        background.dispose();
        renderer.dispose();
        resolve({
          drops: target,
          liveDrops: Math.round(live / Math.max(frames, 1)),
          frames,
          fps: +(frames / (elapsed / 1000)).toFixed(2),
          msPerFrame: +(elapsed / Math.max(frames, 1)).toFixed(2),
          cpuMsPerFrame: +(cpu / Math.max(frames, 1)).toFixed(2),
          ...size,
          background: backgroundKind,
        });
        return;
      }
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  });
}

run().then(
  (result) => (window.benchResult = result),
  (error: unknown) => (window.benchError = String(error)),
);
