/**
 * Reading the README and docs/*.md as the tests need them: a named block between
 * `<!-- name:start -->` and `<!-- name:end -->`, a section under a heading, links and headings.
 */
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';

export const root = resolve(import.meta.dirname, '../..');

/** A markdown file of the repository, by its path from the root ('README.md', 'docs/parameters.md'). */
export function readDoc(file: string): string {
  return readFileSync(resolve(root, file), 'utf8');
}

/** README.md and every .md file under docs/, as paths from the root. */
export function markdownFiles(): string[] {
  const found = ['README.md'];
  const walk = (dir: string): void => {
    for (const name of readdirSync(resolve(root, dir)).sort()) {
      const path = join(dir, name);
      if (statSync(resolve(root, path)).isDirectory()) walk(path);
      else if (name.endsWith('.md')) found.push(path);
    }
  };
  if (existsSync(resolve(root, 'docs'))) walk('docs');
  return found;
}

/** The text between `<!-- name:start -->` and `<!-- name:end -->` in `file`. */
export function namedSection(file: string, name: string): string {
  const text = readDoc(file);
  const start = text.indexOf(`<!-- ${name}:start -->`);
  const end = text.indexOf(`<!-- ${name}:end -->`);
  if (start < 0 || end < start) throw new Error(`${file} has no ${name} section`);
  return text.slice(start, end);
}

/** The code inside the one fenced block of the named section of `file` (the README by default). */
export function namedBlock(name: string, file = 'README.md'): string {
  const block = new RegExp(`<!-- ${name}:start -->\\s*\`\`\`\\w*\\n([\\s\\S]*?)\`\`\`\\s*<!-- ${name}:end -->`).exec(readDoc(file));
  if (!block) throw new Error(`${file} has no ${name} block`);
  return block[1];
}

/** The text under the heading `title` (any level), up to the next heading of the same or a higher level. */
export function sectionUnder(markdown: string, title: string): string {
  const lines = withoutCode(markdown).split('\n');
  const original = markdown.split('\n');
  const at = lines.findIndex((line) => /^#{1,6} /.test(line) && line.replace(/^#+ /, '').trim() === title);
  if (at < 0) throw new Error(`no heading "${title}"`);
  const level = /^#+/.exec(lines[at])![0].length;
  let end = at + 1;
  while (end < lines.length && !(/^#{1,6} /.test(lines[end]) && /^#+/.exec(lines[end])![0].length <= level)) end++;
  return original.slice(at + 1, end).join('\n');
}

/** The fenced code blocks of `markdown`, their contents. */
export function codeBlocks(markdown: string): string[] {
  return [...markdown.matchAll(/^```[^\n]*\n([\s\S]*?)^```/gm)].map((m) => m[1]);
}

/** `markdown` with fenced code blocks blanked (their lines kept, empty), so a `#` in code is no heading. */
export function withoutCode(markdown: string): string {
  return markdown.replace(/^```[^\n]*\n[\s\S]*?^```/gm, (block) => block.replace(/[^\n]/g, ''));
}

/** The targets of the markdown links and images of `markdown`, outside code blocks and code spans. */
export function linkTargets(markdown: string): string[] {
  const text = withoutCode(markdown).replace(/`[^`\n]*`/g, '');
  return [...text.matchAll(/!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\)/g)].map((m) => m[1]);
}

/** The anchors GitHub gives the headings of `markdown` (lower case, punctuation dropped, spaces to hyphens, repeats numbered). */
export function headingAnchors(markdown: string): Set<string> {
  const anchors = new Set<string>();
  const seen = new Map<string, number>();
  for (const line of withoutCode(markdown).split('\n')) {
    const heading = /^#{1,6} +(.*?) *#*$/.exec(line);
    if (!heading) continue;
    const slug = heading[1]
      .replace(/<[^>]+>/g, '')
      .toLowerCase()
      .replace(/[^\p{L}\p{N}\p{M} _-]/gu, '')
      .replace(/ /g, '-');
    const count = seen.get(slug) ?? 0;
    seen.set(slug, count + 1);
    anchors.add(count === 0 ? slug : `${slug}-${count}`);
  }
  return anchors;
}

/** The rows of the first markdown table in `text`, as arrays of trimmed cells (the header and rule left out). */
export function tableRows(text: string): string[][] {
  const lines = text.split('\n');
  const first = lines.findIndex((line, i) => line.startsWith('|') && /^\|[\s|:-]+\|$/.test(lines[i + 1] ?? ''));
  if (first < 0) throw new Error('no table');
  const rows: string[][] = [];
  for (let i = first + 2; i < lines.length && lines[i].startsWith('|'); i++) {
    rows.push(lines[i].slice(1, -1).split(/(?<!\\)\|/).map((cell) => cell.trim()));
  }
  return rows;
}
