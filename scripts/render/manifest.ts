/**
 * The manifest of a render run: what went in (the command, each input file with its size and
 * SHA-256, the scene and seed of each clip, the project's commit) and what came out (every file
 * written, with its size and SHA-256), so that a dataset can be checked and made again.
 */
import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { createReadStream, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

export interface ManifestClip {
  name: string;
  label: string;
  files: string[];
  seed: number;
  frames: number;
  firstFrame: number;
}

export interface ManifestOptions {
  /** The project (its package.json and git commit). */
  root: string;
  outDir: string;
  argv: string[];
  /** The shard's suffix of the manifest's name ('' for a whole run). */
  suffix: string;
  /** The files written, relative to outDir. */
  written: string[];
  clips: ManifestClip[];
}

/** SHA-256 of a file, hex (streamed: a video of gigabytes is never held whole). */
export function sha256(path: string): Promise<string> {
  return new Promise((done, fail) => {
    const hash = createHash('sha256');
    createReadStream(path)
      .on('data', (chunk) => hash.update(chunk))
      .on('error', fail)
      .on('end', () => done(hash.digest('hex')));
  });
}

/** The project's commit and whether its tracked files differ from it; null outside a git checkout. */
function commitOf(root: string): { commit: string; dirty: boolean } | null {
  try {
    const commit = execFileSync('git', ['-C', root, 'rev-parse', 'HEAD'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
    const status = execFileSync('git', ['-C', root, 'status', '--porcelain', '--untracked-files=no'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
    return { commit, dirty: status !== '' };
  } catch {
    return null;
  }
}

/** Writes manifest{suffix}.json into the output folder; returns its name. */
export async function writeManifest(options: ManifestOptions): Promise<string> {
  const { root, outDir } = options;
  const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')) as { name: string; version: string };
  const file = async (path: string, name: string) => ({ path: name, bytes: statSync(path).size, sha256: await sha256(path) });
  const clips = [];
  for (const clip of options.clips) {
    const inputs = [];
    for (const f of clip.files) inputs.push(/^https?:/i.test(f) ? { path: f, bytes: null, sha256: null } : await file(f, f));
    // the clip's scene as the page wrote it (the first camera's, for a rig)
    const prefix = clip.name ? `${clip.name}/` : '';
    const sceneName = options.written.find((w) => w.startsWith(prefix) && /^(?:cam\d+\/)?scene(?:-shard\d+of\d+)?\.json$/.test(w.slice(prefix.length)));
    const scene: unknown = sceneName ? JSON.parse(readFileSync(join(outDir, ...sceneName.split('/')), 'utf8')) : null;
    clips.push({ name: clip.name, input: clip.label, seed: clip.seed, firstFrame: clip.firstFrame, frames: clip.frames, inputs, scene });
  }
  const outputs = [];
  for (const name of [...new Set(options.written)].sort()) outputs.push(await file(join(outDir, ...name.split('/')), name));
  const manifest = {
    tool: `${pkg.name}@${pkg.version}`,
    source: commitOf(root),
    node: process.version,
    created: new Date().toISOString(),
    command: ['npm', 'run', 'render', '--', ...options.argv],
    clips,
    outputs,
  };
  const name = `manifest${options.suffix}.json`;
  writeFileSync(join(outDir, name), JSON.stringify(manifest, null, 2) + '\n');
  return name;
}
