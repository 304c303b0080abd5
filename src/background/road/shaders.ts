import noise from './noise.glsl?raw';

/** `source` with its `#include "noise.glsl"` line replaced by the road's value noise (three's own `#include <…>` lines are left to three). */
export function withNoise(source: string): string {
  return source.replace(/^[ \t]*#include[ \t]+"noise\.glsl"[ \t]*$/m, noise);
}
