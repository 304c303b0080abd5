import { BufferGeometry, CustomBlending, DoubleSide, Float32BufferAttribute, GLSL3, Mesh, OneFactor, OneMinusSrcAlphaFactor, ShaderMaterial, SrcAlphaFactor, Vector4 } from 'three';
import type { GlassUniforms } from './glassUniforms';
import { resolveIncludes } from './shaderIncludes';
import type { WiperView } from './types';
import vertexShader from './wiper.vert?raw';
import fragmentShader from './wiper.frag?raw';

const SEGMENTS = 24; // along the arm and blade, so they follow the glass's curve

/**
 * The wiper arm and blade, drawn over the glass at `sim.wiper.angle`. The geometry is built once in
 * the blade's own frame (radial fraction, lateral offset, part); the vertex shader turns it about
 * the pivot and lays it on the glass, so a moving blade uploads nothing but two uniforms.
 */
export class WiperMesh {
  readonly mesh: Mesh;
  private readonly geometry = new BufferGeometry();
  private readonly material: ShaderMaterial;
  private readonly uWiper = { value: new Vector4() };
  private readonly uWiperAngle = { value: 0 };

  constructor(glass: GlassUniforms, fritSolid: { value: number }) {
    const positions: number[] = [];
    const index: number[] = [];
    // drawn back to front as seen from inside the car: arm (farthest out), frame, rubber
    for (let part = 0; part < 3; part++) {
      const first = positions.length / 3;
      for (let i = 0; i <= SEGMENTS; i++) {
        const f = i / SEGMENTS;
        positions.push(f, -1, part, f, 1, part);
      }
      for (let i = 0; i < SEGMENTS; i++) {
        const a = first + 2 * i;
        index.push(a, a + 2, a + 1, a + 1, a + 2, a + 3);
      }
    }
    this.geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
    this.geometry.setIndex(index);
    this.material = new ShaderMaterial({
      name: 'Wiper',
      glslVersion: GLSL3,
      vertexShader: resolveIncludes(vertexShader, 'wiper.vert'),
      fragmentShader: resolveIncludes(fragmentShader, 'wiper.frag'),
      uniforms: {
        uGlassShape: glass.uGlassShape,
        uGlassSize: glass.uGlassSize,
        uWiper: this.uWiper,
        uWiperAngle: this.uWiperAngle,
        uFritSolid: fritSolid,
      },
      side: DoubleSide,
      // over the glass by the edge coverage (sRGB values blended: the 1-pixel fringe only); three
      // turns NormalBlending off on opaque materials, so the factors are given here
      blending: CustomBlending,
      blendSrc: SrcAlphaFactor,
      blendDst: OneMinusSrcAlphaFactor,
      blendSrcAlpha: OneFactor,
      blendDstAlpha: OneMinusSrcAlphaFactor,
      depthTest: false,
      depthWrite: false,
    });
    this.mesh = new Mesh(this.geometry, this.material);
    this.mesh.frustumCulled = false;
    this.mesh.matrixAutoUpdate = false;
    this.mesh.renderOrder = 2; // after the glass and the drops
  }

  /** Follows the blade. */
  update(wiper: WiperView): void {
    this.uWiper.value.set(wiper.pivotU, wiper.pivotV, wiper.innerRadius, wiper.outerRadius);
    this.uWiperAngle.value = wiper.angle;
    this.mesh.visible = wiper.outerRadius > wiper.innerRadius;
  }

  dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}
