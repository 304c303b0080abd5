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
  Vector4,
  type PerspectiveCamera,
  type Texture,
} from 'three';
import type { GlassUniforms } from './glassUniforms';
import type { DebugView } from './settings';
import { chunkAlone, resolveIncludes } from './shaderIncludes';
import vertexShader from './composite.vert?raw';
import fragmentShader from './composite.frag?raw';

/** GLSL of the water lens, frit and sRGB encode (lens.glsl); after GLASS_GLSL, in fragment shaders. */
export const LENS_GLSL = chunkAlone('lens.glsl');

/** composite.frag's DEBUG_VIEW value of each debug view (the views themselves: settings.ts). */
const DEBUG_VIEW_CODES: Record<DebugView, number> = { none: 0, drops: 1, trail: 2, mist: 3 };

const ACROSS_SEGMENTS = 96; // the glass bends only across; up the slope it is straight
const UP_SEGMENTS = 2;
/** Frit band the border strips cover beyond the frit itself, in pixels at the glass centre (its antialiasing, and oblique edges). */
const FRIT_MARGIN_PIXELS = 6;

/** The uniforms of lens.glsl (and glass.glsl), shared with the drops drawn over the glass. */
export interface LensUniforms {
  uBackground: { value: Texture | null };
  uHaze: { value: Texture | null };
  uAmbient: { value: Texture | null };
  uViewProjection: { value: Matrix4 };
  uBackgroundScale: { value: Vector2 };
  uRefraction: { value: Vector2 };
  uSpecular: { value: number };
  uSunDirection: { value: Vector3 };
  uFrit: { value: Vector2 };
  uGlassShape: { value: Vector4 };
  uGlassSize: { value: Vector2 };
}

/** Grid coordinate → glass UV in composite.vert: < 0 the edge, 0…1 the inside (inset by the frit band), > 1 the far edge. */
function gridAxis(segments: number): number[] {
  const values = [-1];
  for (let i = 0; i <= segments; i++) values.push(i / segments);
  values.push(2);
  return values;
}

/**
 * The glass itself: a grid over glass UV that the vertex shader bends onto the windshield, with the
 * composite material that shows the background through dry glass and the micro-droplet layer (the
 * drops go over it, DropLenses). Draws into whatever target is current, with the view camera.
 * The grid is an inside rectangle and a ring of border strips as wide as the frit band, two
 * geometry groups with their own material: only the strips shade the frit (a software renderer
 * would run its code on every pixel of the glass otherwise).
 */
export class GlassComposite {
  readonly mesh: Mesh;
  /** Uniforms the drop lenses share (background, refraction, frit, glass shape). */
  readonly lensUniforms: LensUniforms;
  private readonly geometry = new BufferGeometry();
  private readonly materials: [inside: ShaderMaterial, border: ShaderMaterial];
  private readonly uniforms: {
    uDropMap: { value: Texture | null };
    uTrailMap: { value: Texture | null };
    uMistMap: { value: Texture | null };
    uDryBackground: { value: Texture | null };
    uMistLod: { value: number };
    uMist: { value: Vector3 };
    uFritBand: { value: number };
    uWetness: { value: Texture | null };
    uWet: { value: Vector4 };
    uBladeFilm: { value: Texture | null };
    uFilmWiper: { value: Vector4 };
    uFilmClock: { value: Vector4 };
    uSubDrops: { value: Vector4 };
  };
  private dryBackground: Texture | null = null;
  private debugView = 0;
  private mistResolved = 0;
  private dropMap = 0;
  private wet = 0;
  private bladeFilm = 0;
  /** Width of the solid black frit band, m (shared with the wiper, which hides behind it). */
  readonly fritSolid = { value: 0.012 };
  /** Width of the dotted fade of the frit inside the solid band, m. */
  private readonly fritFade = 0.02;

  constructor(glass: GlassUniforms) {
    const across = gridAxis(ACROSS_SEGMENTS);
    const up = gridAxis(UP_SEGMENTS);
    const positions: number[] = [];
    for (const t of up) for (const s of across) positions.push(s, t, 0);
    const inside: number[] = [];
    const border: number[] = [];
    const row = across.length;
    for (let j = 0; j + 1 < up.length; j++) {
      for (let i = 0; i + 1 < row; i++) {
        const a = j * row + i;
        const quad = [a, a + 1, a + row, a + 1, a + row + 1, a + row];
        const isInside = across[i] >= 0 && across[i + 1] <= 1 && up[j] >= 0 && up[j + 1] <= 1;
        (isInside ? inside : border).push(...quad);
      }
    }
    this.geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
    this.geometry.setIndex([...inside, ...border]);
    this.geometry.addGroup(0, inside.length, 0);
    this.geometry.addGroup(inside.length, border.length, 1);

    this.lensUniforms = {
      uBackground: { value: null },
      uHaze: { value: null },
      uAmbient: { value: null },
      uViewProjection: { value: new Matrix4() },
      uBackgroundScale: { value: new Vector2(1, 1) },
      uRefraction: { value: new Vector2(1.25, 1.3) },
      uSpecular: { value: 1 },
      uSunDirection: { value: new Vector3(0, 0.94, -0.34).normalize() },
      uFrit: { value: new Vector2(this.fritSolid.value, this.fritFade) },
      uGlassShape: glass.uGlassShape,
      uGlassSize: glass.uGlassSize,
    };
    this.uniforms = {
      uDropMap: { value: null },
      uTrailMap: { value: null },
      uMistMap: { value: null },
      uDryBackground: { value: null },
      uMistLod: { value: 0 },
      uMist: { value: new Vector3(1, 0.1, 1) },
      uFritBand: { value: this.fritSolid.value + this.fritFade },
      uWetness: { value: null },
      uWet: { value: new Vector4(1, 1, 0, 0) },
      uBladeFilm: { value: null },
      uFilmWiper: { value: new Vector4() },
      uFilmClock: { value: new Vector4() },
      uSubDrops: { value: new Vector4(0, 20, 0, 0) },
    };
    const material = (frit: number): ShaderMaterial =>
      new ShaderMaterial({
        name: frit ? 'GlassCompositeBorder' : 'GlassComposite',
        glslVersion: GLSL3,
        defines: { FRIT: frit, DEBUG_VIEW: 0, MIST_RESOLVED: 0, DROP_MAP: 0, WET: 0, BLADE_FILM: 0 },
        vertexShader: resolveIncludes(vertexShader, 'composite.vert'),
        fragmentShader: resolveIncludes(fragmentShader, 'composite.frag'),
        uniforms: { ...this.uniforms, ...this.lensUniforms },
        side: DoubleSide,
        blending: NoBlending,
        depthTest: false,
        depthWrite: false,
      });
    this.materials = [material(0), material(1)];
    this.mesh = new Mesh(this.geometry, this.materials);
    this.mesh.frustumCulled = false;
    this.mesh.matrixAutoUpdate = false;
  }

  /**
   * The layers of this frame: `haze` is BackgroundBlur.haze (what unresolved micro-droplets show),
   * `ambient` BackgroundBlur.mean (the picture's mean colour, which lights the car's interior),
   * `dryBackground` LinearBackground.texture (the picture, linear, 8 bits or, for an HDR picture in the HDR path, half floats; default: the
   * picture itself).
   */
  setLayers(dropMap: Texture, trailMap: Texture, mistMap: Texture, haze: Texture, ambient: Texture, dryBackground: Texture | null = null): void {
    const u = this.uniforms;
    u.uDropMap.value = dropMap;
    u.uTrailMap.value = trailMap;
    u.uMistMap.value = mistMap;
    this.lensUniforms.uHaze.value = haze;
    this.lensUniforms.uAmbient.value = ambient;
    this.dryBackground = dryBackground;
    u.uDryBackground.value = dryBackground ?? this.lensUniforms.uBackground.value;
  }

  /** The background picture and its aspect; the picture covers the viewport (cropped, never stretched). */
  setBackground(texture: Texture, pictureAspect: number, viewportAspect: number): void {
    this.lensUniforms.uBackground.value = texture;
    const ratio = viewportAspect / Math.max(pictureAspect, 1e-6);
    this.lensUniforms.uBackgroundScale.value.set(Math.min(1, ratio), Math.min(1, 1 / ratio));
    this.uniforms.uDryBackground.value = this.dryBackground ?? texture;
  }

  /** The camera whose image the background picture is (after its matrices are up to date). */
  setBackgroundCamera(camera: PerspectiveCamera): void {
    this.lensUniforms.uViewProjection.value.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
  }

  /** Contrast (1 = as is) and brightness (1 = as is) of what is seen through water. */
  setRefraction(contrast: number, brightness: number): void {
    this.lensUniforms.uRefraction.value.set(contrast, brightness);
  }

  /**
   * Micro-droplet layer: amount 0…1 (0 = off), tile size m, texels across a tile, the glass a
   * pixel covers at the glass centre, m (picks the map's mip level).
   */
  setMist(amount: number, tileSize: number, texelsPerTile: number, metresPerPixel = 0): void {
    this.uniforms.uMist.value.set(amount, tileSize, texelsPerTile);
    const texelsPerPixel = (metresPerPixel / Math.max(tileSize, 1e-9)) * texelsPerTile;
    // (float uniforms are set only when they change: storing a float in a uniform's `value`, a
    // field that also holds textures and vectors, allocates a number box)
    const lod = texelsPerPixel > 1 ? Math.round(Math.log2(texelsPerPixel)) : 0;
    if (this.uniforms.uMistLod.value !== lod) this.uniforms.uMistLod.value = lod;
    // the centre's pixel is the glass's smallest; below 3 texels a pixel resolves micro-droplets
    const resolved = amount > 0 && texelsPerPixel < 3 ? 1 : 0;
    this.setDefine('mistResolved', resolved);
    const band = this.fritSolid.value + this.fritFade + FRIT_MARGIN_PIXELS * metresPerPixel;
    if (this.uniforms.uFritBand.value !== band) this.uniforms.uFritBand.value = band;
  }

  /** Strength of the sun glint (0 = off) and the direction towards the sun (world, normalised here). */
  setSpecular(strength: number, sunDirection?: Vector3): void {
    if (this.lensUniforms.uSpecular.value !== strength) this.lensUniforms.uSpecular.value = strength;
    if (sunDirection) this.lensUniforms.uSunDirection.value.copy(sunDirection).normalize();
  }

  /** Refract the drops of the screen-space drop normal map here (DropNormalMap; on) or leave them to DropLenses (off). */
  setDropMap(on: boolean): void {
    this.setDefine('dropMap', on ? 1 : 0);
  }

  /**
   * The wet film of hydrophilic glass (WetnessMap.texture; null: none, compiled out), its UV scale
   * from glass UV and its strength (0 = not drawn; the look's wetFilm).
   */
  setWetness(texture: Texture | null, scaleU = 1, scaleV = 1, strength = 1): void {
    const on = texture !== null && strength > 0;
    this.setDefine('wet', on ? 1 : 0);
    if (!on) return;
    this.uniforms.uWetness.value = texture;
    const image = texture.image as { width?: number } | null;
    this.uniforms.uWet.value.set(scaleU, scaleV, strength, 1 / Math.max(image?.width ?? 1, 1));
  }

  /**
   * The film the wiper blade leaves (BladeFilm; null: none, compiled out): when the blade last
   * passed each angle round the pivot, the renderer's time now, the blade's radii and the film's
   * strength (the look's wetFilm; 0 = not drawn). `arcGlare`: the lights above 1 (the HDR path)
   * are drawn out along the radius through the pivot where the film lies, over a reach scaled to
   * the view's height (`viewHeight`, px; composite.frag arcGlare).
   */
  setBladeFilm(
    texture: Texture | null,
    time: number,
    pivotU: number,
    pivotV: number,
    inner: number,
    outer: number,
    strength: number,
    arcGlare = false,
    viewHeight = 1,
  ): void {
    const on = texture !== null && strength > 0 && outer > inner;
    this.setDefine('bladeFilm', on ? 1 : 0);
    if (!on) return;
    this.uniforms.uBladeFilm.value = texture;
    this.uniforms.uFilmWiper.value.set(pivotU, pivotV, inner, outer);
    this.uniforms.uFilmClock.value.set(time, strength, arcGlare ? 1 : 0, viewHeight);
  }

  /**
   * The sub-millimetre droplets (composite.frag subDroplets): probability per cell and life (0:
   * none), lifetime s, the renderer's time s, and the defocus of what lies on the glass, px (focus
   * 'road'; 0 sharp).
   */
  setSubDrops(probability: number, lifetime: number, time: number, defocus: number): void {
    this.uniforms.uSubDrops.value.set(probability > 0 ? probability : 0, Math.max(lifetime, 1e-3), time, defocus > 0 ? defocus : 0);
  }

  setDebugView(view: DebugView): void {
    this.setDefine('debugView', DEBUG_VIEW_CODES[view] ?? 0); // an unknown view: the final image
  }

  /** Switches a compile-time variant (three keeps each program, so switching back is free). */
  private setDefine(name: 'debugView' | 'mistResolved' | 'dropMap' | 'wet' | 'bladeFilm', value: number): void {
    if (this[name] === value) return;
    this[name] = value;
    for (const m of this.materials) {
      m.defines.DEBUG_VIEW = this.debugView;
      m.defines.MIST_RESOLVED = this.mistResolved;
      m.defines.DROP_MAP = this.dropMap;
      m.defines.WET = this.wet;
      m.defines.BLADE_FILM = this.bladeFilm;
      m.needsUpdate = true;
    }
  }

  dispose(): void {
    this.geometry.dispose();
    for (const m of this.materials) m.dispose();
  }
}
