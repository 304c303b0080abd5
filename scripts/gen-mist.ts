/**
 * Regenerate the precomputed micro-droplet normal map (paper §4.2):
 *
 *   npm run gen:mist [-- --drops 10000000 --seed 1 --size 1024 --out public/textures/microdroplets.png]
 *
 * Rains the drops, bakes the texture, writes the PNG and a JSON sidecar (channel layout, scale of
 * the thickness channel, statistics), and prints the statistics as JSON.
 */
import { writeFileSync } from 'node:fs';
import { deflateSync } from 'node:zlib';
import { bakeMist } from '../src/mist/bake';
import { DEFAULT_MIST_PARAMS, generateMist, mistStatistics } from '../src/mist/generate';
import { encodePng } from '../src/mist/png';

function option(name: string, fallback: string): string {
  const at = process.argv.indexOf(`--${name}`);
  return at >= 0 && at + 1 < process.argv.length ? process.argv[at + 1] : fallback;
}

const drops = Number(option('drops', String(DEFAULT_MIST_PARAMS.drops)));
const seed = Number(option('seed', String(DEFAULT_MIST_PARAMS.seed)));
// 1024²: about 2 million drops on the tile leave nearly every texel partly wet, so the map is
// close to incompressible: 2048² (49 µm texels, the mean drop ~0.8 texel across) encodes to
// 14.7 MB, over the 8 MB asset budget; 1024² (98 µm texels) fits. The mean drop is then smaller
// than a texel and only the larger ones (up to ~0.55 mm across) are resolved, which the renderer
// treats as it treats micro-droplets at driving distance: as averaged coverage and normals.
const size = Number(option('size', '1024'));
const out = option('out', 'public/textures/microdroplets.png');

const started = performance.now();
const mist = generateMist({ drops, seed });
const generated = performance.now();
const baked = bakeMist(mist, { size, contactAngle: mist.params.contactAngle });
const png = encodePng(size, size, baked.rgba, (data) => deflateSync(data, { level: 9 }));
writeFileSync(out, png);
const finished = performance.now();

const stats = mistStatistics(mist);
const tile = mist.params.tileSize;
const report = {
  rained: stats.rained,
  count: stats.count,
  survivingFraction: stats.survivingFraction,
  coverage: stats.coverage,
  meanRadius_um: stats.meanRadius * 1e6,
  maxRadius_um: stats.maxRadius * 1e6,
  waterDepth_um: stats.waterDepth * 1e6,
  merges: mist.merges,
  cascades: mist.cascades,
  seed,
  tileSize_m: tile,
  size,
  maxHeight_um: baked.maxHeight * tile * 1e6,
  pngBytes: png.length,
  generateSeconds: (generated - started) / 1000,
  bakeAndEncodeSeconds: (finished - generated) / 1000,
  seconds: (finished - started) / 1000,
};
const sidecar = {
  texture: out.split('/').pop(),
  layout:
    'RGBA8: RG = mean normal xy * 0.5 + 0.5 (flat 128,128; +x right, +y up the image), B = thickness / maxHeight, A = water coverage',
  tileSize_m: tile,
  maxHeight_m: baked.maxHeight * tile,
  contactAngle_deg: (mist.params.contactAngle * 180) / Math.PI,
  params: mist.params,
  // timings left out so that regenerating with the same seed reproduces the file byte for byte
  statistics: { ...report, generateSeconds: undefined, bakeAndEncodeSeconds: undefined, seconds: undefined },
};
writeFileSync(out.replace(/\.png$/, '.json'), JSON.stringify(sidecar, null, 2) + '\n');
console.log(JSON.stringify(report, null, 2));
