import { CustomBlending, DoubleSide, GLSL3, LessDepth, Mesh, OneMinusSrcAlphaFactor, ShaderMaterial, SrcAlphaFactor, type Texture } from 'three';
import { DROP_DATA_GLSL, DROP_QUAD_GLSL, type DropBuffer } from './dropBuffer';
import { LENS_GLSL, type LensUniforms } from './composite';
import { GLASS_GLSL } from './glassUniforms';
import vertexShader from './dropLens.vert?raw';
import fragmentShader from './dropLens.frag?raw';

/**
 * The drops drawn over the glass: each drop's quad (the same as in the drop normal map) refracts
 * the background through the normal map's texel under it, blended by its coverage. Drawing only
 * the drops' own pixels, instead of a branch in the glass's shader, is what keeps the glass cheap
 * on a software renderer, which runs every branch for every pixel. Overlapping quads blend once:
 * every lens fragment has the same depth and the depth test passes the first only (where the
 * target has a depth buffer; without one, the antialiased rims of overlapping drops blend twice).
 */
export class DropLenses {
  readonly mesh: Mesh;
  private readonly material: ShaderMaterial;
  private readonly uDropMap = { value: null as Texture | null };

  constructor(drops: DropBuffer, lens: LensUniforms, pixelAngle: { value: number }) {
    this.material = new ShaderMaterial({
      name: 'DropLenses',
      glslVersion: GLSL3,
      vertexShader: GLASS_GLSL + DROP_DATA_GLSL + DROP_QUAD_GLSL + vertexShader,
      fragmentShader: GLASS_GLSL + LENS_GLSL + fragmentShader,
      uniforms: { ...drops.uniforms, ...lens, uPixelAngle: pixelAngle, uDropMap: this.uDropMap },
      side: DoubleSide,
      // (three turns NormalBlending off on opaque materials; the lenses must stay in the opaque
      // list, drawn in renderOrder between the glass and the wiper)
      blending: CustomBlending,
      blendSrc: SrcAlphaFactor,
      blendDst: OneMinusSrcAlphaFactor,
      depthTest: true,
      depthWrite: true,
      depthFunc: LessDepth,
    });
    this.mesh = new Mesh(drops.geometry, this.material);
    this.mesh.frustumCulled = false;
    this.mesh.matrixAutoUpdate = false;
    this.mesh.renderOrder = 1; // over the glass, under the wiper
  }

  /** The drop normal map of this frame (DropNormalMap.texture). */
  setDropMap(texture: Texture): void {
    this.uDropMap.value = texture;
  }

  dispose(): void {
    this.material.dispose();
  }
}
