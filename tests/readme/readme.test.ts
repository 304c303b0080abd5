import { readFileSync, writeFileSync, rmSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { paramTableRows } from './param-table';

const root = resolve(__dirname, '../..');
const readme = readFileSync(resolve(root, 'README.md'), 'utf8');

describe('README tells the truth', () => {
  it('lists every parameter with its unit, default and range exactly as PARAM_SPECS defines them', () => {
    const table = readme.slice(readme.indexOf('<!-- params:start -->'), readme.indexOf('<!-- params:end -->'));
    for (const row of paramTableRows()) expect(table).toContain(row);
  });

  it('the Simulation API example runs as printed', async () => {
    const block = /<!-- example:start -->\s*```ts\n([\s\S]*?)```/.exec(readme);
    expect(block).not.toBeNull();
    const code = block![1].replace("from 'windshield-rain/sim'", `from '${resolve(root, 'src/entries/sim').replaceAll('\\', '/')}'`);
    const file = resolve(__dirname, 'example.generated.ts');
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
    const block = /<!-- own-scene:start -->\s*```ts\n([\s\S]*?)```\s*<!-- own-scene:end -->/.exec(readme);
    expect(block).not.toBeNull();
    const source = readFileSync(resolve(root, 'src/examples/ownScene.ts'), 'utf8');
    expect(block![1]).toBe(source.replace("from '../lib'", "from 'windshield-rain'"));
  });

  it('quotes the quick-start commands', () => {
    expect(readme).toContain('npm install && npm start');
    expect(readme).toContain('npm test');
  });
});
