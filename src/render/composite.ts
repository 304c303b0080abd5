import {
  BufferGeometry,
  DoubleSide,
  Float32BufferAttribute,
  GLSL3,
  Matrix4,
  Mesh,
  NoBlending,
  ShaderMaterial,
  Vector2,
  Vector3,
  type PerspectiveCamera,
  type Texture,
} from 'three';
import { GLASS_GLSL, type GlassUniforms } from './glassUniforms';
import vertexShader from './composite.vert?raw';
import fragmentShader from './composite.frag?raw';

/** What the debug view shows instead of the final image. */
export type DebugView = 'none' | 'drops' | 'trail' | 'mist';
const DEBUG_VIEW_CODES: Record<DebugView, number> = { none: 0, drops: 1, trail: 2, mist: 3 };

const ACROSS_SEGMENTS = 96; // the glass bends only across; up the slope it is straight
const UP_SEGMENTS = 2;

/**
 * The glass itself: a grid over glass UV that the vertex shader bends onto the windshield, with the
 * composite material that refracts the background through the drop normal map and the
 * micro-droplet layer. Draws into whatever target is current, with the view camera.
 */
export class GlassComposite {
  readonly mesh: Mesh;
  private readonly geometry = new BufferGeometry();
  private readonly material: ShaderMaterial;
  private readonly uniforms: {
    uDropMap: { value: Texture | null };
    uTrailMap: { value: Texture | null };
    uMistMap: { value: Texture | null };
    uBackground: { value: Texture | null };
    uBlurFine: { value: Texture | null };
    uBlurCoarse: { value: Texture | null };
    uViewProjection: { value: Matrix4 };
    uBackgroundScale: { value: Vector2 };
    uRefraction: { value: Vector2 };
    uMist: { value: Vector3 };
    uSpecular: { value: number };
    uSunDirection: { value: Vector3 };
    uDebugView: { value: number };
    uFrit: { value: Vector2 };
  };
  /** Width of the solid black frit band, m (shared with the wiper, which hides behind it). */
  readonly fritSolid = { value: 0.012 };

  constructor(glass: GlassUniforms) {
    const positions: number[] = [];
    const uvs: number[] = [];
    const index: number[] = [];
    for (let j = 0; j <= UP_SEGMENTS; j++) {
      for (let i = 0; i <= ACROSS_SEGMENTS; i++) {
        const s = i / ACROSS_SEGMENTS;
        const t = j / UP_SEGMENTS;
        positions.push(s, t, 0);
        uvs.push(s, t);
      }
    }
    const row = ACROSS_SEGMENTS + 1;
    for (let j = 0; j < UP_SEGMENTS; j++) {
      for (let i = 0; i < ACROSS_SEGMENTS; i++) {
        const a = j * row + i;
        index.push(a, a + 1, a + row, a + 1, a + row + 1, a + row);
      }
    }
    this.geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
    this.geometry.setAttribute('uv', new Float32BufferAttribute(uvs, 2));
    this.geometry.setIndex(index);

    this.uniforms = {
      uDropMap: { value: null },
      uTrailMap: { value: null },
      uMistMap: { value: null },
      uBackground: { value: null },
      uBlurFine: { value: null },
      uBlurCoarse: { value: null },
      uViewProjection: { value: new Matrix4() },
      uBackgroundScale: { value: new Vector2(1, 1) },
      uRefraction: { value: new Vector2(1.25, 1.3) },
      uMist: { value: new Vector3(1, 0.1, 1) },
      uSpecular: { value: 1 },
      uSunDirection: { value: new Vector3(0, 0.94, -0.34).normalize() },
      uDebugView: { value: 0 },
      uFrit: { value: new Vector2(this.fritSolid.value, 0.02) },
    };
    this.material = new ShaderMaterial({
      name: 'GlassComposite',
      glslVersion: GLSL3,
      vertexShader: GLASS_GLSL + vertexShader,
      fragmentShader: GLASS_GLSL + fragmentShader,
      uniforms: { ...this.uniforms, uGlassShape: glass.uGlassShape, uGlassSize: glass.uGlassSize },
      side: DoubleSide,
      blending: NoBlending,
      depthTest: false,
      depthWrite: false,
    });
    this.mesh = new Mesh(this.geometry, this.material);
    this.mesh.frustumCulled = false;
    this.mesh.matrixAutoUpdate = false;
  }

  setLayers(dropMap: Texture, trailMap: Texture, mistMap: Texture, blurFine: Texture, blurCoarse: Texture): void {
    const u = this.uniforms;
    u.uDropMap.value = dropMap;
    u.uTrailMap.value = trailMap;
    u.uMistMap.value = mistMap;
    u.uBlurFine.value = blurFine;
    u.uBlurCoarse.value = blurCoarse;
  }

  /** The background picture and its aspect; the picture covers the viewport (cropped, never stretched). */
  setBackground(texture: Texture, pictureAspect: number, viewportAspect: number): void {
    this.uniforms.uBackground.value = texture;
    const ratio = viewportAspect / Math.max(pictureAspect, 1e-6);
    this.uniforms.uBackgroundScale.value.set(Math.min(1, ratio), Math.min(1, 1 / ratio));
  }

  /** The camera whose image the background picture is (after its matrices are up to date). */
  setBackgroundCamera(camera: PerspectiveCamera): void {
    this.uniforms.uViewProjection.value.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
  }

  /** Contrast (1 = as is) and brightness (1 = as is) of what is seen through water. */
  setRefraction(contrast: number, brightness: number): void {
    this.uniforms.uRefraction.value.set(contrast, brightness);
  }

  /** Micro-droplet layer: amount 0…1 (0 = off), tile size m, texels across a tile. */
  setMist(amount: number, tileSize: number, texelsPerTile: number): void {
    this.uniforms.uMist.value.set(amount, tileSize, texelsPerTile);
  }

  /** Strength of the sun glint (0 = off) and the direction towards the sun (world, normalised here). */
  setSpecular(strength: number, sunDirection?: Vector3): void {
    this.uniforms.uSpecular.value = strength;
    if (sunDirection) this.uniforms.uSunDirection.value.copy(sunDirection).normalize();
  }

  setDebugView(view: DebugView): void {
    this.uniforms.uDebugView.value = DEBUG_VIEW_CODES[view];
  }

  dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}
