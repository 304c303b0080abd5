import type { BackgroundSource } from '../render/types';
import { clip } from '../sim/describe';

/** A background that loads asynchronously and can fail (video, image, webcam). */
export interface LoadableSource extends BackgroundSource {
  /** Resolves once the texture holds a picture; rejects with a human-readable message. */
  readonly loaded: Promise<void>;
  /** The failure message, or null while loading or after success. */
  readonly error: string | null;
}

/** A failure callback: `message` is one short sentence fit to show a user. */
export type ErrorHandler = (message: string) => void;

/**
 * The loading state of one source: a `loaded` promise settled exactly once, and an error reported
 * exactly once (to the promise and to `onError`). The promise never causes an unhandled
 * rejection by itself; whoever awaits it still sees the rejection.
 */
export class LoadStatus {
  readonly loaded: Promise<void>;
  ready = false;
  error: string | null = null;

  private resolvePromise!: () => void;
  private rejectPromise!: (reason: Error) => void;
  private settled = false;

  constructor(private readonly onError: ErrorHandler | undefined) {
    this.loaded = new Promise<void>((resolve, reject) => {
      this.resolvePromise = resolve;
      this.rejectPromise = reject;
    });
    this.loaded.catch(() => {});
  }

  get failed(): boolean {
    return this.error !== null;
  }

  succeed(): void {
    if (this.failed) return;
    this.ready = true;
    if (this.settled) return;
    this.settled = true;
    this.resolvePromise();
  }

  /** Records the first failure; later ones (and failures after dispose) are ignored. */
  fail(message: string): void {
    if (this.failed) return;
    this.error = message;
    this.ready = false;
    if (!this.settled) {
      this.settled = true;
      this.rejectPromise(new Error(message));
    }
    this.onError?.(message);
  }
}

/** The address schemes a picture or video can come from (javascript:, about: and the like cannot). */
export const LOADABLE_PROTOCOLS: readonly string[] = ['http:', 'https:', 'blob:', 'data:', 'file:'];

/** A short name for a URL or file, for messages: the last path segment, decoded, ≤ 60 chars. */
export function displayName(input: string | Blob): string {
  if (typeof input !== 'string') {
    return input instanceof File && input.name !== '' ? `"${clip(input.name)}"` : 'the file';
  }
  if (input.startsWith('data:')) return 'the data URL';
  if (input.startsWith('blob:')) return 'the file';
  let name = input;
  try {
    const url = new URL(input, document.baseURI);
    name = url.pathname.split('/').filter((part) => part !== '').pop() ?? url.host;
    name = decodeURIComponent(name);
  } catch {
    // not a URL we can parse: show it as given
  }
  return `"${clip(name)}"`;
}


/**
 * Works out why `url` could not be used as a `kind` ('video', 'image'): fetches it (headers only,
 * then aborts) to tell a missing file, an HTTP error, a CORS refusal, an HTML page and a format
 * the browser cannot decode apart. Resolves to one sentence; never rejects.
 */
export async function diagnoseUrl(url: string, kind: string, timeoutMs = 4000): Promise<string> {
  const name = displayName(url);
  const Kind = kind.charAt(0).toUpperCase() + kind.slice(1);
  if (url.startsWith('data:') || url.startsWith('blob:')) {
    return `${Kind} ${name} is not in a format this browser can decode.`;
  }
  let protocol: string;
  try {
    protocol = new URL(url, document.baseURI).protocol;
  } catch {
    return `${Kind} ${name} could not be loaded: it is not a valid address.`;
  }
  if (!LOADABLE_PROTOCOLS.includes(protocol)) return `${Kind} ${name} could not be loaded: ${protocol} addresses cannot hold a ${kind}.`;
  const controller = new AbortController();
  const timer = setTimeout(() => controller.abort(), timeoutMs);
  try {
    const response = await fetch(url, { mode: 'cors', credentials: 'omit', signal: controller.signal });
    controller.abort(); // the headers are all we need
    if (response.status === 404) return `${Kind} ${name} was not found (HTTP 404).`;
    if (!response.ok) {
      const status = `${response.status} ${response.statusText}`.trim();
      return `${Kind} ${name} could not be loaded: the server answered HTTP ${status}.`;
    }
    const type = response.headers.get('content-type') ?? '';
    if (type.includes('text/html')) {
      return `${Kind} ${name} could not be loaded: the address returned a web page, not ${/^[aeiou]/.test(kind) ? 'an' : 'a'} ${kind} (wrong path?).`;
    }
    const format = type === '' ? '' : ` (${type.split(';')[0]})`;
    return `${Kind} ${name} is not in a format this browser can decode${format}.`;
  } catch {
    if (controller.signal.aborted) return `${Kind} ${name} could not be loaded: the server did not respond.`;
    return `${Kind} ${name} could not be loaded: the server is unreachable or does not allow cross-origin use (CORS).`;
  } finally {
    clearTimeout(timer);
  }
}
