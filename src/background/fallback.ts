import type { Texture, WebGLRenderer } from 'three';
import { CanvasSource, ImageSource } from './imageSource';
import { LOADABLE_PROTOCOLS, type ErrorHandler, type LoadableSource } from './loadStatus';
import { ROAD_LIGHTINGS, type RoadLighting } from './road/layout';
import { RoadSceneSource, type RoadSceneOptions } from './roadScene';
import type { BackgroundSource } from '../render/types';
import { describeValue, errorText } from '../sim/describe';
import { VideoSource, WebcamSource } from './videoSource';

/** The kinds of background a user can pick. */
export type BackgroundKind = 'road' | 'video' | 'image' | 'webcam' | 'canvas';

/** What to show behind the glass; `url` or `file` for video and image, `canvas` for canvas. */
export interface BackgroundSpec {
  kind: BackgroundKind;
  url?: string;
  file?: Blob;
  canvas?: HTMLCanvasElement | OffscreenCanvas;
  /** The road's lighting: 'day' (default) or 'night' (see RoadSceneOptions.lighting). */
  lighting?: RoadLighting;
}

/** Options of {@link createBackground}. */
export interface CreateBackgroundOptions {
  /**
   * Called when a video, image or webcam fails and the road scene replaces it, with one or two
   * short sentences to show the user.
   */
  onError?: ErrorHandler;
  /** Options of the road scene, whether chosen or the fallback. */
  road?: RoadSceneOptions;
  /** First-frame / stall timeout of video and webcam, ms (see {@link VideoSourceOptions}). */
  timeout?: number;
}

/**
 * A background that is always something: it shows the source of a {@link BackgroundSpec} and,
 * should a video, image or webcam fail (now or later), disposes it and shows the procedural road
 * scene instead. It is itself a BackgroundSource, so the renderer calls `update()` and samples
 * `texture` (read it every frame: it changes when the source does).
 */
export class FallbackSwitch implements BackgroundSource {
  private source: BackgroundSource;
  // built once, on first need, and kept while another source is shown: switching back (or
  // falling back) to the road is then instant instead of a rebuild of its geometry and textures
  private road: RoadSceneSource | null = null;
  private failure: string | null = null;
  // bumped on every change of source, so a late failure of a replaced source is ignored
  private generation = 0;
  private disposed = false;

  constructor(
    spec: BackgroundSpec,
    private readonly options: CreateBackgroundOptions = {},
  ) {
    this.source = this.build(spec);
  }

  /** The source shown now. */
  get current(): BackgroundSource {
    return this.source;
  }

  /** True when the requested source failed and the road scene stands in for it. */
  get fellBack(): boolean {
    return this.failure !== null;
  }

  /** The last failure message, or null. */
  get error(): string | null {
    return this.failure;
  }

  get texture(): Texture {
    return this.source.texture;
  }

  get aspect(): number {
    return this.source.aspect;
  }

  get ready(): boolean {
    return this.source.ready;
  }

  get hdr(): boolean {
    return this.source.hdr === true;
  }

  /** Replaces the current source by a new one (the old one is disposed). */
  show(spec: BackgroundSpec): void {
    if (this.disposed) return;
    this.retire(this.source);
    this.failure = null;
    this.source = this.build(spec);
  }

  /**
   * Advances the source shown. Should a video, image, webcam or canvas throw here, it is replaced
   * by the road scene with one message (the road itself throwing is left to the caller).
   */
  update(renderer: WebGLRenderer, dt: number, speed: number): void {
    const source = this.source;
    if (source instanceof RoadSceneSource) {
      source.update(renderer, dt, speed);
      return;
    }
    try {
      source.update(renderer, dt, speed);
    } catch (error) {
      this.fallBack(this.generation, `The background failed while drawing: ${errorText(error)}.`);
    }
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.generation++;
    if (this.source !== this.road) this.source.dispose();
    this.road?.dispose();
    this.road = null;
  }

  /** After a WebGL context loss: the road scene (shown or kept) is drawn again on its next update. */
  invalidate(): void {
    this.road?.invalidate();
  }

  /**
   * The road scene, built on first use and kept; built again when asked for another `lighting`
   * (only build() asks, for the source that replaces the one shown).
   */
  private roadScene(lighting?: RoadLighting): RoadSceneSource {
    if (this.road !== null && lighting !== undefined && this.road.lighting !== lighting) {
      this.road.dispose();
      this.road = null;
    }
    this.road ??= new RoadSceneSource(lighting === undefined ? this.options.road : { ...this.options.road, lighting });
    return this.road;
  }

  /** Frees a source no longer shown (the road is kept for next time). */
  private retire(source: BackgroundSource): void {
    if (source !== this.road) source.dispose();
  }

  private build(spec: BackgroundSpec): BackgroundSource {
    const generation = ++this.generation;
    // failures may be reported from inside a constructor: handle them once it has returned
    const onError = (message: string): void => {
      queueMicrotask(() => this.fallBack(generation, message));
    };
    const problem = backgroundSpecProblem(spec);
    if (problem !== null) {
      onError(problem);
      return this.roadScene();
    }
    if (spec.kind === 'road') return this.roadScene(spec.lighting ?? 'day');
    try {
      return createSource(spec, { ...this.options, onError });
    } catch (error) {
      onError(`The background could not be created: ${errorText(error)}.`);
      return this.roadScene();
    }
  }

  private fallBack(generation: number, message: string): void {
    if (this.disposed || generation !== this.generation) return;
    this.generation++;
    if (!(this.source instanceof RoadSceneSource)) {
      this.retire(this.source);
      this.source = this.roadScene();
    }
    this.failure = message;
    this.options.onError?.(`${message} Showing the road scene instead.`);
  }
}

/**
 * Creates the background for `spec`, falling back to the road scene (and calling `onError`) if a
 * video, image or webcam cannot be shown.
 */
export function createBackground(spec: BackgroundSpec, options: CreateBackgroundOptions = {}): FallbackSwitch {
  return new FallbackSwitch(spec, options);
}

/**
 * Creates the bare source for `spec`, without fallback. Throws only if `spec` lacks the input its
 * kind needs; load failures go to `options.onError` and the source's `loaded`.
 */
export function createSource(
  spec: BackgroundSpec,
  options: CreateBackgroundOptions = {},
): BackgroundSource | LoadableSource {
  const problem = backgroundSpecProblem(spec);
  if (problem !== null) throw new Error(problem);
  const { onError, timeout } = options;
  switch (spec.kind) {
    case 'road':
      return new RoadSceneSource(spec.lighting === undefined ? options.road : { ...options.road, lighting: spec.lighting });
    case 'video':
      return new VideoSource((spec.file ?? spec.url)!, { onError, timeout });
    case 'image':
      return new ImageSource((spec.file ?? spec.url)!, { onError, timeout });
    case 'webcam':
      return new WebcamSource({ onError, timeout });
    case 'canvas':
      return new CanvasSource(spec.canvas!);
  }
}

const KINDS: readonly string[] = ['road', 'video', 'image', 'webcam', 'canvas'];

/**
 * What is wrong with `spec` as a {@link BackgroundSpec} (not an object, an unknown kind, a video or
 * image without a file or a non-blank address, a canvas kind without a canvas), as one sentence
 * fit to show a user; null when it can be tried.
 */
export function backgroundSpecProblem(spec: unknown): string | null {
  if (typeof spec !== 'object' || spec === null) {
    return `${spec === null || spec === undefined ? String(spec) : `A ${typeof spec}`} is not a background (a road, video, image, webcam or canvas).`;
  }
  const { kind, url, file, canvas, lighting } = spec as Record<string, unknown>;
  if (typeof kind !== 'string' || !KINDS.includes(kind)) {
    return `Unknown background kind ${kind === undefined ? '(none given)' : JSON.stringify(kind) ?? String(kind)}: use ${KINDS.join(', ')}.`;
  }
  switch (kind) {
    case 'road':
      if (lighting === undefined || ROAD_LIGHTINGS.includes(lighting as RoadLighting)) return null;
      return `The road's lighting ${describeValue(lighting)} is not one of ${ROAD_LIGHTINGS.join(', ')}.`;
    case 'video':
    case 'image':
      if (file !== undefined) {
        return file instanceof Blob ? null : `The ${kind} file given is not a file (Blob).`;
      }
      if (url === undefined || (typeof url === 'string' && url.trim() === '')) return `No ${kind} file or address was given.`;
      if (typeof url !== 'string') return `The ${kind} address is not text (got a ${typeof url}).`;
      return addressProblem(kind, url);
    case 'canvas':
      if (canvas === undefined) return 'No canvas was given.';
      return isCanvas(canvas) ? null : 'The canvas given is not a canvas element or OffscreenCanvas.';
    default:
      return null;
  }
}

/** What is wrong with `url` as the address of a picture or video, null if it can be tried. */
function addressProblem(kind: string, url: string): string | null {
  let protocol: string;
  try {
    protocol = new URL(url.trim(), typeof document === 'undefined' ? 'http://localhost/' : document.baseURI).protocol;
  } catch {
    return `The ${kind} address ${describeValue(url)} is not a valid address.`;
  }
  if (LOADABLE_PROTOCOLS.includes(protocol)) return null;
  return `The ${kind} address ${describeValue(url)} is not one a ${kind} can load from (${protocol} addresses cannot hold one; use http:, https:, data: or a file).`;
}

function isCanvas(value: unknown): boolean {
  return (
    (typeof HTMLCanvasElement !== 'undefined' && value instanceof HTMLCanvasElement) ||
    (typeof OffscreenCanvas !== 'undefined' && value instanceof OffscreenCanvas)
  );
}
