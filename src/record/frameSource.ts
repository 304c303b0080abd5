/**
 * Where the offline renderer's pictures come from: a video (each coded frame once, in presentation
 * order, with its own time: mediabunny's demuxer and WebCodecs) or a sequence of images (a dataset's
 * folder of PNG or JPEG frames, at a frame rate or at times of its own).
 */
import type { InputVideoTrack } from 'mediabunny';

/** A sequence of still frames: the images in order and their times. */
export interface ImageSequence {
  /** Each frame: a Blob or a URL the page can fetch (PNG, JPEG, WebP…). */
  images: readonly (Blob | string)[];
  /** Frames per second (default 30) … */
  fps?: number;
  /** … or each frame's time, s (as many as images, increasing); wins over fps. */
  timestamps?: readonly number[];
}

export function isImageSequence(input: unknown): input is ImageSequence {
  return typeof input === 'object' && input !== null && !(input instanceof Blob) && !(input instanceof ArrayBuffer) && Array.isArray((input as ImageSequence).images);
}

/** One picture of the source, drawn on demand; close() frees it. */
export interface SourceFrame {
  timestamp: number;
  duration: number;
  draw(context: OffscreenCanvasRenderingContext2D, width: number, height: number): void;
  close(): void;
}

export interface FrameSource {
  /** The pictures' size, pixels. */
  readonly width: number;
  readonly height: number;
  /** Frames in the source (null when the container does not say). */
  readonly total: number | null;
  /**
   * The frames in order. `decode(index)` false lets a source skip the picture of a frame that only
   * needs its time (a shard's frames before its range): an image sequence then fetches nothing.
   */
  frames(decode: (index: number) => boolean): AsyncGenerator<SourceFrame | { timestamp: number; duration: number; skipped: true }>;
  dispose(): void;
}

/** The fps a sequence without one is played at. */
export const DEFAULT_SEQUENCE_FPS = 30;

/** A video file through mediabunny (the container and WebCodecs' VideoDecoder). */
export async function videoFrameSource(input: Blob | ArrayBuffer | string, maxFrames: number): Promise<FrameSource> {
  const mb = await import('mediabunny');
  const source = typeof input === 'string' ? new mb.UrlSource(input) : input instanceof Blob ? new mb.BlobSource(input) : new mb.BufferSource(input);
  const file = new mb.Input({ source, formats: mb.ALL_FORMATS });
  try {
    let track: InputVideoTrack | null;
    try {
      track = await file.getPrimaryVideoTrack();
    } catch (error) {
      throw new Error(`The input could not be read as a video: ${(error as Error).message}`);
    }
    if (track === null) throw new Error('The input has no video track');
    if (!(await track.canDecode())) throw new Error(`This browser cannot decode the input's ${track.codec ?? 'unknown'} video`);
    const stats = await track.computePacketStats().catch(() => null);
    const video = track;
    return {
      width: video.displayWidth,
      height: video.displayHeight,
      total: stats ? Math.min(stats.packetCount, maxFrames) : Number.isFinite(maxFrames) ? maxFrames : null,
      async *frames() {
        // every frame is decoded (its time and order come out of the decoder): a skipped frame's costs
        // a decode, far less than rendering it
        for await (const sample of new mb.VideoSampleSink(video).samples()) {
          yield {
            timestamp: sample.timestamp,
            duration: sample.duration > 0 ? sample.duration : 0,
            draw: (context, width, height) => sample.draw(context, 0, 0, width, height),
            close: () => sample.close(),
          };
        }
      },
      dispose: () => file.dispose(),
    };
  } catch (error) {
    file.dispose();
    throw error;
  }
}

async function decodeImage(image: Blob | string, index: number): Promise<ImageBitmap> {
  let blob: Blob;
  if (typeof image === 'string') {
    let response: Response;
    try {
      response = await fetch(image);
    } catch (error) {
      throw new Error(`frame ${index} (${image.slice(0, 120)}) could not be fetched: ${(error as Error).message}`);
    }
    if (!response.ok) throw new Error(`frame ${index} (${image.slice(0, 120)}) could not be fetched: ${response.status}`);
    blob = await response.blob();
  } else {
    blob = image;
  }
  try {
    return await createImageBitmap(blob);
  } catch (error) {
    throw new Error(`frame ${index} is not an image the browser decodes (${(error as Error).message})`);
  }
}

/** A checked sequence's times: as given, or frame / fps. Throws a RangeError naming what is wrong. */
export function sequenceTimes(sequence: ImageSequence, count: number): number[] {
  if (sequence.timestamps !== undefined) {
    const times = sequence.timestamps;
    if (times.length < count) throw new RangeError(`${times.length} timestamps for ${count} images: one per image is needed`);
    for (let i = 0; i < count; i++) {
      if (!Number.isFinite(times[i])) throw new RangeError(`timestamp ${i} (${String(times[i])}) is not a number of seconds`);
      if (i > 0 && !(times[i] > times[i - 1])) throw new RangeError(`timestamp ${i} (${times[i]} s) does not come after the one before (${times[i - 1]} s)`);
    }
    return times.slice(0, count);
  }
  const fps = sequence.fps ?? DEFAULT_SEQUENCE_FPS;
  if (!(Number.isFinite(fps) && fps > 0 && fps <= 1000)) throw new RangeError(`fps ${String(sequence.fps)} must be frames per second in (0, 1000]`);
  return Array.from({ length: count }, (_, i) => i / fps);
}

/**
 * A sequence of images. The first sets the size; a later one of another size is drawn stretched
 * to it, with a warning. The next image is fetched and decoded while the current one renders.
 */
export async function imageFrameSource(sequence: ImageSequence, maxFrames: number, warn: (message: string) => void): Promise<FrameSource> {
  const images = sequence.images;
  const count = Math.min(images.length, maxFrames);
  if (count === 0) throw new Error('The image sequence has no images');
  const times = sequenceTimes(sequence, count);
  // the first image sets the size; it is the first frame's picture unless that frame is skipped
  let first: ImageBitmap | null = await decodeImage(images[0], 0);
  const { width, height } = first;
  let next: Promise<ImageBitmap> | null = null;
  return {
    width,
    height,
    total: count,
    async *frames(decode) {
      let warned = false;
      for (let i = 0; i < count; i++) {
        const duration = i + 1 < count ? times[i + 1] - times[i] : i > 0 ? times[i] - times[i - 1] : 1 / DEFAULT_SEQUENCE_FPS;
        if (!decode(i)) {
          yield { timestamp: times[i], duration, skipped: true };
          continue;
        }
        const bitmap = i === 0 && first ? first : await (next ?? decodeImage(images[i], i));
        if (bitmap === first) first = null;
        // the next one decodes while this one renders (a failure is thrown when it is reached)
        next = i + 1 < count && decode(i + 1) ? decodeImage(images[i + 1], i + 1) : null;
        next?.catch(() => {});
        if ((bitmap.width !== width || bitmap.height !== height) && !warned) {
          warned = true;
          warn(`frame ${i} is ${bitmap.width}×${bitmap.height}, the first ${width}×${height}: drawn stretched to the first's size`);
        }
        yield {
          timestamp: times[i],
          duration,
          draw: (context, w, h) => context.drawImage(bitmap, 0, 0, w, h),
          close: () => bitmap.close(),
        };
      }
    },
    dispose: () => {
      first?.close();
      void next?.then((b) => b.close(), () => {});
      next = null;
    },
  };
}
