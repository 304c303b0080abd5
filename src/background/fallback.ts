import type { Texture, WebGLRenderer } from 'three';
import { CanvasSource, ImageSource } from './imageSource';
import type { ErrorHandler, LoadableSource } from './loadStatus';
import { RoadSceneSource, type RoadSceneOptions } from './roadScene';
import type { BackgroundSource } from './types';
import { VideoSource, WebcamSource } from './videoSource';

/** The kinds of background a user can pick. */
export type BackgroundKind = 'road' | 'video' | 'image' | 'webcam' | 'canvas';

/** What to show behind the glass; `url` or `file` for video and image, `canvas` for canvas. */
export interface BackgroundSpec {
  kind: BackgroundKind;
  url?: string;
  file?: Blob;
  canvas?: HTMLCanvasElement | OffscreenCanvas;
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

  /** Replaces the current source by a new one (the old one is disposed). */
  show(spec: BackgroundSpec): void {
    if (this.disposed) return;
    this.source.dispose();
    this.failure = null;
    this.source = this.build(spec);
  }

  update(renderer: WebGLRenderer, dt: number, speed: number): void {
    this.source.update(renderer, dt, speed);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.generation++;
    this.source.dispose();
  }

  private build(spec: BackgroundSpec): BackgroundSource {
    const generation = ++this.generation;
    // failures may be reported from inside a constructor: handle them once it has returned
    const onError = (message: string): void => {
      queueMicrotask(() => this.fallBack(generation, message));
    };
    const problem = missingInput(spec);
    if (problem !== null) {
      onError(problem);
      return new RoadSceneSource(this.options.road);
    }
    return createSource(spec, { ...this.options, onError });
  }

  private fallBack(generation: number, message: string): void {
    if (this.disposed || generation !== this.generation) return;
    this.generation++;
    if (!(this.source instanceof RoadSceneSource)) {
      this.source.dispose();
      this.source = new RoadSceneSource(this.options.road);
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
  const problem = missingInput(spec);
  if (problem !== null) throw new Error(problem);
  const { onError, timeout } = options;
  switch (spec.kind) {
    case 'road':
      return new RoadSceneSource(options.road);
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

function missingInput(spec: BackgroundSpec): string | null {
  switch (spec.kind) {
    case 'video':
    case 'image':
      return spec.file === undefined && (spec.url === undefined || spec.url === '')
        ? `No ${spec.kind} file or address was given.`
        : null;
    case 'canvas':
      return spec.canvas === undefined ? 'No canvas was given.' : null;
    case 'road':
    case 'webcam':
      return null;
    default:
      return `Unknown background kind "${String((spec as { kind: unknown }).kind)}".`;
  }
}
