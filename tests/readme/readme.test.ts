import { readFileSync, writeFileSync, rmSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { PARAM_NAMES, PARAM_SPECS, type ParamName } from '../../src/sim/params';
import { WindshieldRainElement } from '../../src/widget/element';
import { SCENE_SETTLE } from '../../src/widget/playerOptions';
import { baseSceneParams } from '../../src/widget/presets';
import { codeBlocks, namedBlock, namedSection, readDoc, root, sectionUnder, tableRows } from './markdown';
import { paramTableRows } from './param-table';

const readme = readDoc('README.md');

/** The simulation parameter each attribute of the element sets (the rest are glass, source, map, settle, flags, look). */
const ATTRIBUTE_PARAMS: Record<string, ParamName> = {
  rain: 'rainRate',
  speed: 'carSpeed',
  crosswind: 'crosswind',
  wiper: 'wiperMode',
  'wiper-interval': 'wiperInterval',
  'time-scale': 'timeScale',
  seed: 'seed',
};

describe('README and docs tell the truth', () => {
  it('docs/parameters.md lists every parameter with its unit, default and range exactly as PARAM_SPECS defines them, and no other', () => {
    const table = namedSection('docs/parameters.md', 'params');
    const rows = paramTableRows();
    for (const row of rows) expect(table).toContain(row);
    expect(tableRows(table)).toHaveLength(PARAM_NAMES.length);
    expect(readme).toContain(`The table of all ${PARAM_NAMES.length}`);
  });

  it('the Simulation API example runs as printed', async () => {
    const code = namedBlock('example').replace("from 'windshield-rain/sim'", `from '${resolve(root, 'src/entries/sim').replaceAll('\\', '/')}'`);
    const file = resolve(import.meta.dirname, 'example.generated.ts');
    writeFileSync(file, code);
    const log = vi.spyOn(console, 'log').mockImplementation(() => {});
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    try {
      await import(/* @vite-ignore */ file);
      expect(log).toHaveBeenCalled();
      // the example's deliberate bad value is the only warning
      expect(warn).toHaveBeenCalledTimes(1);
      expect(String(warn.mock.calls[0][0])).toContain('rainRate: -1 mm/h is outside [0, 500] mm/h');
    } finally {
      log.mockRestore();
      warn.mockRestore();
      rmSync(file, { force: true });
    }
  });

  it('prints the own-scene example exactly as src/examples/ownScene.ts (which a browser test runs)', () => {
    const source = readFileSync(resolve(root, 'src/examples/ownScene.ts'), 'utf8');
    // the example imports the package's entry by path (src/entries/index.ts, formerly src/lib.ts)
    expect(namedBlock('own-scene')).toBe(source.replace(/from '\.\.\/(?:lib|entries(?:\/index)?)'/, "from 'windshield-rain'"));
  });

  it('the Quick start section gives `npm install && npm start` and `npm test` as commands in a code block', () => {
    const commands = codeBlocks(sectionUnder(readme, 'Quick start'))
      .flatMap((block) => block.split('\n'))
      .map((line) => line.replace(/#.*$/, '').trim());
    expect(commands).toContain('npm install && npm start');
    expect(commands).toContain('npm test');
  });

  it("the widget's attribute table names every observed attribute of <windshield-rain>, with the element's defaults and ranges", () => {
    const rows = tableRows(sectionUnder(readme, 'The widget'));
    const names = rows.flatMap((row) => [...row[0].matchAll(/`([\w-]+)`/g)].map((m) => m[1]));
    expect([...names].sort()).toEqual([...WindshieldRainElement.observedAttributes].sort());

    const defaults = baseSceneParams();
    const rowOf = (name: string): string[] => rows.find((row) => row[0] === `\`${name}\``)!;
    for (const [attribute, param] of Object.entries(ATTRIBUTE_PARAMS)) {
      const [, values, stated] = rowOf(attribute);
      expect(stated.replaceAll('`', ''), attribute).toBe(String(defaults[param]));
      const spec = PARAM_SPECS[param];
      if (spec.kind === 'choice') {
        expect([...values.matchAll(/`([\w-]+)`/g)].map((m) => m[1]), attribute).toEqual([...spec.options]);
      } else {
        const range = /(−?[\d.]+)–([\d.]+)/.exec(values);
        if (range) expect([Number(range[1].replace('−', '-')), Number(range[2])], attribute).toEqual([spec.min, spec.max]);
      }
    }
    expect(rowOf('settle')[2]).toBe(String(SCENE_SETTLE));
  });
});
