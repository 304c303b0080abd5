import { CustomBlending, DoubleSide, GLSL3, LessEqualDepth, Mesh, OneFactor, OneMinusSrcAlphaFactor, ShaderMaterial, SrcAlphaFactor } from 'three';
import type { DropBuffer } from './dropBuffer';
import type { LensUniforms } from './composite';
import { resolveIncludes } from './shaderIncludes';
import vertexShader from './dropLens.vert?raw';
import fragmentShader from './dropLens.frag?raw';

/**
 * The drops, drawn over the glass: each drop's quad works out its own water surface and refracts
 * the background through it, blended by its coverage. Drawing only the drops' own pixels, instead
 * of a branch in the glass's shader, keeps the glass cheap on a software renderer, which runs every
 * branch for every pixel; and with the surface computed in place no screen-size normal map is
 * drawn, cleared or read (DropNormalMap remains for the 'drops' debug view). Where drops overlap,
 * the target's depth buffer keeps the thicker water (depth = 1 − thickness / 1 cm); without one,
 * the later drop is drawn over the earlier.
 */
export class DropLenses {
  readonly mesh: Mesh;
  private readonly material: ShaderMaterial;

  constructor(drops: DropBuffer, lens: LensUniforms, pixelAngle: { value: number }) {
    this.material = new ShaderMaterial({
      name: 'DropLenses',
      glslVersion: GLSL3,
      vertexShader: resolveIncludes(vertexShader, 'dropLens.vert'),
      fragmentShader: resolveIncludes(fragmentShader, 'dropLens.frag'),
      uniforms: { ...drops.uniforms, ...lens, uPixelAngle: pixelAngle },
      side: DoubleSide,
      // (three turns NormalBlending off on opaque materials; the lenses must stay in the opaque
      // list, drawn in renderOrder between the glass and the wiper)
      blending: CustomBlending,
      blendSrc: SrcAlphaFactor,
      blendDst: OneMinusSrcAlphaFactor,
      // coverage adds up as "over" does: an opaque target stays opaque, and a transparent one (the
      // focus's drop layer) holds the drops premultiplied, with their coverage in A
      blendSrcAlpha: OneFactor,
      blendDstAlpha: OneMinusSrcAlphaFactor,
      depthTest: true,
      depthWrite: true,
      depthFunc: LessEqualDepth,
    });
    this.mesh = new Mesh(drops.geometry, this.material);
    this.mesh.frustumCulled = false;
    this.mesh.matrixAutoUpdate = false;
    this.mesh.renderOrder = 1; // over the glass, under the wiper
  }

  dispose(): void {
    this.material.dispose();
  }
}
