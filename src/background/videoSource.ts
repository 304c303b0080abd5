import { LinearFilter, SRGBColorSpace, VideoTexture, type WebGLRenderer } from 'three';
import { diagnoseUrl, displayName, LoadStatus, type ErrorHandler, type LoadableSource } from './loadStatus';

/** Options shared by {@link VideoSource} and {@link WebcamSource}. */
export interface MediaSourceOptions {
  /** Called once, with a short human-readable message, when the source fails. */
  onError?: ErrorHandler;
  /**
   * How long to wait for the first frame, ms; also how long playback may stall (no new frame
   * while playing) before the source is declared failed. Default 10 000.
   */
  timeout?: number;
}

/** Options of {@link VideoSource}. */
export interface VideoSourceOptions extends MediaSourceOptions {
  /** Loop the video. Default true (ignored for an element you pass in). */
  loop?: boolean;
  /** Start playing as soon as possible. Default true. */
  autoplay?: boolean;
}

/** Options of {@link WebcamSource}. */
export interface WebcamSourceOptions extends MediaSourceOptions {
  /** Which camera: 'environment' (rear, default) or 'user' (front). A preference, not a demand. */
  facingMode?: 'environment' | 'user';
  /** Preferred capture size, px. Default 1280×720. */
  width?: number;
  height?: number;
}

const MEDIA_EVENTS = ['loadeddata', 'error', 'playing', 'seeked', 'emptied'] as const;

/**
 * A video element as a background: owns a VideoTexture (refreshed by three.js on each new frame)
 * and reports failures once. Subclasses attach the media (a URL, a file, a camera stream).
 */
abstract class VideoElementSource implements LoadableSource {
  readonly video: HTMLVideoElement;
  readonly texture: VideoTexture;

  protected readonly status: LoadStatus;
  protected readonly timeoutMs: number;
  protected disposed = false;

  private readonly ownsElement: boolean;
  private firstFrameTimer: ReturnType<typeof setTimeout> | undefined;
  // stall detection, in update(): seconds spent playing without currentTime moving
  private lastTime = -1;
  // performance.now() when the video last moved on (or stopped playing): a stall is timed in real
  // seconds, whatever the simulation's time scale
  private movedAt = -1;
  private checkedAt = -1;
  private lastWidth = 0;
  private lastHeight = 0;
  private readonly onMediaEvent = (event: Event): void => this.handleMediaEvent(event);

  protected constructor(video: HTMLVideoElement | null, options: MediaSourceOptions) {
    this.status = new LoadStatus(options.onError);
    this.timeoutMs = validTimeout(options.timeout, 10_000);
    this.ownsElement = video === null;
    this.video = video ?? document.createElement('video');
    if (this.ownsElement) {
      this.video.muted = true;
      this.video.defaultMuted = true;
      this.video.playsInline = true;
      this.video.preload = 'auto';
    }
    this.texture = new VideoTexture(this.video);
    this.texture.colorSpace = SRGBColorSpace;
    this.texture.minFilter = LinearFilter;
    this.texture.magFilter = LinearFilter;
    for (const type of MEDIA_EVENTS) this.video.addEventListener(type, this.onMediaEvent);
  }

  get loaded(): Promise<void> {
    return this.status.loaded;
  }

  get error(): string | null {
    return this.status.error;
  }

  get ready(): boolean {
    return this.status.ready;
  }

  get aspect(): number {
    const { videoWidth, videoHeight } = this.video;
    return videoWidth > 0 && videoHeight > 0 ? videoWidth / videoHeight : 1;
  }

  /**
   * Checks for a stall (playing, yet no new frame for `timeout`) and a change of picture size.
   * The texture itself is refreshed by three.js whenever the video presents a frame.
   */
  update(_renderer: WebGLRenderer, _dt: number, _speed = 0): void {
    if (this.disposed || !this.status.ready) return;
    const video = this.video;
    if (video.videoWidth !== this.lastWidth || video.videoHeight !== this.lastHeight) {
      this.lastWidth = video.videoWidth;
      this.lastHeight = video.videoHeight;
      this.texture.needsUpdate = true;
    }
    const playing = !video.paused && !video.ended && !video.seeking;
    const now = performance.now();
    // a gap between updates (the loop was stopped) is not a stall: nobody was watching
    const watched = now - this.checkedAt < 1000;
    this.checkedAt = now;
    if (!playing || video.currentTime !== this.lastTime || !watched) {
      this.lastTime = video.currentTime;
      this.movedAt = now;
      return;
    }
    if (now - this.movedAt > this.timeoutMs) {
      this.fail(`${this.describe()} stalled: no new frame for ${Math.round(this.timeoutMs / 1000)} s.`);
    }
  }

  /** Starts playback; resolves false (and stays paused on its current frame) if the browser refuses. */
  async play(): Promise<boolean> {
    try {
      await this.video.play();
      return true;
    } catch {
      return false;
    }
  }

  /** Frees the texture and, for an element this source created, releases its media. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    clearTimeout(this.firstFrameTimer);
    for (const type of MEDIA_EVENTS) this.video.removeEventListener(type, this.onMediaEvent);
    this.texture.dispose();
    if (this.ownsElement) {
      this.video.pause();
      this.detachMedia();
      this.video.removeAttribute('src');
      this.video.srcObject = null;
      this.video.load(); // drops the decoder and any buffered data
    }
  }

  /** "Video "road.webm"", "The camera": the subject of messages. */
  protected abstract describe(): string;

  /** Frees what subclasses attached (object URLs, camera tracks). */
  protected abstract detachMedia(): void;

  /** Starts the clock for the first frame. */
  protected armTimeout(): void {
    clearTimeout(this.firstFrameTimer);
    this.firstFrameTimer = setTimeout(() => {
      if (!this.status.ready) this.fail(this.timeoutMessage());
    }, this.timeoutMs);
  }

  protected timeoutMessage(): string {
    return `${this.describe()} did not deliver a frame within ${Math.round(this.timeoutMs / 1000)} s.`;
  }

  /** The message for a media element error; subclasses may diagnose further. */
  protected async describeMediaError(error: MediaError | null): Promise<string> {
    switch (error?.code) {
      case MediaError.MEDIA_ERR_NETWORK:
        return `${this.describe()} could not be loaded: a network error interrupted it.`;
      case MediaError.MEDIA_ERR_DECODE:
        return `${this.describe()} is damaged or uses a codec this browser cannot decode.`;
      case MediaError.MEDIA_ERR_SRC_NOT_SUPPORTED:
        return `${this.describe()} is missing or in a format this browser cannot play.`;
      default:
        return `${this.describe()} could not be played.`;
    }
  }

  protected fail(message: string): void {
    if (this.disposed) return;
    clearTimeout(this.firstFrameTimer);
    this.status.fail(message);
  }

  protected markReady(): void {
    if (this.disposed || this.status.failed) return;
    clearTimeout(this.firstFrameTimer);
    this.texture.needsUpdate = true;
    this.status.succeed();
  }

  private handleMediaEvent(event: Event): void {
    if (this.disposed) return;
    switch (event.type) {
      case 'loadeddata':
      case 'playing':
        if (this.video.readyState >= HTMLMediaElement.HAVE_CURRENT_DATA) this.markReady();
        break;
      case 'seeked':
        // a paused video presents the sought frame without a new-frame callback everywhere
        if (this.status.ready) this.texture.needsUpdate = true;
        break;
      case 'error': {
        const error = this.video.error;
        void this.describeMediaError(error).then((message) => this.fail(message));
        break;
      }
      case 'emptied':
        // the media was replaced or removed under us (only possible for a borrowed element)
        if (!this.ownsElement && this.status.ready) this.status.ready = false;
        break;
    }
  }
}

/**
 * A video file as the background: a URL (crossOrigin 'anonymous', so the texture may be read
 * from another origin that allows it), a File/Blob (through an object URL, revoked on dispose) or
 * an existing HTMLVideoElement (borrowed: left as it is on dispose). Plays muted, inline, looped.
 * `loaded` rejects, and `onError` is called once, on a missing file, an HTTP or CORS error, an
 * unsupported codec, or no first frame within `timeout`; update() never throws.
 */
export class VideoSource extends VideoElementSource {
  private readonly name: string;
  private readonly url: string | null;
  private objectUrl: string | null = null;

  constructor(input: string | Blob | HTMLVideoElement, options: VideoSourceOptions = {}) {
    const borrowed = input instanceof HTMLVideoElement ? input : null;
    super(borrowed, options);
    this.name = borrowed !== null ? displayName(borrowed.currentSrc || borrowed.src || 'the video') : displayName(input as string | Blob);
    this.url = typeof input === 'string' ? input : null;
    this.armTimeout();

    if (borrowed !== null) {
      if (borrowed.error !== null) void this.describeMediaError(borrowed.error).then((message) => this.fail(message));
      else if (borrowed.readyState >= HTMLMediaElement.HAVE_CURRENT_DATA) queueMicrotask(() => this.markReady());
      return;
    }

    const video = this.video;
    video.loop = options.loop ?? true;
    if (typeof input === 'string') {
      if (!input.startsWith('data:') && !input.startsWith('blob:')) video.crossOrigin = 'anonymous';
      video.src = input;
    } else if (input instanceof Blob) {
      this.objectUrl = URL.createObjectURL(input);
      video.src = this.objectUrl;
    } else {
      // not a URL, a file or a video element (plain JavaScript can pass anything)
      queueMicrotask(() => this.fail('The video given is neither an address, a file nor a video element.'));
      return;
    }
    if (options.autoplay ?? true) void this.play();
  }

  protected describe(): string {
    return `Video ${this.name}`;
  }

  protected override async describeMediaError(error: MediaError | null): Promise<string> {
    // the element says only "not supported" for a 404, a CORS refusal and a bad codec alike
    if (this.url !== null && error?.code === MediaError.MEDIA_ERR_SRC_NOT_SUPPORTED) {
      return diagnoseUrl(this.url, 'video', Math.min(4000, this.timeoutMs));
    }
    return super.describeMediaError(error);
  }

  protected detachMedia(): void {
    if (this.objectUrl !== null) URL.revokeObjectURL(this.objectUrl);
    this.objectUrl = null;
  }
}

/**
 * The device camera as the background (getUserMedia, video only). Fails with a clear message when
 * permission is denied, no camera exists, it is busy, or the page is not a secure context.
 * dispose() stops the camera.
 */
export class WebcamSource extends VideoElementSource {
  private stream: MediaStream | null = null;

  constructor(options: WebcamSourceOptions = {}) {
    super(null, options);
    void this.open(options);
  }

  protected describe(): string {
    return 'The camera';
  }

  protected detachMedia(): void {
    if (this.stream !== null) for (const track of this.stream.getTracks()) track.stop();
    this.stream = null;
  }

  private async open(options: WebcamSourceOptions): Promise<void> {
    const mediaDevices = navigator.mediaDevices as MediaDevices | undefined;
    if (mediaDevices?.getUserMedia === undefined) {
      this.fail(
        window.isSecureContext
          ? 'This browser has no camera access (getUserMedia is unavailable).'
          : 'The camera needs a secure page (https or localhost).',
      );
      return;
    }
    let stream: MediaStream;
    try {
      stream = await mediaDevices.getUserMedia({
        audio: false,
        video: {
          facingMode: { ideal: options.facingMode ?? 'environment' },
          width: { ideal: options.width ?? 1280 },
          height: { ideal: options.height ?? 720 },
        },
      });
    } catch (error) {
      this.fail(cameraErrorMessage(error));
      return;
    }
    if (this.disposed) {
      for (const track of stream.getTracks()) track.stop();
      return;
    }
    this.stream = stream;
    for (const track of stream.getVideoTracks()) {
      track.addEventListener('ended', () => this.fail('The camera was disconnected or stopped.'));
    }
    this.video.srcObject = stream;
    // the clock starts only now: a permission prompt may rightly take a while
    this.armTimeout();
    void this.play();
  }
}

/** A timeout option, ms: a positive finite number, else `fallback`. */
export function validTimeout(value: unknown, fallback: number): number {
  return typeof value === 'number' && Number.isFinite(value) && value > 0 ? value : fallback;
}

function cameraErrorMessage(error: unknown): string {
  const name = error instanceof DOMException || error instanceof Error ? error.name : '';
  switch (name) {
    case 'NotAllowedError':
    case 'PermissionDeniedError':
      return 'Camera access was denied. Allow the camera for this page to use it as the background.';
    case 'NotFoundError':
    case 'DevicesNotFoundError':
      return 'No camera was found.';
    case 'NotReadableError':
    case 'TrackStartError':
      return 'The camera is in use by another application or could not be started.';
    case 'OverconstrainedError':
      return 'No camera supports the requested settings.';
    case 'SecurityError':
      return 'Camera access is blocked on this page (security settings).';
    case 'AbortError':
      return 'The camera could not be started.';
    default:
      return `The camera could not be opened${error instanceof Error && error.message !== '' ? `: ${error.message}` : '.'}`;
  }
}
