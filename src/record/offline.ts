/**
 * Frame-exact offline rendering: every frame of a video or an image sequence through the
 * windshield, at a chosen size, the simulation stepped by exactly the time between the frames, as
 * fast as the machine renders (not in real time), encoded to WebM or MP4 and/or handed over as
 * images; optionally with ground truth per frame, seen by the eye or by one or more cameras
 * behind the glass (camera.ts), for a whole clip or a range of its frames (a shard).
 *
 * Decoding a video: mediabunny's demuxer reads the container (MP4, WebM, MOV, MKV…) and its
 * VideoSampleSink decodes packet by packet with WebCodecs' VideoDecoder (frameSource.ts). That
 * yields each coded frame exactly once, in presentation order, with its own timestamp and duration;
 * seeking a <video> element frame by frame is not exact.
 */
import {
  CanvasTexture,
  LinearFilter,
  LinearMipmapLinearFilter,
  NearestFilter,
  RGBAFormat,
  SRGBColorSpace,
  UnsignedByteType,
  Vector3,
  WebGLRenderTarget,
  WebGLRenderer,
  type Texture,
} from 'three';
import type { BackgroundSource } from '../background/types';
import {
  LensDistortion,
  WindshieldRenderer,
  cameraLook,
  cameraMount,
  defaultMicroDropletUrl,
  distort,
  distortionMap,
  focalPixels,
  hasDistortion,
  loadMicroDropletTexture,
  pinholeFov,
  remapNearest,
  resolveCamera,
  type CameraModel,
  type CameraPresetName,
  type DistortionMap,
  type WindshieldSim,
  type WiperView,
} from '../render';
import { DropPool, createSimulation, surfacePoint, type Simulation, type Vec3 } from '../sim';
import { imageFrameSource, isImageSequence, videoFrameSource, type FrameSource, type ImageSequence } from './frameSource';
import { instanceImage, instanceOf, MAX_INSTANCE } from './instances';
import { FileParts } from '../widget/fileParts';
import { defaultBitrate, type RecordCodec, type RecordFormat } from '../widget/recorder';
import { offlineFrameSize, resolveScene, type OfflineScene, type ResolvedScene } from './scene';

export interface OfflineRenderOptions {
  /** The video (a File/Blob, an ArrayBuffer, or a URL fetched with range requests), or an image sequence. */
  input: Blob | ArrayBuffer | string | ImageSequence;
  scene?: OfflineScene;
  /** Output size, pixels (16…4096, even numbers unless `video` is false); default the input's. */
  width?: number;
  height?: number;
  /** Simulated seconds of rain before the first frame (the glass is wet from frame 0). Default 5. */
  warmup?: number;
  /**
   * The most seconds simulated between two frames (default 10, at most 600): a longer gap in the
   * input's frame times (a cut, a pause, a damaged file) rains for this long only, with a warning.
   */
  maxGap?: number;
  format?: RecordFormat;
  codec?: RecordCodec;
  /** Bits per second of the output; default ~0.2 bit per pixel per frame. */
  bitrate?: number;
  /** Render only the first this many frames (default all). */
  maxFrames?: number;
  /**
   * Render only frames start ≤ index < end (a shard of a clip): the frames before are simulated and
   * their trails laid as in a whole run, without drawing, so each frame of the range is the same
   * as the whole run's. Default every frame.
   */
  range?: { start: number; end?: number };
  /** Also compute ground truth per frame (given to onFrame). */
  groundTruth?: boolean;
  /** Give each frame's picture (RGBA8, rows from the top) to onFrame as `image`. Default false. */
  images?: boolean;
  /** Encode the frames to a video (per camera). Default true. */
  video?: boolean;
  /**
   * Time the renderer's passes one by one after the first frame (WindshieldRenderer.profile, into
   * the result's `profile`). For benchmarks: the extra passes advance the trails, so the frames
   * after it differ from a run without.
   */
  profile?: boolean;
  /**
   * See through a camera behind the glass (camera.ts: a preset, 'dashcam' or 'adas', and/or its
   * fields) instead of the eye: its field of view, its mount, its focus and lens distortion. The
   * picture is then that camera's own image. Default the eye (the scene's fov).
   */
  camera?: Partial<CameraModel> & { preset?: CameraPresetName };
  /**
   * The cameras of a rig (a stereo pair, …), each the camera above moved across by `across` m and
   * up by `up` (a share of the glass's height): the same glass, the same drops, ground truth per
   * camera. Default one camera, not moved. Needs `camera`.
   */
  rig?: readonly { across?: number; up?: number }[];
  /** URL of the micro-droplet map (default the package's); null for none. */
  microDropletUrl?: string | null;
  /** Called after each frame with its ground truth (when asked for); awaited (backpressure). */
  onFrame?: (frame: OfflineFrame) => void | Promise<void>;
  onProgress?: (progress: OfflineProgress) => void;
  /** Aborting cancels the render: the promise rejects with an AbortError, nothing is kept. */
  signal?: AbortSignal;
  /** Called with each warning (a bad scene entry, a shortened gap); default the console. */
  onWarning?: (message: string) => void;
}

export interface OfflineProgress {
  /** Frames rendered and encoded. */
  done: number;
  /** Frames in the input (from its packet count; null until known). */
  total: number | null;
  /** Frames per second so far (after the first frame, which includes start-up and warm-up). */
  fps: number;
  /** Estimated seconds left (NaN while unknown). */
  remaining: number;
  /** Seconds since the render began. */
  elapsed: number;
}

/** One drop of a frame's ground truth, in output pixels (origin top left, y down) and glass units. */
export interface DropRecord {
  id: number;
  /** Centre of the contact area on the glass, output pixels. */
  x: number;
  y: number;
  /** Centre on the glass, mm: u across from the centre line, v up the slope from the bottom edge. */
  glassMm: [number, number];
  /** Contact radius, output pixels (across the glass at the drop) and mm. */
  radiusPx: number;
  radiusMm: number;
  /** Velocity along the glass (u across, v up the slope), mm/s, and on screen, px/s. */
  velocityMm: [number, number];
  velocityPx: [number, number];
  /** Held by contact-angle hysteresis. */
  pinned: boolean;
  /** Carried by the wiper blade. */
  wiped: boolean;
  /** Volume, µL (mm³). */
  volumeUl: number;
  /** The drop's value in the instance image (instances.ts instanceOf). */
  instance: number;
}

export interface GroundTruth {
  /** The same frame through dry glass (no drops, no micro-droplets), RGBA8, rows from the top. */
  clean: Uint8Array;
  /** The rained frame as encoded, RGBA8, rows from the top. */
  rained: Uint8Array;
  /** Drop coverage 0…1 per pixel (antialiased edges), rows from the top. */
  coverage: Float32Array;
  /** Water thickness over the glass, mm, per pixel. */
  thickness: Float32Array;
  /** Drop surface normal along the glass tangents (u across, v up the slope), 2 per pixel; the normal's glass-normal part is √(1 − u² − v²). */
  normal: Float32Array;
  /** Micro-droplet (trail) density 0…1 per pixel: 1 covered by micro-droplets, 0 wiped or swept clean by a drop. */
  density: Float32Array;
  /** Which drop each pixel shows: its `instance`, where the mask (coverage ≥ 0.5) is; 0 elsewhere. */
  instance: Uint16Array;
  /** The drops whose centre is in view, and those whose footprint shows in `instance`. */
  drops: DropRecord[];
}

export interface OfflineFrame {
  index: number;
  /** The camera of the rig this frame is from (0 with one camera or the eye). */
  camera: number;
  /** Presentation time of the frame, s (the input's). */
  timestamp: number;
  duration: number;
  width: number;
  height: number;
  groundTruth: GroundTruth | null;
  /** The frame as encoded, RGBA8, rows from the top (with `images` or ground truth); else null. */
  image: Uint8Array | null;
}

export interface OfflineResult {
  /** The first camera's video (null with `video: false`); `videos` holds every camera's. */
  video: Blob | null;
  videos: Blob[];
  mimeType: string;
  /** Frames rendered (per camera). */
  frames: number;
  /** The first frame's index (the range's start). */
  firstFrame: number;
  /** The camera model in force (null: the eye). */
  camera: CameraModel | null;
  /** Each output frame's timestamp, s (the input's). */
  timestamps: number[];
  width: number;
  height: number;
  /** Seconds the whole render took (start-up, warm-up and shader compiles included). */
  seconds: number;
  /** Frames per second after the first frame (the steady speed). */
  fps: number;
  scene: ResolvedScene;
  /** What the render itself reported (gaps between frames shortened to maxGap); the scene's own are in scene.warnings. */
  warnings: string[];
  /** Where the time of the rendered frames went, seconds in all (the warm-up and skipped frames left out). */
  timings: OfflineTimings;
  /** The first camera's passes, ms each (with `profile`). */
  profile: Record<string, number> | null;
}

/** Seconds spent, over a render's frames, in each of its stages. */
export interface OfflineTimings {
  /** Waiting for the next picture and drawing it into the background texture. */
  decode: number;
  /** Stepping the simulation to the frame. */
  simulation: number;
  /** The renderer's passes (the view, through the lens), to the last pixel. */
  passes: number;
  /** Reading the frames back from the GPU (and onto the encoder's canvas, where it is not the renderer's). */
  readback: number;
  /** The ground truth's passes and read-backs, and the drop list. */
  groundTruth: number;
  /** Handing frames to the video encoder (its queue's wait included). */
  encode: number;
  /** The caller's onFrame (writing files: PNG encoding). */
  onFrame: number;
}

/** A background whose texture is a 2D canvas that the caller draws each decoded frame into. */
class FrameBackground implements BackgroundSource {
  readonly texture: CanvasTexture<OffscreenCanvas>;
  readonly context: OffscreenCanvasRenderingContext2D;
  readonly aspect: number;
  ready = false;

  constructor(width: number, height: number) {
    const canvas = new OffscreenCanvas(width, height);
    this.context = canvas.getContext('2d', { alpha: false })!;
    this.texture = new CanvasTexture(canvas);
    this.texture.colorSpace = SRGBColorSpace;
    this.texture.minFilter = LinearMipmapLinearFilter;
    this.texture.magFilter = LinearFilter;
    this.texture.generateMipmaps = true;
    this.aspect = width / height;
  }

  update(): void {}

  show(): void {
    this.texture.needsUpdate = true;
    this.ready = true;
  }

  dispose(): void {
    this.texture.dispose();
  }
}

/** The wiper as the dry twin sees it: the same blade, but the twin never takes its sweep. */
class BorrowedWiper implements WiperView {
  constructor(private readonly wiper: WiperView) {}
  get pivotU(): number {
    return this.wiper.pivotU;
  }
  get pivotV(): number {
    return this.wiper.pivotV;
  }
  get innerRadius(): number {
    return this.wiper.innerRadius;
  }
  get outerRadius(): number {
    return this.wiper.outerRadius;
  }
  get angle(): number {
    return this.wiper.angle;
  }
  readonly sweptFrom = NaN;
  readonly sweptTo = NaN;
  consumeSweep(): void {}
}

function abortError(): Error {
  return new DOMException('The render was cancelled', 'AbortError');
}

/** The most seconds simulated between two frames unless `maxGap` says otherwise. */
export const DEFAULT_MAX_GAP = 10;
/** The largest `maxGap` (and `warmup`) accepted, s. */
export const MAX_SIMULATED_GAP = 600;
/** Slices of simulation (each at most maxFrameDelta) between two yields to the event loop. */
const SLICES_PER_YIELD = 5;

/**
 * Resolves in a later task, so that input, a Cancel click and the abort it sends run in between
 * (a message, not a timer: timers of a hidden tab are throttled to one a second).
 */
export function yieldToEventLoop(): Promise<void> {
  if (typeof MessageChannel !== 'function') return new Promise((done) => setTimeout(done, 0));
  return new Promise((done) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      done();
    };
    channel.port2.postMessage(null);
  });
}

/** What stepping needs of the simulation: its update and the clamps that update applies. */
export interface SteppedSimulation {
  readonly params: { readonly maxFrameDelta: number; readonly maxSubsteps: number; readonly timeStep: number };
  update(frameSeconds: number): number;
}

/**
 * Steps `sim` by `seconds` exactly, in slices within the update's clamps (maxFrameDelta,
 * maxSubsteps × timeStep), yielding to the event loop every few slices; rejects with an
 * AbortError as soon as `signal` is aborted (read before every slice), the steps so far kept.
 * A bad or negative `seconds` steps nothing. Resolves with the time simulated (steps × step).
 */
export async function advanceSimulation(sim: SteppedSimulation, seconds: number, signal?: AbortSignal, yieldNow: () => Promise<void> = yieldToEventLoop): Promise<number> {
  const slice = Math.min(sim.params.maxFrameDelta, sim.params.maxSubsteps * sim.params.timeStep) * 0.999;
  let left = Number.isFinite(seconds) ? seconds : 0;
  let simulated = 0;
  let slices = 0;
  while (left > 1e-12) {
    if (signal?.aborted) throw abortError();
    const dt = Math.min(left, slice);
    simulated += sim.update(dt) * sim.params.timeStep;
    left -= dt;
    if (++slices % SLICES_PER_YIELD === 0 && left > 1e-12) await yieldNow();
  }
  if (signal?.aborted) throw abortError();
  return simulated;
}

/**
 * The simulation's clock across the frames of a video: each frame steps it by the time since the
 * previous frame, a gap above `maxGap` shortened to `maxGap` (reported the first time; `finish()`
 * counts the rest), so that a frame at 100,000 s costs as much as one at 10 s; a step yields to
 * the event loop and reads the abort signal as it goes (advanceSimulation).
 */
export class FrameClock {
  /** Gaps shortened so far. */
  shortened = 0;
  private last = NaN;

  constructor(
    private readonly sim: SteppedSimulation,
    private readonly options: { maxGap: number; signal?: AbortSignal; warn: (message: string) => void; yieldNow?: () => Promise<void> },
  ) {}

  /** Simulates `seconds` of rain before the first frame, calling `render` every 0.1 s of it (the trails build up). */
  async warmup(seconds: number, render: (simulated: number) => void): Promise<void> {
    if (!(seconds > 0)) return;
    const frames = Math.ceil(seconds / 0.1);
    for (let k = 0; k < frames; k++) {
      render(await advanceSimulation(this.sim, seconds / frames, this.options.signal, this.options.yieldNow));
      if (k % SLICES_PER_YIELD === SLICES_PER_YIELD - 1) await (this.options.yieldNow ?? yieldToEventLoop)();
    }
  }

  /** Steps to frame `index` at `timestamp` (s; the first frame steps nothing); resolves with the time simulated. */
  async toFrame(index: number, timestamp: number): Promise<number> {
    const previous = this.last;
    if (Number.isFinite(timestamp)) this.last = timestamp;
    if (index === 0 || !Number.isFinite(previous) || !Number.isFinite(timestamp)) return advanceSimulation(this.sim, 0, this.options.signal);
    const gap = timestamp - previous;
    const { maxGap } = this.options;
    if (gap > maxGap) {
      if (this.shortened++ === 0) {
        this.options.warn(`frame ${index} at ${round(timestamp)} s comes ${round(gap)} s after the previous one; the rain of a gap is simulated for at most ${maxGap} s (maxGap), so this one was shortened to ${maxGap} s`);
      }
    }
    return advanceSimulation(this.sim, Math.min(gap, maxGap), this.options.signal, this.options.yieldNow);
  }

  /** After the last frame: the count of the gaps shortened after the first (none: nothing said). */
  finish(): void {
    if (this.shortened > 1) this.options.warn(`${this.shortened} gaps between frames were longer than ${this.options.maxGap} s (maxGap); each was simulated as ${this.options.maxGap} s`);
  }
}

function round(seconds: number): string {
  return String(Number(seconds.toFixed(3)));
}

const point: Vec3 = { x: 0, y: 0, z: 0 };

/**
 * Where a camera's output pixels come from: the pinhole render's pixels (width × height) and, with
 * lens distortion, the map from them to the output.
 */
export interface OutputGeometry {
  /** The output, pixels. */
  width: number;
  height: number;
  /** The pinhole render, pixels (the output's without distortion). */
  renderWidth: number;
  renderHeight: number;
  distortion: DistortionMap | null;
  /** The model the distortion is of (with `distortion`). */
  model: CameraModel | null;
}

const distorted = { x: 0, y: 0 };

/** Glass point (u, v) in output pixels (top-left origin) into `out`; false behind the camera. */
function project(view: WindshieldRenderer, sim: Simulation, u: number, v: number, geometry: OutputGeometry, out: Vector3): boolean {
  surfacePoint(sim.glass, u, v, point);
  out.set(point.x, point.y, point.z).project(view.camera);
  if (!(out.z > -1 && out.z < 1)) return false;
  const { distortion, model } = geometry;
  if (distortion === null || model === null) {
    out.set(((out.x + 1) / 2) * geometry.width, ((1 - out.y) / 2) * geometry.height, out.z);
    return true;
  }
  // the pinhole image point, in focal lengths, through the lens's distortion
  const f = focalPixels(model, geometry.width);
  distort(model, (out.x * geometry.renderWidth) / 2 / f, (out.y * geometry.renderHeight) / 2 / f, distorted);
  out.set(geometry.width / 2 + distorted.x * f, geometry.height / 2 - distorted.y * f, out.z);
  return true;
}

/**
 * The drops of this frame whose centre is in view, and those at the drop-buffer `places` (the
 * instance pass saw them) whatever their centre: every instance in the image has its record.
 */
export function visibleDrops(view: WindshieldRenderer, sim: Simulation, width: number, height: number, geometry?: OutputGeometry, places?: ReadonlySet<number>): DropRecord[] {
  const shape = geometry ?? { width, height, renderWidth: width, renderHeight: height, distortion: null, model: null };
  const pool = sim.pool;
  const centre = new Vector3();
  const edge = new Vector3();
  const ahead = new Vector3();
  const drops: DropRecord[] = [];
  const eps = 1e-3; // s: velocity on screen by a short step along it
  const round = (x: number, digits: number): number => Number(x.toFixed(digits));
  // the drop buffer's places skip the drops the blade carries (DropBuffer.update)
  for (let i = 0, place = 0; i < pool.count; i++) {
    const drawnAt = pool.wiped[i] === 1 ? -1 : place++;
    const u = pool.posU[i];
    const v = pool.posV[i];
    const seen = drawnAt >= 0 && places?.has(drawnAt) === true;
    if (!project(view, sim, u, v, shape, centre) && !seen) continue;
    if (!seen && (centre.x < 0 || centre.y < 0 || centre.x >= width || centre.y >= height)) continue;
    const r = pool.radius[i];
    // radius on screen: across the glass (u), where the view foreshortens least
    project(view, sim, u + r, v, shape, edge);
    const radiusPx = Math.hypot(edge.x - centre.x, edge.y - centre.y);
    project(view, sim, u + pool.velU[i] * eps, v + pool.velV[i] * eps, shape, ahead);
    drops.push({
      id: pool.id[i],
      x: round(centre.x, 2),
      y: round(centre.y, 2),
      glassMm: [round(u * 1000, 3), round(v * 1000, 3)],
      radiusPx: round(radiusPx, 3),
      radiusMm: round(r * 1000, 4),
      velocityMm: [round(pool.velU[i] * 1000, 3), round(pool.velV[i] * 1000, 3)],
      velocityPx: [round((ahead.x - centre.x) / eps, 2), round((ahead.y - centre.y) / eps, 2)],
      pinned: pool.pinned[i] === 1,
      wiped: pool.wiped[i] === 1,
      volumeUl: round(pool.volume[i] * 1e9, 5),
      instance: instanceOf(pool.id[i]),
    });
  }
  return drops;
}

/** Rows of a width × height image of `channels` values, read bottom-up (GL), returned top-down. */
function flipRows<T extends Uint8Array | Float32Array>(data: T, width: number, height: number, channels: number): T {
  const row = width * channels;
  const out = new (data.constructor as new (n: number) => T)(data.length);
  for (let y = 0; y < height; y++) out.set(data.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  return out;
}

const OPTION_NAMES = [
  'input', 'scene', 'width', 'height', 'warmup', 'maxGap', 'format', 'codec', 'bitrate', 'maxFrames', 'range',
  'groundTruth', 'images', 'video', 'profile', 'camera', 'rig', 'microDropletUrl', 'onFrame', 'onProgress', 'signal', 'onWarning',
] as const;

/**
 * The options read once into a plain object, so that a getter or Proxy trap that throws is named in
 * the rejection (and read once, not again mid-render); the scene itself is read by resolveScene,
 * which leaves bad entries out.
 */
function readOptions(given: OfflineRenderOptions): OfflineRenderOptions {
  if (typeof given !== 'object' || given === null) throw new TypeError(`renderOffline needs an options object with an input, not ${given === null ? 'null' : typeof given}`);
  const copy: Record<string, unknown> = {};
  for (const name of OPTION_NAMES) {
    try {
      const value = (given as unknown as Record<string, unknown>)[name];
      if (value !== undefined) copy[name] = value;
    } catch (error) {
      const why = error instanceof Error ? error.message : String(error);
      throw new TypeError(`renderOffline options.${name} could not be read (${why.slice(0, 120)})`);
    }
  }
  return copy as unknown as OfflineRenderOptions;
}

const SCRATCH = { type: UnsignedByteType, format: RGBAFormat, minFilter: NearestFilter, magFilter: NearestFilter, depthBuffer: true, generateMipmaps: false } as const;

/**
 * One camera of the render (the eye, or one camera of a rig): its view of the simulation, the dry
 * twin its clean frames come from, the targets it draws through and the canvas it encodes from.
 * A lone undistorted camera draws straight to the renderer's canvas and encodes it; otherwise each
 * frame is drawn into a target (through the distortion pass), read back and put on a 2D canvas of
 * its own.
 */
class CameraView {
  readonly view: WindshieldRenderer;
  readonly dry: WindshieldRenderer | null = null;
  readonly canvas: OffscreenCanvas;
  private readonly context: OffscreenCanvasRenderingContext2D | null = null;
  private readonly lens: LensDistortion | null = null;
  /** The pinhole render (not direct). */
  private readonly pinhole: WebGLRenderTarget | null = null;
  /** The distorted output (with distortion). */
  private readonly output: WebGLRenderTarget | null = null;
  /** What the ground-truth passes draw into, the render's size. */
  private readonly scratch: WebGLRenderTarget | null = null;
  private readonly rgba: Uint8Array;
  private readonly renderRgba: Uint8Array;
  private readonly sync = new Uint8Array(4);

  constructor(
    private readonly renderer: WebGLRenderer,
    private readonly sim: Simulation,
    readonly geometry: OutputGeometry,
    background: BackgroundSource,
    make: (sim: WindshieldSim, dry: boolean) => WindshieldRenderer,
    readonly direct: boolean,
    groundTruth: boolean,
  ) {
    const { width, height, renderWidth, renderHeight } = geometry;
    this.view = make(sim, false);
    // a camera's own exposure smears the moving drops, not the look's share of the frame
    if (geometry.model) this.view.exposureTime = geometry.model.exposureTime;
    this.view.setSize(renderWidth, renderHeight);
    this.view.setBackground(background);
    if (groundTruth) {
      const drySim: WindshieldSim = { pool: new DropPool(1), glass: sim.glass, wiper: new BorrowedWiper(sim.wiper), mist: { coverageRate: 0 } };
      this.dry = make(drySim, true);
      this.dry.setSize(renderWidth, renderHeight);
      this.dry.setBackground(background);
      this.scratch = new WebGLRenderTarget(renderWidth, renderHeight, SCRATCH);
    }
    this.rgba = new Uint8Array(width * height * 4);
    this.renderRgba = new Uint8Array(renderWidth * renderHeight * 4);
    if (direct) {
      this.canvas = renderer.domElement as unknown as OffscreenCanvas;
      return;
    }
    this.pinhole = new WebGLRenderTarget(renderWidth, renderHeight, { ...SCRATCH, minFilter: LinearFilter, magFilter: LinearFilter });
    if (geometry.distortion) {
      this.lens = new LensDistortion(geometry.distortion);
      this.output = new WebGLRenderTarget(width, height, SCRATCH);
    }
    this.canvas = new OffscreenCanvas(width, height);
    this.context = this.canvas.getContext('2d', { alpha: false })!;
  }

  /** Draws `shade` (a view's render) to the output pixels: the canvas, or the targets and back. */
  private draw(shade: () => void): void {
    const renderer = this.renderer;
    if (this.direct) {
      renderer.setRenderTarget(null);
      shade();
      return;
    }
    renderer.setRenderTarget(this.pinhole);
    shade();
    if (this.lens && this.output) {
      renderer.setRenderTarget(this.output);
      this.lens.render(renderer, this.pinhole!.texture);
    }
    renderer.setRenderTarget(null);
  }

  /** Reads `target` (null: the canvas) into `buffer`: bytes, or floats from a float or half-float target. */
  private read(target: WebGLRenderTarget | null, width: number, height: number, buffer: Uint8Array | Float32Array): void {
    const gl = this.renderer.getContext();
    this.renderer.setRenderTarget(target);
    gl.readPixels(0, 0, width, height, gl.RGBA, buffer instanceof Float32Array ? gl.FLOAT : gl.UNSIGNED_BYTE, buffer);
    this.renderer.setRenderTarget(null);
  }

  /** The output pixels just drawn, RGBA8, rows from the top (a new array). */
  private readOutput(): Uint8Array {
    const { width, height } = this.geometry;
    this.read(this.direct ? null : (this.output ?? this.pinhole), width, height, this.rgba);
    return flipRows(this.rgba, width, height, 4);
  }

  /**
   * Renders the frame after `dt` s and puts it where the encoder reads it; returns its pixels when
   * `keep` (or when they had to be read anyway). Adds its seconds to `timings`.
   */
  shade(dt: number, keep: boolean, timings: OfflineTimings): Uint8Array | null {
    const t0 = performance.now();
    this.draw(() => this.view.render(dt));
    // the GPU's work finished here (a one-pixel read waits for every command before it), so that
    // the passes' time is not counted as the read-back's
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.sync);
    const t1 = performance.now();
    timings.passes += (t1 - t0) / 1000;
    let pixels: Uint8Array | null = null;
    if (!this.direct) {
      pixels = this.readOutput();
      const { width, height } = this.geometry;
      this.context!.putImageData(new ImageData(new Uint8ClampedArray(pixels.buffer as ArrayBuffer), width, height), 0, 0);
    } else if (keep) {
      pixels = this.readOutput();
    }
    timings.readback += (performance.now() - t1) / 1000;
    return pixels;
  }

  /** A render-size target's pixels, rows from the top, through the distortion (nearest) when there is one. */
  private readScratch<T extends Uint8Array | Float32Array>(target: WebGLRenderTarget, buffer: T, channels: number): T {
    const { renderWidth, renderHeight, distortion } = this.geometry;
    this.read(target, renderWidth, renderHeight, buffer);
    const rows = flipRows(buffer, renderWidth, renderHeight, channels);
    return distortion ? remapNearest(distortion, rows, channels) : rows;
  }

  /** The ground truth of the frame just shaded (`rained` its pixels). */
  groundTruth(rained: Uint8Array, dt: number, warn: (message: string) => void): GroundTruth {
    const renderer = this.renderer;
    const view = this.view;
    const { width, height, renderWidth, renderHeight } = this.geometry;
    const n = width * height;
    // the drop normal map (normal, thickness, coverage) of the drops just drawn
    view.dropNormals.render(renderer, view.camera);
    const map = this.readScratch(view.dropNormals.target, new Float32Array(renderWidth * renderHeight * 4), 4);
    const normals = new Float32Array(2 * n);
    const thickness = new Float32Array(n);
    const coverage = new Float32Array(n);
    for (let p = 0; p < n; p++) {
      const a = map[4 * p + 3];
      coverage[p] = Math.min(1, Math.max(0, a));
      normals[2 * p] = a > 0 ? map[4 * p] : 0;
      normals[2 * p + 1] = a > 0 ? map[4 * p + 1] : 0;
      thickness[p] = a > 0 ? Math.max(0, map[4 * p + 2]) : 0;
    }
    // which drop each texel belongs to: the drop buffer's places, mapped to the drops' ids
    const ids = this.readScratch(view.dropNormals.renderIds(renderer, view.camera), this.renderRgba, 4);
    const pool = this.sim.pool;
    const drawn = new Int32Array(pool.count);
    let places = 0;
    for (let i = 0; i < pool.count; i++) if (pool.wiped[i] !== 1) drawn[places++] = pool.id[i];
    const instances = instanceImage(ids, width, height, drawn.subarray(0, places), coverage);
    // the trail density, as the 'trail' debug view shows it (nothing advances: dt = 0)
    const look = view.settings.debugView;
    view.settings.debugView = 'trail';
    renderer.setRenderTarget(this.scratch);
    view.render(0);
    view.settings.debugView = look;
    const trail = this.readScratch(this.scratch!, this.renderRgba, 4);
    const density = new Float32Array(n);
    for (let p = 0; p < n; p++) density[p] = trail[4 * p] / 255;
    // the dry twin: the same picture, camera and wiper, no water, through the same lens
    this.draw(() => this.dry!.render(dt));
    const clean = this.readOutput();
    const drops = visibleDrops(view, this.sim, width, height, this.geometry, instances.places);
    const numbers = new Set<number>();
    for (const d of drops) {
      if (numbers.has(d.instance)) warn(`two drops alive in one frame share instance number ${d.instance} (more than ${MAX_INSTANCE} drops were born in between); instance.png cannot tell them apart`);
      numbers.add(d.instance);
    }
    return { clean, rained, coverage, thickness, normal: normals, density, instance: instances.image, drops };
  }

  /** The trail passes of a frame not drawn (a shard's frames before its range; the warm-up). */
  advance(dt: number): void {
    this.view.updateTrail(dt);
  }

  dispose(): void {
    this.view.dispose();
    this.dry?.dispose();
    this.lens?.dispose();
    this.pinhole?.dispose();
    this.output?.dispose();
    this.scratch?.dispose();
  }
}

/** The output geometry of a camera model (or the eye) at `width` × `height`. */
function outputGeometry(model: CameraModel | null, width: number, height: number, warn: (message: string) => void): OutputGeometry {
  if (model === null || !hasDistortion(model)) return { width, height, renderWidth: width, renderHeight: height, distortion: null, model };
  const distortion = distortionMap(model, width, height);
  if (distortion.renderWidth === 4096 || distortion.renderHeight === 4096) warn(`the distortion reaches beyond a ${4096}-pixel pinhole render: the output's edge shows black`);
  return { width, height, renderWidth: distortion.renderWidth, renderHeight: distortion.renderHeight, distortion, model };
}

/**
 * Renders `options.input` through the windshield. Resolves when every frame is done (with the
 * encoded video unless `video: false`); rejects with a clear message for an unreadable input, a
 * bad size or range, or a browser without WebCodecs, and with an AbortError when cancelled.
 */
export async function renderOffline(given: OfflineRenderOptions): Promise<OfflineResult> {
  const options = readOptions(given);
  const encode = options.video !== false;
  const sequence = isImageSequence(options.input);
  if ((!sequence && typeof VideoDecoder !== 'function') || (encode && typeof VideoEncoder !== 'function')) {
    throw new Error('Offline rendering needs WebCodecs (VideoDecoder and VideoEncoder): Chrome, Edge, Safari 16.4+ or Firefox 130+, in a secure context');
  }
  const signal = options.signal;
  if (signal?.aborted) throw abortError();
  const warn = (message: string): void => {
    try {
      if (options.onWarning) options.onWarning(message);
      else console.warn(`windshield-rain: ${message}`);
    } catch {
      console.warn(`windshield-rain: ${message}`);
    }
  };
  const maxFrames = options.maxFrames ?? Infinity;
  if (!(maxFrames >= 1)) throw new RangeError(`maxFrames ${String(options.maxFrames)} must be at least 1`);
  const mb = await import('mediabunny');
  let frames: FrameSource | null = null;
  let renderer: WebGLRenderer | null = null;
  let background: FrameBackground | null = null;
  let mist: Texture | null = null;
  const cameras: CameraView[] = [];
  const outputs: import('mediabunny').Output[] = [];
  try {
    const renderWarnings: string[] = [];
    frames = isImageSequence(options.input)
      ? await imageFrameSource(options.input, maxFrames, (message) => {
          renderWarnings.push(message);
          warn(message);
        })
      : await videoFrameSource(options.input, maxFrames);
    // the input's frames drawn at most 4096² (a 16384² video would exceed the texture size), the output sized from them
    // a video's sides are even (4:2:0 chroma); frames alone keep the input's size, odd or not
    const size = offlineFrameSize(frames.width, frames.height, options.width, options.height, encode);
    if (!size.ok) throw new RangeError(size.message);
    const { width, height, backgroundWidth, backgroundHeight } = size;
    for (const warning of size.warnings) warn(warning);
    renderWarnings.push(...size.warnings);
    const warmup = options.warmup ?? 5;
    if (!(Number.isFinite(warmup) && warmup >= 0 && warmup <= MAX_SIMULATED_GAP)) throw new RangeError(`warmup ${String(options.warmup)} must be seconds in [0, ${MAX_SIMULATED_GAP}]`);
    const maxGap = options.maxGap ?? DEFAULT_MAX_GAP;
    if (!(Number.isFinite(maxGap) && maxGap > 0 && maxGap <= MAX_SIMULATED_GAP)) throw new RangeError(`maxGap ${String(options.maxGap)} must be seconds in (0, ${MAX_SIMULATED_GAP}]`);
    const start = options.range?.start ?? 0;
    const end = Math.min(options.range?.end ?? Infinity, maxFrames);
    if (!(Number.isInteger(start) && start >= 0 && (end === Infinity || (Number.isInteger(end) && end > start)))) {
      throw new RangeError(`range ${JSON.stringify(options.range)} must be whole frames 0 ≤ start < end`);
    }
    if (frames.total !== null && start >= frames.total) throw new RangeError(`range starts at frame ${start}, but the input has ${frames.total} frames`);
    const total = frames.total === null ? (end === Infinity ? null : end - start) : Math.min(frames.total, end) - start;

    const scene = resolveScene(options.scene);
    for (const warning of scene.warnings) warn(warning);
    const sim = createSimulation(scene.params, { onWarning: warn });
    const model = options.camera === undefined ? null : resolveCamera(options.camera, warn);
    const rig = options.rig ?? [{}];
    if (!Array.isArray(rig) || rig.length < 1 || rig.length > 8) throw new RangeError('rig must list 1 to 8 cameras');
    if (model === null && rig.length > 1) throw new RangeError('a rig of cameras needs a camera model (options.camera)');
    const geometry = outputGeometry(model, width, height, warn);
    const direct = rig.length === 1 && geometry.distortion === null;

    const canvas = new OffscreenCanvas(geometry.renderWidth, geometry.renderHeight);
    renderer = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true, powerPreference: 'high-performance' });
    renderer.setPixelRatio(1);
    renderer.setSize(geometry.renderWidth, geometry.renderHeight, false);

    // the micro-droplet map is loaded before the first frame: the same inputs give the same frames
    const mistUrl = options.microDropletUrl === undefined ? defaultMicroDropletUrl() : options.microDropletUrl;
    if (mistUrl) {
      try {
        // decoded off the main thread and capped like the widget's map (MAX_MAP_SIZE)
        mist = await loadMicroDropletTexture(mistUrl);
      } catch (error) {
        const why = error instanceof Error && error.message ? ` (${error.message})` : '';
        console.warn(`windshield-rain: micro-droplet map ${mistUrl} did not load${why}; rendering without micro-droplets`);
      }
    }
    background = new FrameBackground(backgroundWidth, backgroundHeight);
    const groundTruth = options.groundTruth === true;
    // a camera's focus, field of view and mount replace the eye's
    const look = model ? { ...scene.look, ...cameraLook(model) } : scene.look;
    for (const [k, offset] of rig.entries()) {
      const mount = model ? { ...cameraMount(model), across: model.across + (offset?.across ?? 0), up: Math.min(1, Math.max(0, model.up + (offset?.up ?? 0))) } : undefined;
      const shared = renderer;
      const make = (viewed: WindshieldSim, dry: boolean): WindshieldRenderer =>
        new WindshieldRenderer(shared, viewed, {
          settings: dry ? { ...look, mist: false, debugView: 'none' } : { ...look },
          dropPass: scene.dropPass,
          microDroplets: dry ? { url: null } : mist ? { texture: mist } : { url: null },
          capacity: dry ? 1 : undefined,
          fov: model ? pinholeRenderFov(model, geometry) : scene.fov,
          mount,
        });
      cameras.push(new CameraView(renderer, sim, geometry, background, make, direct && k === 0, groundTruth));
    }

    // the encoders, one per camera
    const format = options.format === 'mp4' ? 'mp4' : 'webm';
    const bitrate = options.bitrate ?? 2 * defaultBitrate(width, height, 30);
    const files: FileParts[] = [];
    const videoSources: import('mediabunny').CanvasSource[] = [];
    if (encode) {
      const candidates: RecordCodec[] = format === 'mp4' ? ['avc', 'vp9', 'av1'] : ['vp9', 'vp8', 'av1'];
      const wanted = options.codec ? [options.codec, ...candidates] : candidates;
      const codec = await mb.getFirstEncodableVideoCodec(wanted, { width, height, bitrate });
      if (codec === null) throw new Error(`This browser encodes none of ${wanted.join(', ')} at ${width}×${height}`);
      for (const camera of cameras) {
        // the encoded bytes stream into Blob pieces (FileParts): a long render is held once, never as one
        // buffer of the whole file beside its copy (MP4 with its index at the end)
        const file = new FileParts();
        const target = new mb.StreamTarget(new WritableStream<import('mediabunny').StreamTargetChunk>({ write: (chunk) => file.write(chunk.data, chunk.position) }));
        const output = new mb.Output({ format: format === 'mp4' ? new mb.Mp4OutputFormat({ fastStart: false }) : new mb.WebMOutputFormat(), target });
        const source = new mb.CanvasSource(camera.canvas, { codec, bitrate, keyFrameInterval: 2 });
        output.addVideoTrack(source);
        await output.start();
        files.push(file);
        outputs.push(output);
        videoSources.push(source);
      }
    }

    const timestamps: number[] = [];
    const started = performance.now();
    let firstDone = started;
    const clock = new FrameClock(sim, {
      maxGap,
      signal,
      warn: (message) => {
        renderWarnings.push(message);
        warn(message);
      },
    });

    let profile: Record<string, number> | null = null;
    const timings: OfflineTimings = { decode: 0, simulation: 0, passes: 0, readback: 0, groundTruth: 0, encode: 0, onFrame: 0 };
    let index = 0;
    let done = 0;
    let waited = performance.now();
    for await (const frame of frames.frames((i) => i >= start && i < end)) {
      const arrived = performance.now();
      if (index >= end) {
        if (!('skipped' in frame)) frame.close();
        break;
      }
      try {
        if (signal?.aborted) throw abortError();
        if (index === 0) {
          // the rain of the warm-up: its trails build up, nothing is kept
          await clock.warmup(warmup, (simulated) => {
            for (const camera of cameras) camera.advance(simulated);
          });
        }
        // the time since the previous frame, at most maxGap, yielding and reading the signal as it goes
        const stepped = performance.now();
        const simulated = await clock.toFrame(index, frame.timestamp);
        if (index < start || 'skipped' in frame) {
          // a frame before the range: the glass as the whole run has it, nothing drawn
          for (const camera of cameras) camera.advance(simulated);
          continue;
        }
        let now = performance.now();
        timings.simulation += (now - stepped) / 1000;
        frame.draw(background.context, backgroundWidth, backgroundHeight);
        background.show();
        timings.decode += (arrived - waited + performance.now() - now) / 1000;
        const keep = groundTruth || options.images === true;
        for (const [k, camera] of cameras.entries()) {
          const pixels = camera.shade(simulated, keep, timings);
          now = performance.now();
          if (encode) await videoSources[k].add(frame.timestamp, frame.duration);
          const encoded = performance.now();
          timings.encode += (encoded - now) / 1000;
          const truth = groundTruth ? camera.groundTruth(pixels!, simulated, (message) => {
            renderWarnings.push(`frame ${index}: ${message}`);
            warn(`frame ${index}: ${message}`);
          }) : null;
          const truthDone = performance.now();
          timings.groundTruth += (truthDone - encoded) / 1000;
          if (options.onFrame) await options.onFrame({ index, camera: k, timestamp: frame.timestamp, duration: frame.duration, width, height, groundTruth: truth, image: keep ? pixels : null });
          timings.onFrame += (performance.now() - truthDone) / 1000;
        }
        timestamps.push(frame.timestamp);
      } finally {
        if (!('skipped' in frame)) frame.close();
        index++;
        waited = performance.now();
      }
      done++;
      if (done === 1 && options.profile === true) profile = cameras[0].view.profile(3);
      const now = performance.now();
      if (done === 1) firstDone = now;
      const elapsed = (now - started) / 1000;
      // the speed of the frames after the first (which also pays for shader compiles and the warm-up)
      const fps = done === 1 ? 1 / Math.max(elapsed, 1e-6) : (done - 1) / Math.max((now - firstDone) / 1000, 1e-6);
      options.onProgress?.({ done, total, fps, remaining: total === null ? NaN : Math.max(0, total - done) / fps, elapsed });
    }
    if (signal?.aborted) throw abortError();
    if (done === 0) throw new Error(index === 0 ? 'The input has no frames' : `The input has ${index} frames, none in the range from ${start}`);
    clock.finish();
    const videos: Blob[] = [];
    let mimeType = '';
    for (const [k, output] of outputs.entries()) {
      await output.finalize();
      mimeType = await output.getMimeType();
      videos.push(files[k].toBlob(mimeType));
    }
    const finished = performance.now();
    const seconds = (finished - started) / 1000;
    const fps = done > 1 ? (done - 1) / ((finished - firstDone) / 1000) : done / seconds;
    return { video: videos[0] ?? null, videos, mimeType, frames: done, firstFrame: start, camera: model, timestamps, width, height, seconds, fps, scene, warnings: renderWarnings, timings, profile };
  } catch (error) {
    for (const output of outputs) if (output.state !== 'finalized' && output.state !== 'canceled') await output.cancel().catch(() => {});
    throw error;
  } finally {
    frames?.dispose();
    for (const camera of cameras) camera.dispose();
    background?.dispose();
    mist?.dispose();
    renderer?.dispose();
    renderer?.forceContextLoss();
  }
}

/** The vertical field of view of a camera's pinhole render (wider than the output's with barrel distortion). */
function pinholeRenderFov(model: CameraModel, geometry: OutputGeometry): number {
  return geometry.distortion ? geometry.distortion.renderFov : pinholeFov(model, geometry.width, geometry.height);
}
