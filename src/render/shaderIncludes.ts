import dropData from './dropData.glsl?raw';
import dropQuad from './dropQuad.glsl?raw';
import dropShape from './dropShape.glsl?raw';
import glass from './glass.glsl?raw';
import lens from './lens.glsl?raw';

/**
 * The shared GLSL chunks by file name. A shader (or a chunk) names each chunk it uses on a line
 * of its own, `#include "glass.glsl"`; resolveIncludes() pastes it in at the first such line and
 * skips later ones, so the order of the lines does not matter and a chunk is never pasted twice.
 * (three.js's own `#include <name>` lines are left for three to resolve.)
 */
const CHUNKS: Readonly<Record<string, string>> = {
  'dropData.glsl': dropData,
  'dropQuad.glsl': dropQuad,
  'dropShape.glsl': dropShape,
  'glass.glsl': glass,
  'lens.glsl': lens,
};

const INCLUDE = /^[ \t]*#include[ \t]+"([^"]*)"[ \t]*(?:\/\/.*)?$/gm;

/**
 * `source` with every `#include "chunk.glsl"` line replaced by that chunk (its own includes first),
 * each chunk once. `name` labels the error thrown for a chunk that does not exist.
 */
export function resolveIncludes(source: string, name = 'shader'): string {
  const included = new Set<string>();
  const expand = (text: string, from: string): string =>
    text.replace(INCLUDE, (_line, chunk: string) => {
      const body = CHUNKS[chunk];
      if (body === undefined) {
        throw new Error(`${from}: #include "${chunk}" names no shader chunk (there are ${Object.keys(CHUNKS).join(', ')})`);
      }
      if (included.has(chunk)) return '';
      included.add(chunk);
      return expand(body, chunk);
    });
  return expand(source, name);
}

/**
 * A chunk's own GLSL, without the chunks it includes: for code that assembles its shaders by hand
 * from the exported chunks (GLASS_GLSL + DROP_DATA_GLSL + …).
 */
export function chunkAlone(chunk: string): string {
  const body = CHUNKS[chunk];
  if (body === undefined) throw new Error(`chunkAlone: no shader chunk "${chunk}"`);
  return body.replace(INCLUDE, '');
}
