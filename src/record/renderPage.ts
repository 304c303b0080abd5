/**
 * The page the batch command (scripts/render.ts) drives in headless Chromium: window.renderJob runs
 * one offline render and sends every file to the command's server (POST /__render/out/<name>,
 * with the run's secret token; the server takes writes from this page's origin only).
 */
import { dropsLine, frameStem, groundTruthPngs } from './groundTruthFiles';
import { DEFAULT_MAX_GAP, renderOffline, type OfflineProgress } from './offline';
import type { OfflineScene } from './scene';

export interface RenderJob {
  /** A URL the page can fetch (the command serves local files at /__render/input?token=…). */
  input: string;
  /** What scene.json calls the input (the path as given on the command line); default `input`. */
  inputName?: string;
  /** The run's secret, sent with every write (header x-render-token). */
  token: string;
  scene: OfflineScene;
  width?: number;
  height?: number;
  warmup?: number;
  maxGap?: number;
  format?: 'webm' | 'mp4';
  bitrate?: number;
  maxFrames?: number;
  groundTruth: boolean;
}

export interface RenderSummary {
  frames: number;
  width: number;
  height: number;
  seconds: number;
  fps: number;
  videoBytes: number;
  groundTruthBytes: number;
  file: string;
}

declare global {
  interface Window {
    renderJob: (job: RenderJob) => Promise<RenderSummary>;
    reportProgress?: (progress: OfflineProgress) => void;
  }
}

async function put(token: string, name: string, body: Blob | Uint8Array | string): Promise<void> {
  let response: Response;
  try {
    response = await fetch(`/__render/out/${name}`, { method: 'POST', body: body as BodyInit, headers: { 'x-render-token': token } });
  } catch (error) {
    throw new Error(`writing ${name} failed: ${(error as Error).message}`);
  }
  if (!response.ok) throw new Error(`writing ${name} failed: ${response.status} ${(await response.text().catch(() => '')).slice(0, 500)}`);
}

window.renderJob = async (job: RenderJob): Promise<RenderSummary> => {
  const status = document.getElementById('status')!;
  status.textContent = 'rendering';
  let groundTruthBytes = 0;
  const lines: string[] = [];
  const writes: Promise<void>[] = [];
  // the first write that failed: the render stops at the next frame rather than running on for nothing
  let failed: Error | null = null;
  const write = (name: string, body: Blob | Uint8Array | string): void => {
    const done = put(job.token, name, body);
    done.catch((error: Error) => {
      failed ??= error;
    });
    writes.push(done);
  };
  const result = await renderOffline({
    input: job.input,
    scene: job.scene,
    width: job.width,
    height: job.height,
    warmup: job.warmup,
    maxGap: job.maxGap,
    format: job.format,
    bitrate: job.bitrate,
    maxFrames: job.maxFrames,
    groundTruth: job.groundTruth,
    onProgress: (p) => window.reportProgress?.(p),
    onFrame: async (frame) => {
      if (failed) throw failed;
      if (!job.groundTruth) return;
      lines.push(dropsLine(frame));
      const files = await groundTruthPngs(frame);
      for (const [suffix, data] of Object.entries(files)) {
        groundTruthBytes += data.length;
        write(`gt/${frameStem(frame.index)}-${suffix}`, data);
      }
      // at most a few frames of files in flight
      if (writes.length > 20) await Promise.all(writes.splice(0));
    },
  });
  await Promise.all(writes);
  const file = `rained.${result.mimeType.includes('mp4') ? 'mp4' : 'webm'}`;
  await put(job.token, file, result.video);
  if (job.groundTruth) {
    const jsonl = lines.join('\n') + '\n';
    groundTruthBytes += jsonl.length;
    await put(job.token, 'drops.jsonl', jsonl);
  }
  await put(
    job.token,
    'scene.json',
    JSON.stringify({ input: job.inputName ?? job.input, preset: result.scene.preset, params: result.scene.params, look: result.scene.look, dropPass: result.scene.dropPass, fov: result.scene.fov, warmup: job.warmup ?? 5, maxGap: job.maxGap ?? DEFAULT_MAX_GAP, width: result.width, height: result.height, frames: result.frames, timestamps: result.timestamps, warnings: [...result.scene.warnings, ...result.warnings] }, null, 2),
  );
  status.textContent = 'done';
  return { frames: result.frames, width: result.width, height: result.height, seconds: result.seconds, fps: result.fps, videoBytes: result.video.size, groundTruthBytes, file };
};
