import { Vector2, Vector4 } from 'three';
import type { GlassShape } from '../sim/formulas/glass';
import glassChunk from './glass.glsl?raw';

/** The GLSL of the glass surface (glassPoint, glassNormal, …); prepend it to a shader that uses them. */
export const GLASS_GLSL = glassChunk;

/**
 * The uniforms of glass.glsl, created once and shared by every material that places things on the
 * glass. The glass shape lives only here, so changing tilt or curvature rebuilds no geometry.
 */
export class GlassUniforms {
  /** (sin tilt, cos tilt, curvature radius m, unused). */
  readonly uGlassShape = { value: new Vector4(Math.SQRT1_2, Math.SQRT1_2, 0, 0) };
  /** (width, height), m. */
  readonly uGlassSize = { value: new Vector2(1, 0.5) };

  update(shape: GlassShape): void {
    this.uGlassShape.value.set(Math.sin(shape.tilt), Math.cos(shape.tilt), shape.curvatureRadius, 0);
    this.uGlassSize.value.set(shape.width, shape.height);
  }
}
