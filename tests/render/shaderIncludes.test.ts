// The shaders name the chunks they use (#include "chunk.glsl"); resolveIncludes pastes each once.
import { readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { chunkAlone, resolveIncludes } from '../../src/render/shaderIncludes';

const dir = resolve(import.meta.dirname, '../../src/render');
const shaders = readdirSync(dir).filter((f) => /\.(vert|frag)$/.test(f));
const read = (file: string): string => readFileSync(resolve(dir, file), 'utf8');
const count = (text: string, what: string): number => text.split(what).length - 1;

describe('resolveIncludes', () => {
  it('pastes every chunk a shader names, its own includes first, each once', () => {
    const vertex = resolveIncludes(read('dropLens.vert'), 'dropLens.vert');
    // dropQuad.glsl includes glass.glsl and dropData.glsl
    expect(count(vertex, 'vec3 glassPoint(vec2 s)')).toBe(1);
    expect(count(vertex, 'void fetchDrop()')).toBe(1);
    expect(vertex.indexOf('vec3 glassPoint(vec2 s)')).toBeLessThan(vertex.indexOf('DropQuad dropQuad()'));
    expect(vertex.indexOf('void fetchDrop()')).toBeLessThan(vertex.indexOf('DropQuad dropQuad()'));
    const fragment = resolveIncludes(read('dropLens.frag'), 'dropLens.frag');
    expect(count(fragment, 'uniform vec2 uGlassSize;')).toBe(1); // lens.glsl includes glass.glsl too
    expect(count(fragment, 'vec4 dropSurface(')).toBe(1);
  });

  it('resolves every shader in src/render, leaving only three.js’s own includes', () => {
    for (const file of shaders) {
      const resolved = resolveIncludes(read(file), file);
      expect(resolved, file).not.toMatch(/#include\s+"/);
      for (const line of resolved.split('\n').filter((l) => l.includes('#include'))) expect(line, file).toMatch(/#include <\w+>/);
    }
  });

  it('names the shader and the missing chunk in its error', () => {
    expect(() => resolveIncludes('#include "glass.glsl"\n#include "nope.glsl"\nvoid main() {}', 'test.frag')).toThrow(
      /test\.frag: #include "nope\.glsl" names no shader chunk/,
    );
    expect(() => chunkAlone('nope.glsl')).toThrow(/nope\.glsl/);
  });

  it('exports a chunk alone, without the chunks it includes', () => {
    expect(chunkAlone('lens.glsl')).toContain('vec3 throughWater(');
    expect(chunkAlone('lens.glsl')).not.toContain('vec3 glassPoint(');
    expect(chunkAlone('lens.glsl')).not.toMatch(/#include/);
  });

  it('the shared conversions live in one chunk: no shader writes them out again', () => {
    const sources = readdirSync(dir).filter((f) => /\.(vert|frag|glsl)$/.test(f)).map((f) => [f, read(f)] as const);
    for (const [file, text] of sources) {
      if (file === 'glass.glsl') continue;
      expect(text, file).not.toContain('0.5) * uGlassSize.x'); // glass UV → surface: glassSurface()
      expect(text, file).not.toMatch(/sqrt\(max\(1\.0 - dot\((\w+)\.xy, \1\.xy\)/); // normalFromTangential()
      expect(text, file).not.toMatch(/pow\([^)]*1\.0 \/ 2\.4/); // sRGB encode: three's or lens.glsl's
    }
  });
});
