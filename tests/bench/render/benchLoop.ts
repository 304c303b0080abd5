// The frame loop both benchmark pages share, so both are timed the same way: requestAnimationFrame
// for a second of warm-up, then `seconds` of frames; fps = frames / wall time.

/** One JSON line of the renderer benchmark (tests/bench/bench-render.ts prints it). */
export interface BenchResult {
  /** Which implementation: 'windshield-rain' (ours) or 'raindrop-fx'. */
  impl: string;
  /** Drops asked for. */
  drops: number;
  /** Drops whose centre is inside the view at the end of the run. */
  dropsVisible: number;
  /** Live drops, averaged over the measured frames. */
  liveDrops: number;
  frames: number;
  fps: number;
  msPerFrame: number;
  /** CPU time of the frame callback (physics + WebGL calls, not the GPU's work), ms. */
  cpuMsPerFrame: number;
  width: number;
  height: number;
  [extra: string]: unknown;
}

export interface LoopResult {
  liveDrops: number;
  frames: number;
  fps: number;
  msPerFrame: number;
  cpuMsPerFrame: number;
}

declare global {
  interface Window {
    benchResult?: BenchResult | null;
    benchError?: string;
  }
}

/** Runs `frame(dt)` every animation frame; `count()` is sampled for liveDrops. */
export function benchLoop(seconds: number, frame: (dt: number) => number | void): Promise<LoopResult> {
  const warmup = 1000;
  let frames = 0;
  let cpu = 0;
  let live = 0;
  let last = performance.now();
  let startedAt = 0;
  const begin = last;
  return new Promise((resolve) => {
    const tick = (now: number): void => {
      const dt = Math.min(Math.max(now - last, 0) / 1000, 0.1);
      last = now;
      const t0 = performance.now();
      const count = frame(dt) ?? 0;
      const t1 = performance.now();
      if (now - begin > warmup) {
        if (startedAt === 0) startedAt = now;
        else {
          frames++;
          cpu += t1 - t0;
          live += count;
        }
      }
      if (startedAt > 0 && now - startedAt >= seconds * 1000) {
        const elapsed = now - startedAt;
        const n = Math.max(frames, 1);
        resolve({
          liveDrops: Math.round(live / n),
          frames,
          fps: +(frames / (elapsed / 1000)).toFixed(2),
          msPerFrame: +(elapsed / n).toFixed(2),
          cpuMsPerFrame: +(cpu / n).toFixed(2),
        });
        return;
      }
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
}

/** Hands the page's result (or error) to the bench script. */
export function publish(result: Promise<BenchResult | null>): void {
  // an exception in any frame callback (ours or the library's own loop) fails the case
  window.addEventListener('error', (event) => (window.benchError = `uncaught: ${event.message}`));
  result.then(
    (value) => (window.benchResult = value),
    (error: unknown) => (window.benchError = error instanceof Error ? `${error.message}\n${error.stack}` : String(error)),
  );
}
