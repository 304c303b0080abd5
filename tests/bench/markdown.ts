/**
 * `--markdown`: the benchmarks print their results as a markdown table for docs/performance.md,
 * after their usual JSON lines, with one line saying when, at which commit and on what machine.
 * Only the output's form: what is measured does not change.
 */
import { execFileSync } from 'node:child_process';
import os from 'node:os';

/** True when the command line asks for a markdown table (`npm run bench:sim -- --markdown`). */
export const MARKDOWN = process.argv.slice(2).includes('--markdown');

/** A column: its heading and how a result row shows in it. */
export interface Column<Row> {
  title: string;
  cell: (row: Row) => unknown;
}

/** A markdown table of `rows`; null and undefined cells print as "–". */
export function markdownTable<Row>(columns: Column<Row>[], rows: Row[]): string {
  const escape = (value: unknown): string => (value === null || value === undefined || value === '' ? '–' : String(value).replaceAll('|', '\\|'));
  const lines = [`| ${columns.map((c) => c.title).join(' | ')} |`, `|${columns.map(() => '---').join('|')}|`];
  for (const row of rows) lines.push(`| ${columns.map((c) => escape(c.cell(row))).join(' | ')} |`);
  return lines.join('\n');
}

/** A number with thousands separators (9,479), or "–". */
export function grouped(value: unknown): string {
  return typeof value === 'number' && Number.isFinite(value) ? value.toLocaleString('en-US') : '–';
}

/** A number with `digits` decimals (0.030), or "–". */
export function fixed(value: unknown, digits: number): string {
  return typeof value === 'number' && Number.isFinite(value) ? value.toFixed(digits) : '–';
}

/** The commit the benchmark ran at (`git rev-parse --short HEAD`, "+ changes" when the tree differs from it). */
function commit(): string {
  try {
    const head = execFileSync('git', ['rev-parse', '--short', 'HEAD'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
    const dirty = execFileSync('git', ['status', '--porcelain', '--untracked-files=no'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim() !== '';
    return dirty ? `${head} + uncommitted changes` : head;
  } catch {
    return 'unknown commit';
  }
}

/** "Measured 2026-12-24 at f7b7754; AMD EPYC (2 cores), Node v20.20.2, `npm run bench:sim -- --markdown`." */
export function provenance(command: string, extra = ''): string {
  const cpus = os.cpus();
  const model = cpus[0]?.model?.trim() || 'unknown CPU';
  const date = new Date().toISOString().slice(0, 10);
  return `Measured ${date} at ${commit()}; ${model} (${cpus.length} cores), Node ${process.version}${extra ? `, ${extra}` : ''}; \`${command}\`.`;
}

/** Prints the table and its provenance line, after a blank line. */
export function printMarkdown(table: string, command: string, extra = ''): void {
  console.log(`\n${table}\n\n${provenance(command, extra)}`);
}
