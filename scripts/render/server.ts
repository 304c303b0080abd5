/**
 * The render command's input and output routes, mounted on its Vite server:
 *
 *   GET  /__render/input?token=T   the local input video (range requests, as mediabunny reads it)
 *   POST /__render/out/<name>      one output file, written under the output folder
 *
 * Only the render page of this run may use them: every request carries the run's secret token
 * (a query parameter for the input, the x-render-token header for a write: a page of another
 * origin can send neither, a no-cors fetch cannot set the header), and a write must come from the
 * page's own origin. A write names one of the files the page writes (OUTPUT_NAME), its body is
 * capped (maxBytes) and streamed to a temporary file beside the target, renamed into place when
 * complete; whatever goes wrong (a folder where a file should be, a full disk, a body too large)
 * is answered with a status and a one-line message, never thrown.
 */
import { randomBytes, timingSafeEqual } from 'node:crypto';
import { createReadStream, createWriteStream } from 'node:fs';
import { mkdir, rename, stat, unlink } from 'node:fs/promises';
import type { IncomingMessage, ServerResponse } from 'node:http';
import { dirname, join, sep } from 'node:path';

/**
 * The files the render page writes, relative to the output folder: in a clip's folder (a run of
 * several clips) and a camera's (a rig), the run's files (a shard's with its suffix), the frames
 * and the ground truth.
 */
export const OUTPUT_NAME =
  /^(?:[A-Za-z0-9_][\w.-]{0,99}\/)?(?:cam\d{1,2}\/)?(?:(?:rained|scene|drops|coco)(?:-shard\d{1,5}of\d{1,5})?\.(?:webm|mp4|json|jsonl)|frames\/\d{6}\.png|gt\/\d{6}-(?:rained|clean|mask|thickness|normal|density|instance)\.png)$/;

/** The largest body one write may have, bytes (4 GiB: more than a browser can hold in one buffer). */
export const MAX_OUTPUT_BYTES = 2 ** 32;

export interface RenderIoOptions {
  /** The local input file served at /__render/input; null when the input is a URL. */
  inputPath: string | null;
  /** The files served at /__render/input?i=N (a clip's images), when given: N-th of the list. */
  inputFiles?: () => readonly string[];
  /** Told of each file written, by its name under the output folder. */
  onWritten?: (name: string) => void;
  /** The output folder (absolute, existing). */
  outDir: string;
  /** The run's secret (newToken()). */
  token: string;
  /** The origin the render page is served from (http://127.0.0.1:PORT), once the server listens; null before. */
  origin: () => string | null;
  /** The largest body of one write, bytes; default MAX_OUTPUT_BYTES. */
  maxBytes?: number;
  /** Told of each request refused or failed, as one line (the command prints it). */
  log?: (message: string) => void;
}

/** A fresh secret for one run: 32 random bytes, hex. */
export function newToken(): string {
  return randomBytes(32).toString('hex');
}

function sameSecret(given: unknown, token: string): boolean {
  if (typeof given !== 'string') return false;
  const a = Buffer.from(given);
  const b = Buffer.from(token);
  return a.length === b.length && timingSafeEqual(a, b);
}

/** The first line of an error's message, without the stack. */
function errorLine(error: unknown): string {
  const text = error instanceof Error ? error.message : String(error);
  return text.split('\n')[0].slice(0, 300);
}

/** Ends `res` with `status` and a one-line text; the connection closes when the request body was not read. */
function answer(res: ServerResponse, status: number, message: string, close = false): void {
  if (res.headersSent) {
    res.destroy();
    return;
  }
  res.writeHead(status, { 'content-type': 'text/plain; charset=utf-8', 'cache-control': 'no-store', ...(close ? { connection: 'close' } : {}) });
  res.end(message);
}

/**
 * The routes as a connect middleware (Vite's server.middlewares.use(renderIo(…))), also usable as
 * a plain Node request listener (`next` then answers 404). Requests outside /__render/ go to `next`.
 */
export function renderIo(options: RenderIoOptions): (req: IncomingMessage, res: ServerResponse, next?: () => void) => void {
  const maxBytes = options.maxBytes ?? MAX_OUTPUT_BYTES;
  const log = options.log ?? (() => {});
  return (req, res, next) => {
    // the address as sent (not normalised: a name with .. in it is refused, not resolved)
    const address = req.url ?? '/';
    const at = address.indexOf('?');
    const path = at < 0 ? address : address.slice(0, at);
    const query = new URLSearchParams(at < 0 ? '' : address.slice(at + 1));
    const route = path === '/__render/input' ? serveInput(req, res, query, options, log) : path.startsWith('/__render/out/') ? writeOutput(req, res, path.slice('/__render/out/'.length), options, maxBytes, log) : null;
    if (route !== null) {
      // nothing thrown in a route escapes: it is a 500 and a line
      route.catch((error: unknown) => {
        log(`${path.slice(0, 80)} failed: ${errorLine(error)}`);
        answer(res, 500, errorLine(error), true);
      });
      return;
    }
    if (next) next();
    else answer(res, 404, 'not found');
  };
}

async function serveInput(req: IncomingMessage, res: ServerResponse, query: URLSearchParams, options: RenderIoOptions, log: (m: string) => void): Promise<void> {
  if (req.method !== 'GET' && req.method !== 'HEAD') return answer(res, 405, 'the input is read with GET', true);
  if (!sameSecret(query.get('token'), options.token)) {
    log(`refused a read of the input without this run's token (origin ${req.headers.origin ?? 'none'})`);
    return answer(res, 403, "the input is served to this run's render page only", true);
  }
  const which = query.get('i');
  const list = options.inputFiles?.();
  const path = which !== null && list ? (/^\d{1,9}$/.test(which) ? (list[Number(which)] ?? null) : null) : options.inputPath;
  if (path === null) return answer(res, 404, which !== null ? `no input ${which.slice(0, 12)}` : 'the input is a URL, not served here');
  let size: number;
  try {
    const info = await stat(path);
    if (!info.isFile()) return answer(res, 500, 'the input is no longer a file');
    size = info.size;
  } catch (error) {
    log(`reading the input failed: ${errorLine(error)}`);
    return answer(res, 500, `the input cannot be read: ${errorLine(error)}`);
  }
  let start = 0;
  let end = size - 1;
  const range = req.headers.range;
  if (range !== undefined) {
    const match = /^bytes=(\d+)-(\d*)$/.exec(range.trim());
    if (match) {
      start = Number(match[1]);
      end = match[2] ? Math.min(Number(match[2]), size - 1) : size - 1;
    }
    if (!match || start >= size || end < start) {
      res.setHeader('Content-Range', `bytes */${size}`);
      return answer(res, 416, `range ${range.slice(0, 60)} is not within the input's ${size} bytes`);
    }
    res.setHeader('Content-Range', `bytes ${start}-${end}/${size}`);
  }
  res.writeHead(range !== undefined ? 206 : 200, { 'accept-ranges': 'bytes', 'content-type': 'application/octet-stream', 'cache-control': 'no-store', 'content-length': String(Math.max(0, end - start + 1)) });
  if (req.method === 'HEAD' || size === 0) return void res.end();
  const stream = createReadStream(path, { start, end });
  stream.on('error', (error) => {
    log(`reading the input failed: ${errorLine(error)}`);
    res.destroy();
  });
  res.on('close', () => stream.destroy());
  stream.pipe(res);
}

async function writeOutput(req: IncomingMessage, res: ServerResponse, encodedName: string, options: RenderIoOptions, maxBytes: number, log: (m: string) => void): Promise<void> {
  if (req.method !== 'POST') return answer(res, 405, 'outputs are written with POST', true);
  // who is writing: this run's page, from its own origin
  if (!sameSecret(req.headers['x-render-token'], options.token)) {
    log(`refused a write without this run's token (origin ${req.headers.origin ?? 'none'})`);
    return answer(res, 403, "writes are taken from this run's render page only", true);
  }
  const origin = options.origin();
  if (origin === null || req.headers.origin !== origin) {
    log(`refused a write from origin ${req.headers.origin ?? 'none'} (the render page is ${origin ?? 'not served yet'})`);
    return answer(res, 403, "writes are taken from the render page's origin only", true);
  }
  // what: one of the page's files
  let name: string;
  try {
    name = decodeURIComponent(encodedName);
  } catch {
    return answer(res, 400, 'bad output name', true);
  }
  if (!OUTPUT_NAME.test(name)) return answer(res, 400, `${JSON.stringify(name.slice(0, 80))} is not a file the render writes`, true);
  const declared = req.headers['content-length'];
  if (declared !== undefined && Number(declared) > maxBytes) {
    log(`refused ${name}: ${declared} bytes, more than ${maxBytes}`);
    return answer(res, 413, `${name} is larger than ${maxBytes} bytes`, true);
  }
  const path = join(options.outDir, ...name.split('/'));
  if (!path.startsWith(options.outDir + sep)) return answer(res, 400, 'bad output name', true);

  try {
    await mkdir(dirname(path), { recursive: true });
  } catch (error) {
    log(`writing ${name} failed: ${errorLine(error)}`);
    return answer(res, 500, `writing ${name} failed: ${errorLine(error)}`, true);
  }
  // streamed into a temporary file beside the target, renamed into place once complete
  const part = `${path}.${process.pid}-${randomBytes(4).toString('hex')}.part`;
  await new Promise<void>((done) => {
    const file = createWriteStream(part, { flags: 'wx' });
    let received = 0;
    let settled = false;
    const fail = (status: number, message: string, drain: boolean): void => {
      if (settled) return;
      settled = true;
      req.unpipe(file);
      log(`writing ${name} failed: ${message}`);
      // the rest of an oversized body is read and dropped, so that the page gets the answer
      if (drain) req.resume();
      // the answer waits until the temporary file is closed and gone: one still opening when the
      // write failed would otherwise be created after its unlink, and left behind
      const removed = (): void => {
        unlink(part)
          .catch(() => {})
          .finally(() => {
            answer(res, status, `writing ${name} failed: ${message}`, true);
            done();
          });
      };
      if (file.closed) removed();
      else {
        file.once('close', removed);
        file.destroy();
      }
    };
    req.on('data', (chunk: Buffer) => {
      received += chunk.length;
      if (received > maxBytes) fail(413, `larger than ${maxBytes} bytes`, true);
    });
    req.on('aborted', () => fail(400, 'the request was cut off', false));
    req.on('error', (error) => fail(400, errorLine(error), false));
    file.on('error', (error) => fail(500, errorLine(error), true));
    file.on('finish', () => {
      if (settled) return;
      if (!req.complete) return fail(400, 'the request was cut off', false);
      rename(part, path).then(
        () => {
          settled = true;
          options.onWritten?.(name);
          answer(res, 200, 'ok');
          done();
        },
        (error: unknown) => fail(500, errorLine(error), false),
      );
    });
    req.pipe(file);
  });
}
