// The batch command when its browser cannot start (issue 25, item 10): one line that says which
// executable it tried and how to choose another, exit status 1, and nothing written in --out. Its
// server's usual port is taken meanwhile: the server takes another and gets as far as the browser.
import { execFile } from 'node:child_process';
import { createServer } from 'node:net';
import { existsSync, mkdtempSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';

const root = resolve(import.meta.dirname, '../..');
const work = mkdtempSync(join(tmpdir(), 'windshield-render-launch-'));

afterAll(() => rmSync(work, { recursive: true, force: true }));

describe('npm run render without a browser', () => {
  it('says Chromium did not start, names CHROMIUM_PATH, exits 1 and writes nothing (its usual port taken)', async () => {
    const squatter = createServer();
    const squatting = await new Promise<boolean>((done) => {
      squatter.once('error', () => done(false)); // taken already: the same situation
      squatter.listen(5290, '127.0.0.1', () => done(true));
    });
    const out = join(work, 'out');
    const missing = join(work, 'no-such-chromium');
    const result = await new Promise<{ code: number | null; stdout: string; stderr: string }>((done) => {
      execFile(
        'npx',
        ['tsx', 'scripts/render.ts', '--input', resolve(root, 'tests/fixtures/road.webm'), '--out', out, '--frames', '2'],
        { cwd: root, timeout: 120_000, env: { ...process.env, CHROMIUM_PATH: missing, NODE_OPTIONS: '' } },
        (error, stdout, stderr) => done({ code: error ? ((error as { code?: number }).code ?? null) : 0, stdout, stderr }),
      );
    });
    if (squatting) await new Promise<void>((done) => squatter.close(() => done()));
    expect(result.code).toBe(1);
    const lines = result.stderr.trim().split('\n');
    expect(lines).toHaveLength(1);
    expect(lines[0]).toBe(`render: Chromium did not start from ${missing} (Failed to launch chromium because executable doesn't exist at ${missing}); set CHROMIUM_PATH to a Chromium or Chrome executable`);
    expect(result.stdout).not.toContain('rendered');
    // the folder the checks made may stay; no file in it looks like a result
    if (existsSync(out)) expect(readdirSync(out, { recursive: true }).filter((f) => !String(f).startsWith('gt'))).toEqual([]);
  }, 150_000);
});
