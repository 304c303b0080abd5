// The render command's input and output routes (scripts/render/server.ts; issue 27, item 2): only
// this run's page writes (its token, its origin), a write names one of the render's files, is
// capped and streamed into place, and every failure is an answer with a message, never a throw
// that takes the command down. A server of its own on 127.0.0.1, an ephemeral port, closed after.
import { createServer, request, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { OUTPUT_NAME, newToken, renderIo } from '../../scripts/render/server';

const folder = mkdtempSync(join(tmpdir(), 'windshield-render-io-'));
const outDir = join(folder, 'out');
const inputPath = join(folder, 'clip.webm');
const inputBytes = Buffer.from(Array.from({ length: 1000 }, (_, i) => i % 251));
const token = newToken();
const maxBytes = 64 * 1024;
const logged: string[] = [];
let server: Server;
let origin = '';

interface Answer {
  status: number;
  text: string;
  body: Buffer;
}

/** One request to the test server; `body` sent with a length, or chunk by chunk (no length) when given as an array. */
function send(method: string, path: string, headers: Record<string, string> = {}, body?: Buffer | string | Buffer[]): Promise<Answer> {
  // the path as written (a URL would resolve its ..)
  return new Promise((done, fail) => {
    const req = request({ host: '127.0.0.1', port: new URL(origin).port, method, path, headers }, (res) => {
      const parts: Buffer[] = [];
      res.on('data', (b: Buffer) => parts.push(b));
      res.on('end', () => {
        const all = Buffer.concat(parts);
        done({ status: res.statusCode ?? 0, text: all.toString('utf8'), body: all });
      });
      res.on('error', fail);
    });
    req.on('error', fail);
    if (Array.isArray(body)) {
      for (const part of body) req.write(part);
      req.end();
    } else {
      req.end(body);
    }
  });
}

/** A write as the render page makes it: its token, its origin. */
function write(name: string, body: Buffer | string | Buffer[], extra: Record<string, string> = {}): Promise<Answer> {
  return send('POST', `/__render/out/${name}`, { 'x-render-token': token, origin, ...extra }, body);
}

/** Files left under the output folder, relative, sorted (temporary files included). */
function listing(): string[] {
  if (!existsSync(outDir)) return [];
  return (readdirSync(outDir, { recursive: true }) as string[]).map(String).sort();
}

beforeAll(async () => {
  mkdirSync(outDir);
  writeFileSync(inputPath, inputBytes);
  const io = renderIo({ inputPath, outDir, token, origin: () => origin, maxBytes, log: (m) => logged.push(m) });
  server = createServer((req, res) => io(req, res));
  await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
  origin = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
});

afterAll(async () => {
  await new Promise<void>((done) => {
    server.closeAllConnections();
    server.close(() => done());
  });
  rmSync(folder, { recursive: true, force: true });
});

describe('writes', () => {
  it("the page's write lands, byte for byte", async () => {
    const png = Buffer.from([0x89, 0x50, 0x4e, 0x47, 1, 2, 3]);
    const answer = await write('gt/000000-mask.png', png);
    expect(answer.status).toBe(200);
    expect(readFileSync(join(outDir, 'gt', '000000-mask.png'))).toEqual(png);
    // a body sent in chunks, without a length, streams in as well
    const chunked = await write('drops.jsonl', [Buffer.from('{"frame":0}\n'), Buffer.from('{"frame":1}\n')]);
    expect(chunked.status).toBe(200);
    expect(readFileSync(join(outDir, 'drops.jsonl'), 'utf8')).toBe('{"frame":0}\n{"frame":1}\n');
  });

  it('without the run\'s token, or with another, nothing is written', async () => {
    const tries: Record<string, string>[] = [{ origin }, { origin, 'x-render-token': 'guess' }, { origin, 'x-render-token': newToken() }];
    for (const headers of tries) {
      const answer = await send('POST', '/__render/out/gt/000001-mask.png', headers, 'poison');
      expect(answer.status).toBe(403);
    }
    expect(existsSync(join(outDir, 'gt', '000001-mask.png'))).toBe(false);
  });

  it('a page of another origin (or a request with none) writes nothing, token or not', async () => {
    // what a no-cors fetch from another page sends, and what a rebound host name would
    const tries: Record<string, string>[] = [
      { origin: 'http://evil.example' },
      { origin: 'http://evil.example', 'x-render-token': token },
      { origin: `http://localhost.evil.example:${new URL(origin).port}`, 'x-render-token': token },
      { 'x-render-token': token },
      { origin: 'null', 'x-render-token': token },
    ];
    for (const headers of tries) {
      const answer = await send('POST', '/__render/out/gt/000002-clean.png', headers, 'poison');
      expect(answer.status).toBe(403);
      expect(answer.text).toMatch(/render page/);
    }
    expect(existsSync(join(outDir, 'gt', '000002-clean.png'))).toBe(false);
    expect(logged.some((m) => /refused a write from origin http:\/\/evil\.example/.test(m))).toBe(true);
  });

  it('only the files the render writes can be named', async () => {
    expect(OUTPUT_NAME.test('gt/000123-thickness.png')).toBe(true);
    for (const name of ['a', 'a/b', '../escape.png', '..%2Fescape.png', 'gt/../../x.png', '%E0%A4%A', 'gt/1-mask.png', 'scene.json/x', '.bashrc']) {
      const answer = await write(name, 'x');
      expect(answer.status, name).toBe(400);
    }
    expect(existsSync(join(folder, 'escape.png'))).toBe(false);
    expect(existsSync(join(folder, 'x.png'))).toBe(false);
  });

  it('a body over the cap is refused, declared or streamed, and leaves no file', async () => {
    const declared = await write('rained.webm', Buffer.alloc(maxBytes + 1));
    expect(declared.status).toBe(413);
    const streamed = await write('rained.mp4', [Buffer.alloc(maxBytes / 2), Buffer.alloc(maxBytes / 2), Buffer.alloc(1024)]).catch(() => ({ status: 413, text: 'closed', body: Buffer.alloc(0) }));
    expect(streamed.status).toBe(413);
    expect(listing().filter((f) => /rained\.(webm|mp4)/.test(f))).toEqual([]);
    // a body of exactly the cap is fine
    expect((await write('rained.webm', Buffer.alloc(maxBytes, 7))).status).toBe(200);
    expect(readFileSync(join(outDir, 'rained.webm')).length).toBe(maxBytes);
  });

  it('a write the file system refuses is a message, and the server goes on', async () => {
    // a file where the gt folder must be (mkdir: EEXIST), and a folder where a file must be (rename: EISDIR)
    const second = join(folder, 'second');
    mkdirSync(second);
    writeFileSync(join(second, 'gt'), 'a file');
    mkdirSync(join(second, 'scene.json'));
    const seen: string[] = [];
    const io = renderIo({ inputPath, outDir: second, token, origin: () => origin, maxBytes, log: (m) => seen.push(m) });
    const other = createServer((req, res) => io(req, res));
    await new Promise<void>((done) => other.listen(0, '127.0.0.1', done));
    const port = (other.address() as AddressInfo).port;
    try {
      const post = (name: string): Promise<Answer> =>
        new Promise((done, fail) => {
          const req = request({ host: '127.0.0.1', port, method: 'POST', path: `/__render/out/${name}`, headers: { 'x-render-token': token, origin } }, (res) => {
            let text = '';
            res.on('data', (b: Buffer) => (text += b.toString()));
            res.on('end', () => done({ status: res.statusCode ?? 0, text, body: Buffer.from(text) }));
          });
          req.on('error', fail);
          req.end('{}');
        });
      const intoFile = await post('gt/000000-mask.png');
      expect(intoFile.status).toBe(500);
      expect(intoFile.text).toMatch(/^writing gt\/000000-mask\.png failed: E[A-Z]+/);
      const ontoFolder = await post('scene.json');
      expect(ontoFolder.status).toBe(500);
      expect(ontoFolder.text).toMatch(/^writing scene\.json failed: E[A-Z]+/);
      expect(ontoFolder.text.split('\n')).toHaveLength(1);
      expect(seen.length).toBeGreaterThanOrEqual(2);
      // nothing half written, and the server still answers
      expect(readdirSync(second).filter((f) => f.endsWith('.part'))).toEqual([]);
      expect((await post('drops.jsonl')).status).toBe(200);
    } finally {
      await new Promise<void>((done) => {
        other.closeAllConnections();
        other.close(() => done());
      });
    }
  });

  it('no temporary file is left behind', () => {
    expect(listing().filter((f) => f.endsWith('.part'))).toEqual([]);
  });
});

describe('the input', () => {
  it('is served to the token only, whole or by ranges', async () => {
    expect((await send('GET', '/__render/input')).status).toBe(403);
    expect((await send('GET', '/__render/input?token=wrong')).status).toBe(403);
    const whole = await send('GET', `/__render/input?token=${token}`);
    expect(whole.status).toBe(200);
    expect(whole.body).toEqual(inputBytes);
    const part = await send('GET', `/__render/input?token=${token}`, { range: 'bytes=10-19' });
    expect(part.status).toBe(206);
    expect(part.body).toEqual(inputBytes.subarray(10, 20));
    const tail = await send('GET', `/__render/input?token=${token}`, { range: 'bytes=990-' });
    expect(tail.body).toEqual(inputBytes.subarray(990));
  });

  it('a range outside the file is 416, not a throw', async () => {
    for (const range of ['bytes=5000-6000', 'bytes=20-10', 'bytes=abc']) {
      const answer = await send('GET', `/__render/input?token=${token}`, { range });
      expect(answer.status, range).toBe(416);
    }
    expect((await send('POST', `/__render/input?token=${token}`, {}, 'x')).status).toBe(405);
  });
});
