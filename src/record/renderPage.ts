/**
 * The page the batch command (scripts/render.ts) drives in headless Chromium: window.renderJob runs
 * one offline render (one clip) and sends every file to the command's server (POST
 * /__render/out/<name>, with the run's secret token; the server takes writes from this page's
 * origin only).
 */
import { dropsLine, frameStem, groundTruthPngs, rgbPng } from './groundTruthFiles';
import { COCO_CATEGORIES, cocoAnnotations, type CocoAnnotation } from './instances';
import { DEFAULT_MAX_GAP, renderOffline, type OfflineProgress } from './offline';
import type { CameraModel, CameraPresetName } from '../render';
import type { OfflineScene } from './scene';

export interface RenderJob {
  /** A URL the page can fetch (the command serves local files at /__render/input?token=…) … */
  input: string;
  /** … or the URLs of an image sequence's frames, in order, with its fps or its frames' times. */
  images?: string[];
  fps?: number;
  timestamps?: number[];
  /** What scene.json calls the input (the path as given on the command line); default `input`. */
  inputName?: string;
  /** The names of the sequence's images (scene.json maps each frame to its image). */
  imageNames?: string[];
  /** The run's secret, sent with every write (header x-render-token). */
  token: string;
  /** Folder under the output the clip's files go in ('' for the output itself). */
  prefix?: string;
  /** Added to the names of the run's own files (drops, coco, scene, video): a shard's `-1of4`. */
  suffix?: string;
  scene: OfflineScene;
  width?: number;
  height?: number;
  warmup?: number;
  maxGap?: number;
  /** 'none': no video (frames as images and/or ground truth only). */
  format?: 'webm' | 'mp4' | 'none';
  bitrate?: number;
  maxFrames?: number;
  /** Frames start ≤ i < end only (a shard of one clip). */
  range?: { start: number; end?: number };
  /** This shard of the clip, i of n: the range is worked out from the clip's frame count. */
  shard?: { index: number; count: number };
  groundTruth: boolean;
  /** Write each rained frame as frames/NNNNNN.png. */
  outputImages?: boolean;
  camera?: Partial<CameraModel> & { preset?: CameraPresetName };
  rig?: { across?: number; up?: number }[];
  /** Time the renderer's passes after the first frame (benchmarks). */
  profile?: boolean;
}

export interface RenderSummary {
  frames: number;
  firstFrame: number;
  width: number;
  height: number;
  seconds: number;
  fps: number;
  videoBytes: number;
  groundTruthBytes: number;
  imageBytes: number;
  /** The video files written (one per camera), relative to the output folder. */
  files: string[];
  /** Where the time went (renderOffline's; onFrame is the PNG encoding and writing). */
  timings: import('./offline').OfflineTimings;
  profile: Record<string, number> | null;
}

declare global {
  interface Window {
    renderJob: (job: RenderJob) => Promise<RenderSummary>;
    reportProgress?: (progress: OfflineProgress) => void;
    /** The frame count of a job's input (for shards), without rendering. */
    countFrames: (job: RenderJob) => Promise<number>;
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

/** The frames a job's input has: an image sequence's count, a video's packets. */
async function frameCount(job: RenderJob): Promise<number> {
  if (job.images) return job.images.length;
  const mb = await import('mediabunny');
  const input = new mb.Input({ source: new mb.UrlSource(job.input), formats: mb.ALL_FORMATS });
  try {
    const track = await input.getPrimaryVideoTrack();
    if (track === null) throw new Error('The input has no video track');
    return (await track.computePacketStats()).packetCount;
  } finally {
    input.dispose();
  }
}

window.countFrames = frameCount;

window.renderJob = async (job: RenderJob): Promise<RenderSummary> => {
  const status = document.getElementById('status')!;
  status.textContent = 'rendering';
  const cameras = job.rig?.length ?? 1;
  // a rig's cameras each get a folder; one camera writes into the clip's
  const folder = (camera: number): string => `${job.prefix ? `${job.prefix}/` : ''}${cameras > 1 ? `cam${camera}/` : ''}`;
  let groundTruthBytes = 0;
  let imageBytes = 0;
  const lines: string[][] = Array.from({ length: cameras }, () => []);
  const coco = Array.from({ length: cameras }, () => ({ images: [] as object[], annotations: [] as CocoAnnotation[] }));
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
  let range = job.range;
  if (job.shard) {
    const total = Math.min(await frameCount(job), job.maxFrames ?? Infinity);
    const { index, count } = job.shard;
    range = { start: Math.floor((index * total) / count), end: Math.floor(((index + 1) * total) / count) };
    if (range.end! <= range.start) throw new Error(`shard ${index}/${count} of a clip of ${total} frames has no frames`);
  }
  const format = job.format === 'none' ? undefined : job.format;
  const result = await renderOffline({
    input: job.images ? { images: job.images, fps: job.fps, timestamps: job.timestamps } : job.input,
    scene: job.scene,
    width: job.width,
    height: job.height,
    warmup: job.warmup,
    maxGap: job.maxGap,
    format,
    video: job.format !== 'none',
    bitrate: job.bitrate,
    maxFrames: job.maxFrames,
    range,
    groundTruth: job.groundTruth,
    images: job.outputImages === true,
    camera: job.camera,
    rig: job.rig,
    profile: job.profile === true,
    onProgress: (p) => window.reportProgress?.(p),
    onFrame: async (frame) => {
      if (failed) throw failed;
      const at = folder(frame.camera);
      const stem = frameStem(frame.index);
      if (job.outputImages && frame.image) {
        const png = await rgbPng(frame.width, frame.height, frame.image);
        imageBytes += png.length;
        write(`${at}frames/${stem}.png`, png);
      }
      if (frame.groundTruth) {
        lines[frame.camera].push(dropsLine(frame));
        const files = await groundTruthPngs(frame, { rained: !job.outputImages });
        for (const [suffix, data] of Object.entries(files)) {
          groundTruthBytes += data.length;
          write(`${at}gt/${stem}-${suffix}`, data);
        }
        const truth = frame.groundTruth;
        const idOf = new Map(truth.drops.map((d) => [d.instance, d.id]));
        coco[frame.camera].images.push({ id: frame.index, file_name: job.outputImages ? `frames/${stem}.png` : `gt/${stem}-rained.png`, width: frame.width, height: frame.height, frame_index: frame.index, time: frame.timestamp });
        coco[frame.camera].annotations.push(...cocoAnnotations(truth.instance, frame.width, frame.height, frame.index, (n) => idOf.get(n) ?? 0));
      }
      // at most a few frames of files in flight
      if (writes.length > 20) await Promise.all(writes.splice(0));
    },
  });
  await Promise.all(writes);
  const files: string[] = [];
  let videoBytes = 0;
  const extension = result.mimeType.includes('mp4') ? 'mp4' : 'webm';
  for (const [k, video] of result.videos.entries()) {
    const name = `${folder(k)}rained${job.suffix ?? ''}.${extension}`;
    await put(job.token, name, video);
    files.push(name);
    videoBytes += video.size;
  }
  for (let k = 0; k < cameras; k++) {
    if (job.groundTruth) {
      const jsonl = lines[k].join('\n') + '\n';
      groundTruthBytes += jsonl.length;
      await put(job.token, `${folder(k)}drops${job.suffix ?? ''}.jsonl`, jsonl);
      const json = JSON.stringify({ info: { description: 'windshield-rain drops', frames: result.frames, first_frame: result.firstFrame }, images: coco[k].images, annotations: coco[k].annotations, categories: COCO_CATEGORIES });
      groundTruthBytes += json.length;
      await put(job.token, `${folder(k)}coco${job.suffix ?? ''}.json`, json);
    }
    const offset = job.rig?.[k] ?? {};
    const scene = {
      input: job.inputName ?? job.input,
      preset: result.scene.preset,
      params: result.scene.params,
      look: result.scene.look,
      dropPass: result.scene.dropPass,
      fov: result.scene.fov,
      camera: result.camera ? { ...result.camera, across: result.camera.across + (offset.across ?? 0), up: result.camera.up + (offset.up ?? 0) } : null,
      warmup: job.warmup ?? 5,
      maxGap: job.maxGap ?? DEFAULT_MAX_GAP,
      width: result.width,
      height: result.height,
      firstFrame: result.firstFrame,
      frames: result.frames,
      timestamps: result.timestamps,
      ...(job.imageNames ? { images: job.imageNames.slice(result.firstFrame, result.firstFrame + result.frames) } : {}),
      warnings: [...result.scene.warnings, ...result.warnings],
    };
    await put(job.token, `${folder(k)}scene${job.suffix ?? ''}.json`, JSON.stringify(scene, null, 2));
  }
  status.textContent = 'done';
  return { frames: result.frames, firstFrame: result.firstFrame, width: result.width, height: result.height, seconds: result.seconds, fps: result.fps, videoBytes, groundTruthBytes, imageBytes, files, timings: result.timings, profile: result.profile };
};
