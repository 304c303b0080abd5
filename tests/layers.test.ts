import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { dirname, relative, resolve, sep } from 'node:path';
import { describe, expect, it } from 'vitest';

const root = resolve(__dirname, '../..');
const src = resolve(root, 'src');

/**
 * The layers of src, lowest first: a file may import from its own layer and the layers below,
 * never from one above. What flows down is calls and data: the widget drives the backgrounds and
 * the renderer, the renderer reads the simulation; nothing below knows who sits above it.
 *   sim         the droplet simulation, and the describe-a-value helpers every layer reports with
 *   mist        the offline micro-droplet map generator (run by scripts/gen-mist.ts; pure like sim)
 *   render      the WebGL2 renderer, its look settings (LOOK_SPECS), the BackgroundSource interface
 *   background  the sources of the picture behind the glass
 *   widget      the player, the controller, the element and its panel
 *   app         what is built on the widget: the demo, the validation page, examples, recording,
 *               and the library's entry files at the root of src
 * Files outside src (tests, scripts) may import anything; src never imports them.
 */
const LAYERS: ReadonlyArray<readonly [layer: string, folders: readonly string[]]> = [
  ['sim', ['sim']],
  ['mist', ['mist']],
  ['render', ['render']],
  ['background', ['background']],
  ['widget', ['widget']],
  ['app', ['demo', 'validation', 'examples', 'record', 'pages', 'entries', '.']],
];
/** Layers that must run without a DOM or three.js (in Node as in a browser). */
const PURE = new Set(['sim', 'mist']);

const rank = new Map<string, number>();
LAYERS.forEach(([, folders], i) => folders.forEach((folder) => rank.set(folder, i)));

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = resolve(dir, name);
    return statSync(path).isDirectory() ? files(path) : /\.(ts|js)$/.test(name) ? [path] : [];
  });
}

/** The folder right under src that holds `path`, or is it ('.' for a file at the root of src). */
function topFolder(path: string): string {
  const parts = relative(src, path).split(sep);
  if (parts.length > 1) return parts[0];
  return existsSync(path) && statSync(path).isDirectory() ? parts[0] : '.';
}

/** Every module specifier a file imports or re-exports (static and dynamic). */
function specifiers(text: string): string[] {
  const found = [...text.matchAll(/(?:^|[\s;])(?:import|export)\s[^'"]*?from\s*['"]([^'"]+)['"]/g)].map((m) => m[1]);
  found.push(...[...text.matchAll(/(?:^|[\s;])import\s*['"]([^'"]+)['"]/g)].map((m) => m[1]));
  found.push(...[...text.matchAll(/\bimport\(\s*['"]([^'"]+)['"]\s*\)/g)].map((m) => m[1]));
  return found;
}

const layerOf = (folder: string): string => LAYERS[rank.get(folder)!][0];

describe('layers point down', () => {
  const all = files(src);

  it('every folder of src has a layer', () => {
    const unplaced = [...new Set(all.map(topFolder))].filter((folder) => !rank.has(folder));
    expect(unplaced, 'add new folders of src to LAYERS in tests/sim/purity.test.ts').toEqual([]);
  });

  it('no file imports from a layer above its own, or from outside src by path', () => {
    const problems: string[] = [];
    let relativeImports = 0;
    for (const file of all) {
      const from = topFolder(file);
      if (!rank.has(from)) continue;
      for (const spec of specifiers(readFileSync(file, 'utf8'))) {
        if (!spec.startsWith('.')) continue;
        relativeImports++;
        const target = resolve(dirname(file), spec.replace(/\?.*$/, ''));
        const name = relative(root, file);
        if (!target.startsWith(src + sep)) {
          problems.push(`${name} imports ${spec}, outside src`);
          continue;
        }
        const to = topFolder(target);
        if ((rank.get(to) ?? Infinity) > rank.get(from)!) problems.push(`${name} (${layerOf(from)}) imports ${spec} (${rank.has(to) ? layerOf(to) : to})`);
      }
    }
    expect(relativeImports).toBeGreaterThan(100); // the scan sees the imports at all
    expect(problems).toEqual([]);
  });

  it('the rule catches an upward import', () => {
    // the same check on a made-up render file importing the widget
    const file = resolve(src, 'render/made-up.ts');
    const [spec] = specifiers("import { WindshieldPlayer } from '../widget/player';");
    const to = topFolder(resolve(dirname(file), spec));
    expect(rank.get(to)!).toBeGreaterThan(rank.get(topFolder(file))!);
    expect(specifiers("export type { X } from './a';\nimport './b.css';\nconst m = import('../c');")).toEqual(['./a', './b.css', '../c']);
  });
});

describe('src/sim and src/mist are pure TypeScript', () => {
  it('import neither three.js nor the DOM, only their own modules and lower pure layers', () => {
    const pure = files(src).filter((file) => PURE.has(layerOf(topFolder(file))));
    expect(pure.length).toBeGreaterThan(12);
    for (const file of pure) {
      const text = readFileSync(file, 'utf8');
      const name = relative(root, file);
      for (const spec of specifiers(text)) expect(spec, `${name} imports ${spec}`).toMatch(/^\.\.?\//);
      expect(text, name).not.toMatch(/\b(document|window|navigator|requestAnimationFrame|HTMLElement)\b/);
    }
  });
});

describe('the lil-gui stylesheet kept in src/widget', () => {
  it('is the installed lil-gui stylesheet, byte for byte after its header', () => {
    const kept = readFileSync(resolve(src, 'widget/lil-gui.min.css'), 'utf8').replace(/^\/\*[^]*?\*\/\n/, '');
    const installed = readFileSync(resolve(root, 'node_modules/lil-gui/dist/lil-gui.min.css'), 'utf8');
    expect(kept).toBe(installed);
  });
});
