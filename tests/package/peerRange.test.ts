// The three.js peer range is what the consumer test proves (issue 25, item 2): its low end is the
// three-r170 the import-map page runs, and the newest version it admits is the three-latest the
// same page runs. `npm run check:three` compares three-latest with the registry.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import semver from 'semver';
import { describe, expect, it } from 'vitest';

const root = resolve(import.meta.dirname, '../..');
const json = (path: string): Record<string, any> => JSON.parse(readFileSync(resolve(root, path), 'utf8'));
const pkg = json('package.json');
const range: string = pkg.peerDependencies.three;
const oldest: string = json('node_modules/three-r170/package.json').version;
const newest: string = json('node_modules/three-latest/package.json').version;
const dev: string = json('node_modules/three/package.json').version;

describe('the three.js peer range', () => {
  it('starts at the oldest three the consumer test runs', () => {
    expect(semver.satisfies(oldest, range)).toBe(true);
    expect(semver.minVersion(range)?.version).toBe(oldest);
  });

  it('admits the newest three the consumer test runs, the one the repository builds with, and nothing newer', () => {
    expect(semver.satisfies(newest, range)).toBe(true);
    expect(semver.satisfies(dev, range)).toBe(true);
    expect(semver.satisfies(semver.inc(newest, 'minor')!, range)).toBe(false);
  });

  it('names the installed versions in package.json', () => {
    expect(pkg.devDependencies['three-latest']).toBe(`npm:three@${newest}`);
    expect(pkg.devDependencies['three-r170']).toBe(`npm:three@${oldest}`);
  });
});
