import { existsSync, statSync } from 'node:fs';
import { dirname, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { headingAnchors, linkTargets, markdownFiles, readDoc, root, withoutCode } from './markdown';

/** A link that leaves the repository (a web address, mail) or is only an anchor on the same page. */
const external = (target: string): boolean => /^[a-z][a-z0-9+.-]*:/i.test(target);

describe('links in the README and docs/', () => {
  const files = markdownFiles();

  it('finds the README and the docs', () => {
    expect(files).toContain('README.md');
    expect(files.filter((file) => file.startsWith('docs')).length).toBeGreaterThan(0);
  });

  for (const file of files) {
    it(`every relative link in ${file} points to a file or folder of the repository, and every anchor to a heading there`, () => {
      const broken: string[] = [];
      for (const target of linkTargets(readDoc(file))) {
        if (external(target)) continue;
        const [path, anchor] = target.split('#', 2) as [string, string | undefined];
        const resolved = path === '' ? resolve(root, file) : resolve(root, dirname(file), decodeURIComponent(path));
        const inside = !relative(root, resolved).startsWith('..');
        if (!inside || !existsSync(resolved)) {
          broken.push(`${target} (no such file)`);
          continue;
        }
        if (anchor && resolved.endsWith('.md') && statSync(resolved).isFile()) {
          const anchors = headingAnchors(readDoc(relative(root, resolved)));
          if (!anchors.has(anchor.toLowerCase())) broken.push(`${target} (no such heading)`);
        }
      }
      expect(broken).toEqual([]);
    });
  }

  // the dated notes in docs/notes/ may go stale honestly; the README and the docs may not
  for (const file of files.filter((f) => !f.startsWith('docs/notes/'))) {
    it(`every repository path ${file} names in code (\`src/…\`, \`tests/…\`, \`scripts/…\`, \`docs/…\`) exists`, () => {
      const text = withoutCode(readDoc(file));
      const missing = [...text.matchAll(/`((?:src|tests|scripts|docs|\.ci)\/[\w./-]+)`/g)]
        .map((m) => m[1])
        .filter((path) => !existsSync(resolve(root, path)));
      expect(missing).toEqual([]);
    });
  }
});
