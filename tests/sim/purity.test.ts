import { readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const dir = resolve(__dirname, '../../src/sim');

describe('src/sim is pure TypeScript', () => {
  it('imports neither three.js nor the DOM, only its own modules', () => {
    const files = readdirSync(dir).filter((f) => f.endsWith('.ts'));
    expect(files.length).toBeGreaterThan(8);
    for (const file of files) {
      const text = readFileSync(resolve(dir, file), 'utf8');
      const imports = [...text.matchAll(/from\s+'([^']+)'/g)].map((m) => m[1]);
      for (const spec of imports) expect(spec, `${file} imports ${spec}`).toMatch(/^\.\//);
      expect(text, file).not.toMatch(/\b(document|window|navigator|requestAnimationFrame|HTMLElement)\b/);
    }
  });
});
