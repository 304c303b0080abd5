// docs/widget.md says what a windshield costs in memory (issue 27, item 13): a measured figure of
// JS heap per widget, how it was measured, and when (date and commit).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const doc = readFileSync(resolve(__dirname, '../../docs/widget.md'), 'utf8');

/** The text of the `## name` section (up to the next `## `). */
function section(name: string): string {
  const start = doc.indexOf(`\n## ${name}\n`);
  if (start < 0) return '';
  const end = doc.indexOf('\n## ', start + 1);
  return doc.slice(start, end < 0 ? undefined : end);
}

describe('docs/widget.md: memory per widget', () => {
  const text = section('Many per page');

  it('has the section', () => {
    expect(text).not.toBe('');
  });

  it('states the JS heap of one windshield in MB, with how, when and at which commit it was measured', () => {
    expect(text).toMatch(/\d+(?:\.\d+)?\s?MB of JS heap/);
    expect(text).toMatch(/heap snapshot|performance\.memory|getHeapUsage/);
    expect(text).toMatch(/\b20\d\d-\d\d-\d\d\b/);
    expect(text).toMatch(/\bcommit [0-9a-f]{7,40}\b/);
  });
});
