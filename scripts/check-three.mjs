// `npm run check:three`: is the registry's latest three.js the one the consumer test runs
// (devDependency three-latest) and inside the peer range? Needs the network, so it is not part
// of `npm test`; run it before a release. Exit status 1 when either is no longer so.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import semver from 'semver';

const pkg = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8'));
const range = pkg.peerDependencies.three;
const tested = pkg.devDependencies['three-latest'].replace(/^npm:three@/, '');
const latest = execFileSync('npm', ['view', 'three', 'version'], { encoding: 'utf8' }).trim();
const admitted = semver.satisfies(latest, range);
console.log(`three on the registry: ${latest}; peer range ${range} ${admitted ? 'admits' : 'does not admit'} it; the consumer test runs ${tested}`);
if (!admitted || latest !== tested) {
  console.log('bump devDependencies.three-latest to it, widen the peer range, and run tests/package/consumer.test.ts');
  process.exitCode = 1;
}
