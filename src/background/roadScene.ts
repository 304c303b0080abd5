import {
  AdditiveBlending,
  BackSide,
  BoxGeometry,
  BufferGeometry,
  Color,
  ConeGeometry,
  CylinderGeometry,
  DataTexture,
  DirectionalLight,
  DodecahedronGeometry,
  FogExp2,
  Frustum,
  Float32BufferAttribute,
  HemisphereLight,
  InstancedMesh,
  LinearFilter,
  LinearSRGBColorSpace,
  LinearMipmapLinearFilter,
  LinearMipmapNearestFilter,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  NearestFilter,
  OrthographicCamera,
  PerspectiveCamera,
  PlaneGeometry,
  Quaternion,
  RepeatWrapping,
  RGBAFormat,
  Scene,
  ShaderMaterial,
  Sphere,
  SphereGeometry,
  SRGBColorSpace,
  UniformsLib,
  UniformsUtils,
  Vector3,
  Vector4,
  WebGLRenderTarget,
  type Material,
  type Texture,
  type WebGLRenderer,
} from 'three';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';
import { RendererStateGuard } from '../render/renderState';
import type { BackgroundSource } from './types';
import groundVertex from './ground.vert?raw';
import groundFragment from './ground.frag?raw';
import skyVertex from './sky.vert?raw';
import skyFragment from './sky.frag?raw';

/** Options of {@link RoadSceneSource}. */
export interface RoadSceneOptions {
  /** Render target width, px. Default 1024. */
  width?: number;
  /** Render target height, px. Default 512. */
  height?: number;
  /** MSAA samples of the render target (0 = none). Default 4. */
  samples?: number;
  /** Mipmapped target, so drops that minify the scene do not alias. Default true. */
  mipmaps?: boolean;
  /** Seed of the roadside layout. Default 1. */
  seed?: number;
  /** Exponential-squared fog density, 1/m (rain haze). Default 0.0075. */
  fogDensity?: number;
  /** Vertical field of view, degrees. Default 40. */
  fov?: number;
  /** Cars ahead with their tail lights on. Default true. */
  traffic?: boolean;
}

// Scene layout, m. x grows to the right, the car drives towards −z, y is up; the road surface is
// y = 0. A divided two-lane carriageway: guard rail and lamp posts on the median (left), a wide
// shoulder, delineator posts, utility poles and woods on the right.
const EYE_HEIGHT = 1.2;
const EYE_X = 1.4; // driver sits left of the right lane's centre (1.8)
const PITCH_DEGREES = -2.5;
const VISIBLE_DISTANCE = 280; // beyond this the fog has swallowed everything
const SKY_RADIUS = 500;
// uTravel is wrapped to this, a multiple of every pattern period in ground.frag (18, 4, 24, 6 m)
const TRAVEL_WRAP = 3600;
const LIGHT_COUNT = 6;
// The carriageway's edges (ground.frag ASPHALT_LEFT, ASPHALT_RIGHT) and the ground's extent across, m.
const ASPHALT_LEFT = -4.7;
const ASPHALT_RIGHT = 6.1;
const GROUND_HALF_WIDTH = 400;
// The ground's noise texture covers NOISE_WIDTH × NOISE_LENGTH m of road and tiles (ground.frag).
const NOISE_WIDTH = 8;
const NOISE_LENGTH = 24;
// Length of road whose repeated roadside objects are baked into one mesh, m.
const CHUNK_LENGTH = 30;

// Palette (sRGB hex, converted to linear by Color).
const SKY_ZENITH = '#6f767f';
const SKY_HORIZON = '#a9aeb3';
const AMBIENT = '#8e959c';

// Per-frame scratch (no allocation in update()).
const scratchMatrix = new Matrix4();
const scratchPosition = new Vector3();
const scratchScale = new Vector3();
const scratchQuaternion = new Quaternion();
const scratchTint = new Color();
const scratchSphere = new Sphere();
// slots of RoadSceneSource.cullScratch
const OFFSET = 0;
const NEAREST_X = 1;
const yAxis = new Vector3(0, 1, 0);
const readbackCamera = new OrthographicCamera(-1, 1, 1, -1, -1, 1);

/**
 * A row of identical objects repeating every `period` m, baked into static chunks (one mesh per
 * side of the road and CHUNK_LENGTH m of it) that scroll together: all are moved by the travelled
 * distance modulo the period.
 */
interface RepeatingRow {
  chunks: Mesh[];
  period: number;
  /** Each chunk's bounding sphere in row coordinates: centre (3 floats each) and radius. */
  centres: Float32Array;
  radii: Float32Array;
  /** Each chunk's bounding box in row coordinates: min x, y, z, max x, y, z. */
  boxes: Float32Array;
}

/** A car ahead, driving at our speed; it drifts a little in its lane as a function of distance. */
interface Car {
  x: number;
  z: number;
  phase: number;
  scaleY: number;
}

const CARS: readonly Car[] = [
  { x: 1.8, z: -24, phase: 0, scaleY: 1 },
  { x: -1.7, z: -52, phase: 2.1, scaleY: 1.25 },
  { x: -1.9, z: -118, phase: 4.3, scaleY: 1 },
];
const CAR_COLOURS = ['#5a5f66', '#2b3038', '#7a2a26'];

/** Deterministic 32-bit PRNG (mulberry32), uniform in [0, 1). */
function createRandom(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * Tileable value noise, 256² RGBA8: r = fine grain (32 cells), g = large blotches (4 cells),
 * b = medium mottling (12 cells). Each channel sums two octaves.
 */
function createNoise(random: () => number): Uint8Array {
  const size = 256;
  const data = new Uint8Array(size * size * 4);
  const lattice = new Float32Array(64 * 64);
  const octave = (cells: number, channel: number, weight: number): void => {
    for (let i = 0; i < cells * cells; i++) lattice[i] = random();
    const cellSize = size / cells;
    for (let y = 0; y < size; y++) {
      const gy = y / cellSize;
      const y0 = Math.floor(gy);
      const fy = gy - y0;
      const sy = fy * fy * (3 - 2 * fy);
      const row0 = (y0 % cells) * cells;
      const row1 = ((y0 + 1) % cells) * cells;
      for (let x = 0; x < size; x++) {
        const gx = x / cellSize;
        const x0 = Math.floor(gx);
        const fx = gx - x0;
        const sx = fx * fx * (3 - 2 * fx);
        const c0 = x0 % cells;
        const c1 = (x0 + 1) % cells;
        const top = lattice[row0 + c0] + (lattice[row0 + c1] - lattice[row0 + c0]) * sx;
        const bottom = lattice[row1 + c0] + (lattice[row1 + c1] - lattice[row1 + c0]) * sx;
        const index = (y * size + x) * 4 + channel;
        data[index] = Math.min(255, data[index] + (top + (bottom - top) * sy) * 255 * weight);
      }
    }
  };
  octave(32, 0, 0.6);
  octave(64, 0, 0.4);
  octave(4, 1, 0.7);
  octave(8, 1, 0.3);
  octave(12, 2, 0.65);
  octave(24, 2, 0.35);
  return data;
}

/**
 * The ground's noise as one texture in road coordinates, so that a pixel fetches it once, not
 * three times: NOISE_WIDTH × NOISE_LENGTH m (8 × 24, tiling), 64 texels per m. r = the grain
 * (the 256² noise's r over 4 m tiles, texel for texel), g = the blotches (its g over the whole
 * tile, as ground.frag used to sample it), b = the mottling (its b over 8 × 6 m tiles; it was 6.7 ×
 * 6 m, which does not tile 8 m).
 */
function createGroundNoiseTexture(noise: Uint8Array): DataTexture {
  const size = 256;
  const width = NOISE_WIDTH * 64;
  const length = NOISE_LENGTH * 64;
  const data = new Uint8Array(width * length * 4);
  // bilinear, wrapping, of the 256² noise: per column and row, the two texels and the weight
  const taps = (count: number, texelsPerTexel: number): { i0: Int32Array; i1: Int32Array; f: Float32Array } => {
    const i0 = new Int32Array(count);
    const i1 = new Int32Array(count);
    const f = new Float32Array(count);
    for (let i = 0; i < count; i++) {
      const u = (i + 0.5) * texelsPerTexel - 0.5;
      const u0 = Math.floor(u);
      i0[i] = ((u0 % size) + size) % size;
      i1[i] = (i0[i] + 1) % size;
      f[i] = u - u0;
    }
    return { i0, i1, f };
  };
  const across = taps(width, size / (8 * 64)); // blotch and mottle: 8 m across the tile
  const blotchAlong = taps(length, size / (24 * 64));
  const mottleAlong = taps(length, size / (6 * 64));
  for (let j = 0; j < length; j++) {
    const grainRow = (j % size) * size * 4;
    // rows of the blotch (g) and mottle (b) samples, and their weights
    const b0 = blotchAlong.i0[j] * size * 4 + 1;
    const b1 = blotchAlong.i1[j] * size * 4 + 1;
    const bf = blotchAlong.f[j];
    const m0 = mottleAlong.i0[j] * size * 4 + 2;
    const m1 = mottleAlong.i1[j] * size * 4 + 2;
    const mf = mottleAlong.f[j];
    for (let i = 0; i < width; i++) {
      const k = (j * width + i) * 4;
      const a0 = across.i0[i] * 4;
      const a1 = across.i1[i] * 4;
      const fx = across.f[i];
      const bTop = noise[b0 + a0] + (noise[b0 + a1] - noise[b0 + a0]) * fx;
      const bBottom = noise[b1 + a0] + (noise[b1 + a1] - noise[b1 + a0]) * fx;
      const mTop = noise[m0 + a0] + (noise[m0 + a1] - noise[m0 + a0]) * fx;
      const mBottom = noise[m1 + a0] + (noise[m1 + a1] - noise[m1 + a0]) * fx;
      data[k] = noise[grainRow + (i % size) * 4];
      data[k + 1] = Math.round(bTop + (bBottom - bTop) * bf);
      data[k + 2] = Math.round(mTop + (mBottom - mTop) * mf);
      data[k + 3] = 255;
    }
  }
  const texture = new DataTexture(data, width, length, RGBAFormat);
  texture.wrapS = RepeatWrapping;
  texture.wrapT = RepeatWrapping;
  texture.magFilter = LinearFilter;
  // the nearer mip level, not a blend of two: SwiftShader filters half the texels (the ground's
  // noise ~13 of ~25 ms less), for a difference of 0.04/255 on average (the noise is soft and fogged)
  texture.minFilter = LinearMipmapNearestFilter;
  texture.generateMipmaps = true;
  // no anisotropic filtering: SwiftShader takes up to 8 trilinear samples per fetch at the road's
  // grazing angles (~40 ms of ~75 for the ground at 1024×512), for a difference of 0.15/255 on
  // average (the fog hides the far road the extra taps would sharpen)
  texture.needsUpdate = true;
  return texture;
}

/** Radial falloff for light halos and spray, 64² RGBA8 (white, alpha = intensity). */
function createGlowTexture(): DataTexture {
  const size = 64;
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const dx = (x + 0.5) / size * 2 - 1;
      const dy = (y + 0.5) / size * 2 - 1;
      const r2 = dx * dx + dy * dy;
      const intensity = Math.max(0, Math.exp(-r2 * 4.5) - Math.exp(-4.5)) / (1 - Math.exp(-4.5));
      const index = (y * size + x) * 4;
      data[index] = data[index + 1] = data[index + 2] = 255;
      data[index + 3] = Math.round(intensity * 255);
    }
  }
  const texture = new DataTexture(data, size, size, RGBAFormat);
  texture.magFilter = LinearFilter;
  texture.minFilter = LinearMipmapLinearFilter;
  texture.generateMipmaps = true;
  texture.needsUpdate = true;
  return texture;
}

/** Gives every vertex of `geometry` one colour (for merged, vertex-coloured low-poly models). */
function paint(geometry: BufferGeometry, hex: string): BufferGeometry {
  const colour = new Color(hex);
  const count = geometry.getAttribute('position').count;
  const colours = new Float32Array(count * 3);
  for (let i = 0; i < count; i++) colour.toArray(colours, i * 3);
  geometry.setAttribute('color', new Float32BufferAttribute(colours, 3));
  return geometry;
}

/**
 * Merges parts (each disposed) into one non-indexed geometry for flat shading: zero-area triangles
 * (a cone's tip) dropped, every vertex given its triangle's normal.
 */
function merge(parts: BufferGeometry[]): BufferGeometry {
  // polyhedra are non-indexed, boxes and cones indexed: merge them all as triangle soup
  const soups = parts.map((part) => (part.index === null ? part : part.toNonIndexed()));
  const merged = mergeGeometries(soups, false);
  for (const part of new Set([...parts, ...soups])) part.dispose();
  if (merged === null) throw new Error('roadScene: could not merge geometries');
  const flat = withoutDegenerateTriangles(merged);
  flat.computeVertexNormals(); // non-indexed: the face normals
  return flat;
}

/** A copy of non-indexed `geometry` (disposed) without its zero-area triangles. */
function withoutDegenerateTriangles(geometry: BufferGeometry): BufferGeometry {
  const position = geometry.getAttribute('position');
  const keep: number[] = [];
  const a = new Vector3();
  const b = new Vector3();
  const c = new Vector3();
  for (let t = 0; t < position.count / 3; t++) {
    a.fromBufferAttribute(position, 3 * t);
    b.fromBufferAttribute(position, 3 * t + 1).sub(a);
    c.fromBufferAttribute(position, 3 * t + 2).sub(a);
    if (b.cross(c).lengthSq() > 1e-12) keep.push(t);
  }
  const result = new BufferGeometry();
  for (const name of Object.keys(geometry.attributes)) {
    const source = geometry.getAttribute(name);
    const size = source.itemSize;
    const array = new Float32Array(keep.length * 3 * size);
    keep.forEach((t, i) => {
      for (let k = 0; k < 3 * size; k++) array[i * 3 * size + k] = source.array[3 * t * size + k];
    });
    result.setAttribute(name, new Float32BufferAttribute(array, size));
  }
  geometry.dispose();
  return result;
}

/**
 * Copies of non-indexed `geometry` (position, normal, colour) placed by `transforms` (rotation and
 * uniform scale), their colours times `tints`, as one static geometry.
 */
function bake(geometry: BufferGeometry, transforms: Matrix4[], tints: number[]): BufferGeometry {
  const position = geometry.getAttribute('position');
  const normal = geometry.getAttribute('normal');
  const colour = geometry.getAttribute('color');
  const n = position.count;
  const positions = new Float32Array(transforms.length * n * 3);
  const normals = new Float32Array(transforms.length * n * 3);
  const colours = new Float32Array(transforms.length * n * 3);
  const vertex = new Vector3();
  transforms.forEach((matrix, copy) => {
    for (let i = 0; i < n; i++) {
      const k = (copy * n + i) * 3;
      vertex.fromBufferAttribute(position, i).applyMatrix4(matrix).toArray(positions, k);
      vertex.fromBufferAttribute(normal, i).transformDirection(matrix).toArray(normals, k);
      for (let c = 0; c < 3; c++) colours[k + c] = colour.array[i * 3 + c] * tints[copy];
    }
  });
  const baked = new BufferGeometry();
  baked.setAttribute('position', new Float32BufferAttribute(positions, 3));
  baked.setAttribute('normal', new Float32BufferAttribute(normals, 3));
  baked.setAttribute('color', new Float32BufferAttribute(colours, 3));
  return baked;
}

// Flat-shaded Lambert of the roadside objects and cars, lit per vertex: the same picture as
// MeshLambertMaterial({ flatShading: true }) (every vertex carries its face's normal and colour, so
// the lighting is constant over a triangle either way), without the per-pixel lighting and
// derivative normals that SwiftShader pays for on every covered pixel. Lights as three.js sets them
// up: hemisphere mix(ground, sky, ½ n·up + ½) and directional max(n·l, 0) × colour, × diffuse / π.
const FLAT_VERTEX = /* glsl */ `
#include <common>
#include <color_pars_vertex>
#include <fog_pars_vertex>
uniform vec3 uHemisphereSky;
uniform vec3 uHemisphereGround;
uniform vec3 uSunColour;
uniform vec3 uSunDirection; // world space, towards the light
varying vec3 vLit;
void main() {
  #include <color_vertex>
  vec3 objectNormal = normal;
  vec4 local = vec4(position, 1.0);
  #ifdef USE_INSTANCING
    // the instance's rotation × scale: its inverse transpose without inverting (as three.js does)
    mat3 m = mat3(instanceMatrix);
    objectNormal = m * (objectNormal / vec3(dot(m[0], m[0]), dot(m[1], m[1]), dot(m[2], m[2])));
    local = instanceMatrix * local;
  #endif
  vec3 n = normalize(mat3(modelMatrix) * objectNormal); // meshes are only translated
  vec3 irradiance = mix(uHemisphereGround, uHemisphereSky, 0.5 * n.y + 0.5) +
                    max(dot(n, uSunDirection), 0.0) * uSunColour;
  vLit = vColor.rgb * irradiance * RECIPROCAL_PI;
  vec4 mvPosition = modelViewMatrix * local;
  gl_Position = projectionMatrix * mvPosition;
  #include <fog_vertex>
}`;

const FLAT_FRAGMENT = /* glsl */ `
#include <common>
#include <fog_pars_fragment>
varying vec3 vLit;
void main() {
  gl_FragColor = vec4(vLit, 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
  #include <fog_fragment>
}`;

function box(w: number, h: number, d: number, x: number, y: number, z: number, hex: string) {
  return paint(new BoxGeometry(w, h, d).translate(x, y, z), hex);
}

/**
 * ConeGeometry(radius, height, segments) with its base as a fan from one corner (segments − 2
 * triangles) instead of from the centre (segments): the same polygon, fewer triangles, and the
 * bases of a tree's tiers are seen edge-on, as thin slivers whose every pixel SwiftShader's MSAA
 * rasteriser pays for.
 */
function cone(radius: number, height: number, segments: number): BufferGeometry {
  const side = new ConeGeometry(radius, height, segments, 1, true).toNonIndexed();
  const corner = (i: number): Vector3 => {
    const theta = (i / segments) * Math.PI * 2; // as CylinderGeometry places them
    return new Vector3(radius * Math.sin(theta), -height / 2, radius * Math.cos(theta));
  };
  const positions: number[] = [];
  for (let i = 1; i < segments - 1; i++) {
    const [a, b, c] = [corner(0), corner(i), corner(i + 1)];
    // facing down
    const down = b.clone().sub(a).cross(c.clone().sub(a)).y < 0;
    for (const v of down ? [a, b, c] : [a, c, b]) positions.push(v.x, v.y, v.z);
  }
  const base = new BufferGeometry();
  base.setAttribute('position', new Float32BufferAttribute(positions, 3));
  base.setAttribute('normal', new Float32BufferAttribute(positions.map((_, k) => (k % 3 === 1 ? -1 : 0)), 3));
  base.setAttribute('uv', new Float32BufferAttribute(new Array((positions.length / 3) * 2).fill(0), 2));
  const result = mergeGeometries([side, base], false);
  side.dispose();
  base.dispose();
  if (result === null) throw new Error('roadScene: could not build a cone');
  return result;
}

// Trunks and poles are open cylinders: their bottom faces the ground below the eye, a trunk's top
// is inside the foliage and a pole's above the eye facing up (never seen, but every triangle costs).
function conifer(): BufferGeometry {
  return merge([
    paint(new CylinderGeometry(0.12, 0.16, 1.6, 5, 1, true).translate(0, 0.8, 0), '#3b3128'),
    paint(cone(1.5, 3.6, 7).translate(0, 3.0, 0), '#27402c'),
    paint(cone(1.1, 3.0, 7).translate(0, 4.8, 0), '#2c4630'),
    paint(cone(0.7, 2.2, 7).translate(0, 6.4, 0), '#31503a'),
  ]);
}

function broadleaf(): BufferGeometry {
  return merge([
    paint(new CylinderGeometry(0.14, 0.2, 2.4, 5, 1, true).translate(0, 1.2, 0), '#3d342b'),
    paint(new DodecahedronGeometry(2.0, 0).scale(1, 1.15, 1).translate(0, 3.9, 0), '#3b4f2e'),
    paint(new DodecahedronGeometry(1.3, 0).translate(0.9, 4.9, 0.4), '#44583a'),
  ]);
}

function lampPost(): BufferGeometry {
  return merge([
    paint(new CylinderGeometry(0.07, 0.11, 10, 6, 1, true).translate(0, 5, 0), '#8b9096'),
    box(3.4, 0.1, 0.1, 1.7, 9.8, 0, '#8b9096'),
    box(0.7, 0.16, 0.3, 3.4, 9.72, 0, '#5d6268'),
  ]);
}

function utilityPole(): BufferGeometry {
  return merge([
    paint(new CylinderGeometry(0.11, 0.14, 9, 6, 1, true).translate(0, 4.5, 0), '#4a3d30'),
    box(1.8, 0.1, 0.1, 0, 8.3, 0, '#4a3d30'),
    box(0.08, 0.16, 0.08, -0.75, 8.43, 0, '#c8cbc6'),
    box(0.08, 0.16, 0.08, 0.75, 8.43, 0, '#c8cbc6'),
  ]);
}

function delineator(): BufferGeometry {
  return merge([
    box(0.12, 1.0, 0.1, 0, 0.5, 0, '#d9dbd8'),
    box(0.125, 0.22, 0.105, 0, 0.78, 0, '#1b1b1b'),
    box(0.06, 0.1, 0.11, 0, 0.78, 0, '#e39a2a'),
  ]);
}

/** A generic hatchback seen from behind; the rear is at z = +2.2. */
function carBody(): BufferGeometry {
  return merge([
    box(1.8, 0.75, 4.4, 0, 0.62, 0, '#ffffff'),
    box(1.55, 0.55, 2.3, 0, 1.27, 0.35, '#ffffff'),
    box(1.3, 0.42, 0.04, 0, 1.29, 1.51, '#101418'), // rear window
    box(1.82, 0.18, 0.1, 0, 0.32, 2.2, '#222222'), // bumper
    box(0.3, 0.62, 0.7, -0.78, 0.31, 1.35, '#111111'), // wheels
    box(0.3, 0.62, 0.7, 0.78, 0.31, 1.35, '#111111'),
    box(0.3, 0.62, 0.7, -0.78, 0.31, -1.35, '#111111'),
    box(0.3, 0.62, 0.7, 0.78, 0.31, -1.35, '#111111'),
  ]);
}

/** A misty hill range on the horizon: a strip between y = −2 and a noisy ridge, ±70° wide. */
function hills(random: () => number, ridgeOut: number[]): BufferGeometry {
  const segments = 90;
  const positions = new Float32Array((segments + 1) * 2 * 3);
  const phases = [random() * 6.28, random() * 6.28, random() * 6.28];
  const indices: number[] = [];
  for (let i = 0; i <= segments; i++) {
    const angle = (i / segments - 0.5) * (140 * Math.PI) / 180;
    const radius = 190 + 25 * Math.sin(angle * 5 + phases[0]);
    const ridge = 12 + 7 * Math.sin(angle * 3 + phases[1]) + 4 * Math.sin(angle * 11 + phases[2]) +
      2 * Math.sin(angle * 29);
    const x = EYE_X + Math.sin(angle) * radius;
    const z = -Math.cos(angle) * radius;
    positions.set([x, -2, z, x, ridge, z], i * 6);
    ridgeOut.push(angle, radius, ridge); // x = EYE_X + sin(angle) radius: angles from the eye
    if (i < segments) {
      const a = i * 2;
      indices.push(a, a + 2, a + 1, a + 1, a + 2, a + 3);
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
  geometry.setIndex(indices);
  return geometry;
}

/**
 * The carriageway cut across into strips by the cars whose tail-light streaks can reach them:
 * a streak (ground.frag) is < e⁻⁹ of its peak beyond 3 widths of its lamp, its width growing
 * with the distance behind the lamp, at most the lamp's distance ahead of the eye; lanes and lamp
 * positions from CARS and placeTraffic() (x ± 0.15 m, z ± 2.5 m). Strips narrower than 1 m are
 * merged into a neighbour (evaluating both sets), so that there are few materials.
 */
function streakStrips(): Array<{ left: number; right: number; cars: number[] }> {
  const reach = CARS.map((car) => {
    const farthest = -(car.z - 2.5 + 2.22); // lamp distance ahead of the eye, m
    const spread = 3 * (0.09 + 0.006 * farthest) + 0.66 + 0.15;
    return [car.x - spread, car.x + spread];
  });
  const cuts = [...new Set([ASPHALT_LEFT, ASPHALT_RIGHT, ...reach.flat()])]
    .filter((x) => x >= ASPHALT_LEFT && x <= ASPHALT_RIGHT)
    .sort((a, b) => a - b);
  const strips: Array<{ left: number; right: number; cars: number[] }> = [];
  for (let i = 0; i + 1 < cuts.length; i++) {
    const [left, right] = [cuts[i], cuts[i + 1]];
    const cars = reach.flatMap(([from, to], car) => (from < right && to > left ? [car] : []));
    strips.push({ left, right, cars });
  }
  for (let i = 0; i < strips.length; ) {
    const narrow = strips[i].right - strips[i].left < 1;
    if (!narrow || strips.length === 1) {
      i++;
      continue;
    }
    // into the next strip (the previous one at the right end)
    const j = i + 1 < strips.length ? i + 1 : i - 1;
    const [a, b] = [strips[Math.min(i, j)], strips[Math.max(i, j)]];
    const merged = { left: a.left, right: b.right, cars: [...new Set([...a.cars, ...b.cars])].sort((p, q) => p - q) };
    strips.splice(Math.min(i, j), 2, merged);
    i = Math.max(0, Math.min(i, j) - 1);
  }
  return strips;
}

/**
 * The default background: a procedural rainy road seen from the driver's seat, rendered with
 * three.js into its own render target (whose texture is the background texture). The world
 * scrolls at the car's speed: repeated roadside objects are rows of static meshes shifted by the
 * travelled distance modulo their period, and the road surface is shaded in road coordinates.
 *
 * Built for software WebGL (SwiftShader: CI, VMs, machines without a GPU), where the scene costs
 * about a quarter of what it did (tests/bench/road): a linear RGBA8 target (no sRGB encoding of
 * every MSAA sample), static merged rows culled against the view, the fog and the hills, lighting
 * per vertex, the ground's noise in one fetch and its streaks only where they reach, the sky drawn
 * once into a cache.
 */
export class RoadSceneSource implements BackgroundSource {
  /** Distance driven, m. */
  travel = 0;

  private readonly target: WebGLRenderTarget;
  /** The sky as the camera sees it (it never turns), drawn when stale: the dome copies its pixels. */
  private readonly skyCache: WebGLRenderTarget;
  private readonly skyCacheMesh: Mesh;
  private skyCached = false;
  /** sRGB copy of the picture for reading back (see renderTarget), made on demand. */
  private readback: WebGLRenderTarget | null = null;
  private readbackQuad: Mesh | null = null;
  private readbackFrame = -1;
  private frame = 0;
  private lastRenderer: WebGLRenderer | null = null;
  private readonly scene = new Scene();
  private readonly camera: PerspectiveCamera;
  private readonly geometries: BufferGeometry[] = [];
  private readonly materials: Material[] = [];
  private readonly textures: Texture[] = [];
  private readonly rows: RepeatingRow[] = [];
  private readonly cullFrustum = new Frustum();
  /** The hills' ridge per vertex, left to right: direction (rad from straight ahead), distance from the eye and height, m. */
  private readonly hillRidge: number[] = [];
  /** The culling's floats: [row offset along z, m; nearest x of a box from the eye, m]. */
  private readonly cullScratch = new Float64Array(2);
  private readonly state = new RendererStateGuard();
  private readonly groundMaterial: ShaderMaterial;
  /** Per car: x of its left and right tail lamp, their z, 1 / streak length (ground.frag). */
  private readonly carLamps: Vector4[] = [];
  private readonly carBodies: InstancedMesh | null = null;
  private readonly tailLamps: InstancedMesh | null = null;
  private readonly halos: InstancedMesh | null = null;
  private readonly spray: InstancedMesh | null = null;
  private readonly fogColour = new Color(SKY_HORIZON);
  private rendered = false;
  private renderedTravel = Number.NaN;
  private disposed = false;

  constructor(options: RoadSceneOptions = {}) {
    const width = options.width ?? 1024;
    const height = options.height ?? 512;
    const mipmaps = options.mipmaps ?? true;
    const random = createRandom(options.seed ?? 1);

    // Linear RGBA8, not sRGB: SwiftShader (software WebGL) encodes every sample written to an
    // SRGB8_ALPHA8 target and resolves multisampled sRGB slowly (~100 ms per frame at 1024×512,
    // MSAA 4), and generates its mipmaps at ~6× the cost of RGBA8's; a linear target needs none of
    // that, and its readers (the windshield's drops, its 8-bit linear dry-glass copy) sample linear
    // colour either way. Only the darkest tones are coarser (the dry-glass copy already is).
    this.target = new WebGLRenderTarget(width, height, {
      samples: options.samples ?? 4,
      depthBuffer: true,
      resolveDepthBuffer: false,
      storeMultisampledDepthBuffer: false,
      generateMipmaps: mipmaps,
      minFilter: mipmaps ? LinearMipmapLinearFilter : LinearFilter,
      magFilter: LinearFilter,
      colorSpace: LinearSRGBColorSpace,
    });

    this.camera = new PerspectiveCamera(options.fov ?? 40, width / height, 0.1, SKY_RADIUS * 1.2);
    this.camera.position.set(EYE_X, EYE_HEIGHT, 0);
    this.camera.rotation.set((PITCH_DEGREES * Math.PI) / 180, 0, 0);
    this.camera.updateMatrixWorld();

    this.scene.fog = new FogExp2(this.fogColour.getHex(), options.fogDensity ?? 0.0075);
    this.updateCullFrustum();
    const hemisphere = new HemisphereLight('#b7bec6', '#2e3129', 2.2);
    const daylight = new DirectionalLight('#c9ced4', 0.7);
    daylight.position.set(-30, 60, -40);
    // the lights are not in the scene: the materials below are lit from them by hand

    const skyZenith = new Color(SKY_ZENITH);
    const skyHorizon = new Color(SKY_HORIZON);

    // sky dome
    const skyMaterial = this.own(
      new ShaderMaterial({
        uniforms: { uSkyZenith: { value: skyZenith }, uSkyHorizon: { value: skyHorizon } },
        vertexShader: skyVertex,
        fragmentShader: skyFragment,
        side: BackSide,
        depthWrite: false,
        fog: false,
      }),
    );
    // the upper half only, down to 0.5° below the horizon: below it the ground (to 570 m) and the
    // hills (down to ~1° below, across 140°) hide the dome, which would still be rasterised there
    const skyGeometry = this.own(new SphereGeometry(SKY_RADIUS, 24, 7, 0, Math.PI * 2, 0, (90.5 * Math.PI) / 180));
    // the full sky shader draws the cache (whenever it is stale); the dome in the scene copies it
    this.skyCacheMesh = new Mesh(skyGeometry, skyMaterial);
    this.skyCacheMesh.position.copy(this.camera.position);
    this.skyCache = new WebGLRenderTarget(width, height, {
      depthBuffer: false,
      generateMipmaps: false,
      minFilter: NearestFilter,
      magFilter: NearestFilter,
      colorSpace: LinearSRGBColorSpace,
    });
    const cachedSkyMaterial = this.own(
      new ShaderMaterial({
        uniforms: { uSkyCache: { value: this.skyCache.texture }, uSkyZenith: { value: skyZenith }, uSkyHorizon: { value: skyHorizon } },
        defines: { SKY_CACHED: '' },
        vertexShader: skyVertex,
        fragmentShader: skyFragment,
        side: BackSide,
        depthWrite: false,
        fog: false,
      }),
    );
    const sky = new Mesh(skyGeometry, cachedSkyMaterial);
    sky.position.copy(this.camera.position);
    // drawn after everything opaque, so that only the sky left visible is shaded (SwiftShader
    // tests depth before shading); the dome is depth-tested but writes no depth
    sky.renderOrder = 2;
    this.scene.add(sky);

    // ground: road, shoulders and grass in one procedural plane
    // lamps far behind the camera until traffic places them: no streaks
    for (let i = 0; i < CARS.length; i++) this.carLamps.push(new Vector4(0, 0, 1000, 1));
    const noise = this.own(createGroundNoiseTexture(createNoise(random)));
    this.groundMaterial = this.own(
      new ShaderMaterial({
        uniforms: UniformsUtils.merge([
          UniformsLib.fog,
          {
            uTravel: { value: 0 },
            uSkyZenith: { value: skyZenith },
            uSkyHorizon: { value: skyHorizon },
            uAmbient: { value: new Color(AMBIENT) },
            uLightColor: { value: new Color(1.0, 0.05, 0.02) },
          },
        ]),
        defines: { CAR_COUNT: CARS.length },
        vertexShader: groundVertex,
        fragmentShader: groundFragment,
        fog: true,
      }),
    );
    // UniformsUtils.merge clones values; textures and the light array are shared on purpose
    this.groundMaterial.uniforms.uNoise = { value: noise };
    this.groundMaterial.uniforms.uCarLamps = { value: this.carLamps };
    // the carriageway and, in one mesh, the verges and grass either side: each strip its own
    // variant of ground.frag (same uniforms), one plane 800 m wide and 580 m long in all
    const verges = this.own(
      new ShaderMaterial({
        uniforms: this.groundMaterial.uniforms,
        defines: { CAR_COUNT: CARS.length },
        vertexShader: groundVertex,
        fragmentShader: groundFragment,
        fog: true,
      }),
    );
    const groundLength = VISIBLE_DISTANCE * 2 + 20;
    const strip = (left: number, right: number): BufferGeometry =>
      new PlaneGeometry(right - left, groundLength).rotateX(-Math.PI / 2).translate((left + right) / 2, 0, 0);
    const grounds = [new Mesh(this.own(merge([strip(-GROUND_HALF_WIDTH, ASPHALT_LEFT), strip(ASPHALT_RIGHT, GROUND_HALF_WIDTH)])), verges)];
    // the carriageway in strips across, each evaluating the streaks of only the cars that can
    // reach it (from the first, this.groundMaterial; all share its uniforms)
    for (const [index, { left, right, cars }] of streakStrips().entries()) {
      const defines = { CAR_COUNT: CARS.length, GROUND_ASPHALT: '', STREAK_CARS: cars.map((i) => `STREAK(${i})`).join(' ') };
      const material =
        index === 0
          ? Object.assign(this.groundMaterial, { defines })
          : this.own(new ShaderMaterial({ uniforms: this.groundMaterial.uniforms, defines, vertexShader: groundVertex, fragmentShader: groundFragment, fog: true }));
      grounds.push(new Mesh(this.own(strip(left, right)), material));
    }
    for (const ground of grounds) {
      ground.position.set(0, 0, -VISIBLE_DISTANCE + 10);
      ground.renderOrder = 1; // after the objects standing on it
      this.scene.add(ground);
    }

    // distant hills, fogged almost to the sky colour
    // unlit: the strip has no normals, so a MeshLambertMaterial (as it was) got only the
    // hemisphere light's midpoint in SwiftShader (normalize(0) = 0; NaN on other GPUs); that
    // colour, per pixel shaded only for the fog
    const hillColour = new Color('#2f3a30').multiply(
      hemisphere.color.clone().add(hemisphere.groundColor).multiplyScalar(hemisphere.intensity / 2 / Math.PI),
    );
    const hillMaterial = this.own(new MeshBasicMaterial({ color: hillColour }));
    this.scene.add(new Mesh(this.own(hills(random, this.hillRidge)), hillMaterial));

    const lambert = this.own(
      new ShaderMaterial({
        uniforms: UniformsUtils.merge([
          UniformsLib.fog,
          {
            uHemisphereSky: { value: hemisphere.color.clone().multiplyScalar(hemisphere.intensity) },
            uHemisphereGround: { value: hemisphere.groundColor.clone().multiplyScalar(hemisphere.intensity) },
            uSunColour: { value: daylight.color.clone().multiplyScalar(daylight.intensity) },
            uSunDirection: { value: daylight.position.clone().sub(daylight.target.position).normalize() },
          },
        ]),
        vertexShader: FLAT_VERTEX,
        fragmentShader: FLAT_FRAGMENT,
        vertexColors: true,
        fog: true,
      }),
    );

    // median guard rail: a continuous beam (uniform along z, so it needs no scrolling) on posts
    const beam = new Mesh(this.own(merge([box(0.06, 0.32, VISIBLE_DISTANCE + 20, 0, 0, 0, '#9ea3a6')])), lambert);
    beam.position.set(-5.25, 0.72, -VISIBLE_DISTANCE / 2 + 5);
    this.scene.add(beam);
    this.addRow(merge([box(0.1, 0.75, 0.14, 0, 0.375, 0, '#7f8487')]), lambert, 4, (emit) => {
      emit(-5.35, 0, 1, 0);
    });

    this.addRow(lampPost(), lambert, 60, (emit) => emit(-5.9, 0, 1, 0));
    this.addRow(utilityPole(), lambert, 45, (emit) => emit(13, 20, 1, 0.05));
    this.addRow(delineator(), lambert, 25, (emit) => emit(6.9, 0, 1, 0));

    // woods: a few trees near the verge, dense tree lines further out, on both sides
    const conifers: Array<[number, number, number, number]> = [];
    const broadleaves: Array<[number, number, number, number]> = [];
    const woodsPeriod = 60;
    const plant = (x: number, z: number, scale: number): void => {
      (random() < 0.65 ? conifers : broadleaves).push([x, z, scale, random() * Math.PI * 2]);
    };
    for (let i = 0; i < 40; i++) plant(17 + 35 * random() ** 1.5, random() * woodsPeriod, 0.9 + 0.7 * random());
    for (let i = 0; i < 3; i++) plant(10 + 4 * random(), random() * woodsPeriod, 0.6 + 0.3 * random());
    for (let i = 0; i < 30; i++) plant(-18 - 35 * random() ** 1.5, random() * woodsPeriod, 0.9 + 0.7 * random());
    for (let i = 0; i < 2; i++) plant(-12 - 3 * random(), random() * woodsPeriod, 0.6 + 0.3 * random());
    const tint = (emit: Emit, trees: Array<[number, number, number, number]>) => {
      for (const [x, z, scale, yaw] of trees) emit(x, z, scale, yaw, 0.75 + 0.4 * random());
    };
    this.addRow(conifer(), lambert, woodsPeriod, (emit) => tint(emit, conifers));
    this.addRow(broadleaf(), lambert, woodsPeriod, (emit) => tint(emit, broadleaves));

    // traffic ahead, tail lights on
    if (options.traffic ?? true) {
      // their own copy of the material: three compiles an instanced variant of a material, and a
      // material drawn both instanced and not would switch program (and rebuild its parameters,
      // an allocation-heavy lookup) twice every frame
      this.carBodies = new InstancedMesh(this.own(carBody()), this.own(lambert.clone()), CARS.length);
      CARS.forEach((_, i) => this.carBodies!.setColorAt(i, new Color(CAR_COLOURS[i % 3])));
      const lampMaterial = this.own(new MeshBasicMaterial({ color: new Color(1, 0.04, 0.02) }));
      this.tailLamps = new InstancedMesh(this.own(new BoxGeometry(0.34, 0.13, 0.05)), lampMaterial, LIGHT_COUNT);
      const glow = this.own(createGlowTexture());
      const haloMaterial = this.own(
        new MeshBasicMaterial({
          map: glow,
          color: new Color(1, 0.07, 0.03),
          transparent: true,
          blending: AdditiveBlending,
          depthWrite: false,
          fog: false,
        }),
      );
      this.halos = new InstancedMesh(this.own(new PlaneGeometry(1.7, 1.3)), haloMaterial, LIGHT_COUNT);
      // road spray thrown up behind each car, lit grey by the overcast sky
      const sprayMaterial = this.own(
        new MeshBasicMaterial({
          map: glow,
          color: new Color('#9aa0a6'),
          transparent: true,
          opacity: 0.55,
          depthWrite: false,
        }),
      );
      this.spray = new InstancedMesh(this.own(new PlaneGeometry(3.4, 1.4)), sprayMaterial, CARS.length);
      for (const mesh of [this.carBodies, this.tailLamps, this.halos, this.spray]) {
        mesh.frustumCulled = false;
        this.scene.add(mesh);
      }
      this.halos.renderOrder = 2;
      this.spray.renderOrder = 1;
      this.placeTraffic();
    }
  }

  /** The render target's colour texture (linear RGB, 8 bits; mipmapped unless `mipmaps: false`). */
  get texture(): Texture {
    return this.target.texture;
  }

  get aspect(): number {
    return this.target.width / this.target.height;
  }

  get ready(): boolean {
    return this.rendered;
  }

  /**
   * The last picture as an sRGB RGBA8 render target, to read its pixels back (tests): the scene is
   * drawn into a linear target (`texture`); this copy is encoded from it, with the renderer of the
   * last update(), when first asked for after each redraw. Empty before the first update().
   */
  get renderTarget(): WebGLRenderTarget {
    const { width, height } = this.target;
    if (this.disposed) return this.readback ?? this.target;
    if (this.readback === null) {
      this.readback = new WebGLRenderTarget(width, height, { depthBuffer: false, colorSpace: SRGBColorSpace });
      this.readbackQuad = new Mesh(this.own(new PlaneGeometry(2, 2)), this.own(new MeshBasicMaterial({ map: this.target.texture, depthTest: false, depthWrite: false, toneMapped: false })));
      this.readbackQuad.frustumCulled = false;
    }
    if (this.readback.width !== width || this.readback.height !== height) {
      this.readback.setSize(width, height);
      this.readbackFrame = -1;
    }
    const renderer = this.lastRenderer;
    if (renderer !== null && !this.disposed && this.readbackFrame !== this.frame) {
      const previousTarget = renderer.getRenderTarget();
      const previousFace = renderer.getActiveCubeFace();
      const previousMipmap = renderer.getActiveMipmapLevel();
      const previousXr = renderer.xr.enabled;
      renderer.xr.enabled = false;
      renderer.setRenderTarget(this.readback);
      renderer.render(this.readbackQuad!, readbackCamera);
      renderer.setRenderTarget(previousTarget, previousFace, previousMipmap);
      renderer.xr.enabled = previousXr;
      this.readbackFrame = this.frame;
    }
    return this.readback;
  }

  /** Resizes the render target (and the camera aspect). */
  setSize(width: number, height: number): void {
    if (width === this.target.width && height === this.target.height) return;
    this.target.setSize(width, height);
    this.skyCache.setSize(width, height);
    this.skyCached = false;
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.updateCullFrustum();
    this.rendered = false;
  }

  /**
   * Drives `speed` m/s for `dt` s and renders the scene into the target. A car standing still
   * costs nothing: the picture is only redrawn when the travelled distance changed.
   */
  update(renderer: WebGLRenderer, dt: number, speed: number): void {
    if (this.disposed) return;
    if (dt > 0 && Number.isFinite(dt) && Number.isFinite(speed)) this.travel += speed * dt;
    if (this.rendered && this.travel === this.renderedTravel) return;
    this.scroll();
    this.render(renderer);
    this.renderedTravel = this.travel;
  }

  /** Forces a redraw on the next update() (e.g. after the WebGL context was restored). */
  invalidate(): void {
    this.rendered = false;
    this.skyCached = false;
  }

  /** Frees the render target and every geometry, material and texture the scene created. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.target.dispose();
    this.skyCache.dispose();
    this.readback?.dispose();
    this.readback = null;
    this.lastRenderer = null;
    for (const geometry of this.geometries) geometry.dispose();
    for (const material of this.materials) material.dispose();
    for (const texture of this.textures) texture.dispose();
    this.carBodies?.dispose();
    this.tailLamps?.dispose();
    this.halos?.dispose();
    this.spray?.dispose();
    this.scene.clear();
  }

  // --- internals ----------------------------------------------------------------------------

  private own<T extends BufferGeometry | Material | Texture>(resource: T): T {
    if (resource instanceof BufferGeometry) this.geometries.push(resource);
    else if ((resource as Material).isMaterial) this.materials.push(resource as Material);
    else this.textures.push(resource as Texture);
    return resource;
  }

  /**
   * Builds a row. `layout` emits one period's objects (x, z in [0, period), uniform scale, yaw,
   * optional brightness tint); the pattern is repeated enough times that, shifted by any offset in
   * [0, period), it covers the road from behind the camera to the fog. The copies are baked into
   * static meshes, one per side of the road and CHUNK_LENGTH m of it, not drawn as instances:
   * SwiftShader runs an instanced draw as one draw per instance, each a small batch on one thread,
   * where one large draw is shared by all its threads (the woods' wall time about halves).
   */
  private addRow(
    geometry: BufferGeometry,
    material: Material,
    period: number,
    layout: (emit: Emit) => void,
  ): void {
    const pattern: Array<[number, number, number, number, number]> = [];
    layout((x, z, scale, yaw, tintValue = 1) => pattern.push([x, z % period, scale, yaw, tintValue]));
    const copies = Math.ceil(VISIBLE_DISTANCE / period) + 2;
    // chunks: each side of the road apart, CHUNK_LENGTH m of it, so that culling them is tight
    const groups = new Map<number, { transforms: Matrix4[]; tints: number[] }>();
    for (let copy = 0; copy < copies; copy++) {
      for (const [x, z, scale, yaw, tintValue] of pattern) {
        // copy 0 starts one period behind the camera; z in the pattern counts away from it
        scratchPosition.set(x, 0, period - z - copy * period);
        scratchQuaternion.setFromAxisAngle(yAxis, yaw);
        scratchScale.setScalar(scale);
        const key = 2 * Math.floor((period - scratchPosition.z) / CHUNK_LENGTH) + (x < EYE_X ? 0 : 1);
        let group = groups.get(key);
        if (group === undefined) groups.set(key, (group = { transforms: [], tints: [] }));
        group.transforms.push(new Matrix4().compose(scratchPosition, scratchQuaternion, scratchScale));
        group.tints.push(tintValue);
      }
    }
    const row: RepeatingRow = {
      chunks: [],
      period,
      centres: new Float32Array(groups.size * 3),
      radii: new Float32Array(groups.size),
      boxes: new Float32Array(groups.size * 6),
    };
    for (const key of [...groups.keys()].sort((a, b) => a - b)) {
      const { transforms, tints } = groups.get(key)!;
      const chunk = new Mesh(this.own(bake(geometry, transforms, tints)), material);
      chunk.geometry.computeBoundingSphere();
      chunk.geometry.computeBoundingBox();
      chunk.geometry.boundingBox!.min.toArray(row.boxes, row.chunks.length * 6);
      chunk.geometry.boundingBox!.max.toArray(row.boxes, row.chunks.length * 6 + 3);
      const bound = chunk.geometry.boundingSphere!;
      bound.center.toArray(row.centres, row.chunks.length * 3);
      row.radii[row.chunks.length] = bound.radius;
      chunk.frustumCulled = false; // culled in scroll(), with the fog's cut-off
      row.chunks.push(chunk);
      this.scene.add(chunk);
    }
    geometry.dispose();
    this.rows.push(row);
  }

  /** Moves every row and the road texture to the current travelled distance. */
  private scroll(): void {
    const rows = this.rows;
    for (let r = 0; r < rows.length; r++) {
      const row = rows[r];
      this.cullScratch[OFFSET] = this.travel % row.period;
      for (let i = 0; i < row.chunks.length; i++) row.chunks[i].position.z = this.cullScratch[OFFSET];
      this.cull(row);
    }
    this.groundMaterial.uniforms.uTravel.value = this.travel % TRAVEL_WRAP;
    this.placeTraffic();
  }

  /**
   * Shows only the row's chunks that can be seen at the row's offset (cullScratch[OFFSET]): in the
   * view, nearer than the fog's cut-off, and not behind the hills. Runs for every chunk every frame,
   * so its floats stay in typed arrays (a float passed to a call or a variable that branches assign
   * can be boxed, an allocation each, in some of V8's tiers).
   */
  private cull(row: RepeatingRow): void {
    const { centres, radii, boxes } = row;
    const offset = this.cullScratch[OFFSET];
    for (let i = 0; i < row.chunks.length; i++) {
      scratchSphere.center.set(centres[i * 3], centres[i * 3 + 1], centres[i * 3 + 2] + offset);
      scratchSphere.radius = radii[i];
      row.chunks[i].visible = this.cullFrustum.intersectsSphere(scratchSphere) && !this.behindHills(boxes, i * 6);
    }
  }

  /**
   * Whether everything in box `b` of `boxes` (min x, y, z, max x, y, z in row coordinates, moved by
   * cullScratch[OFFSET] along z) is hidden behind the hills: beyond their ridge in every direction
   * the box spans, and below it as the eye sees it. The ridge is straight between its vertices, so
   * its elevation is least at one of the vertices bounding the box's directions.
   */
  private behindHills(boxes: Float32Array, b: number): boolean {
    const t = this.cullScratch;
    const offset = t[OFFSET];
    const minX = boxes[b];
    const maxX = boxes[b + 3];
    const top = boxes[b + 4];
    const minZ = boxes[b + 2] + offset;
    const maxZ = boxes[b + 5] + offset;
    if (maxZ > -1) return false; // reaches beside or behind the eye
    // nearest horizontal distance and directions (from straight ahead, +x to the right)
    t[NEAREST_X] = 0;
    if (minX > EYE_X) t[NEAREST_X] = minX - EYE_X;
    else if (maxX < EYE_X) t[NEAREST_X] = maxX - EYE_X;
    const nearest = Math.sqrt(t[NEAREST_X] * t[NEAREST_X] + maxZ * maxZ);
    const from = Math.min(Math.atan2(minX - EYE_X, -maxZ), Math.atan2(minX - EYE_X, -minZ));
    const to = Math.max(Math.atan2(maxX - EYE_X, -maxZ), Math.atan2(maxX - EYE_X, -minZ));
    const elevation = (top - EYE_HEIGHT) / nearest; // the box's highest, as a tangent
    const ridge = this.hillRidge;
    const vertices = ridge.length / 3;
    for (let k = 0; k < vertices; k++) {
      // the vertices inside [from, to] and the one either side of it
      if (k + 1 < vertices && ridge[k * 3 + 3] < from) continue;
      if (k > 0 && ridge[k * 3 - 3] > to) continue;
      const distance = ridge[k * 3 + 1];
      if (nearest <= distance || elevation >= (ridge[k * 3 + 2] - EYE_HEIGHT) / distance) return false;
    }
    return vertices > 0 && from >= ridge[0] && to <= ridge[ridge.length - 3];
  }

  /** The view frustum, its far plane where the fog leaves less than 0.3 % of an object's colour. */
  private updateCullFrustum(): void {
    const density = (this.scene.fog as FogExp2).density;
    const far = Math.min(this.camera.far, Math.sqrt(5.8) / Math.max(density, 1e-6));
    const cut = new PerspectiveCamera(this.camera.fov, this.camera.aspect, this.camera.near, far);
    cut.position.copy(this.camera.position);
    cut.rotation.copy(this.camera.rotation);
    cut.updateMatrixWorld();
    this.cullFrustum.setFromProjectionMatrix(scratchMatrix.multiplyMatrices(cut.projectionMatrix, cut.matrixWorldInverse));
  }

  /** Cars ahead keep our speed but drift slowly in their lanes (a function of distance only). */
  private placeTraffic(): void {
    const bodies = this.carBodies;
    if (bodies === null || this.tailLamps === null || this.halos === null || this.spray === null) return;
    scratchQuaternion.identity();
    for (let i = 0; i < CARS.length; i++) {
      const car = CARS[i];
      const x = car.x + 0.15 * Math.sin(this.travel / 41 + car.phase);
      const z = car.z + 2.5 * Math.sin(this.travel / 97 + car.phase * 1.7);
      scratchScale.set(1, car.scaleY, 1);
      bodies.setMatrixAt(i, scratchMatrix.compose(scratchPosition.set(x, 0, z), scratchQuaternion, scratchScale));
      // spray: low and wide behind the rear wheels, thinning with distance
      scratchScale.set(1, 1, 1);
      this.spray.setMatrixAt(i, scratchMatrix.compose(scratchPosition.set(x, 0.55, z + 2.9), scratchQuaternion, scratchScale));
      const haze = Math.exp(-((0.0075 * (-z)) ** 2));
      const lampY = 0.88 * car.scaleY;
      const lampZ = z + 2.22;
      this.carLamps[i].set(x - 0.66, x + 0.66, lampZ, 1 / (0.22 * Math.max(this.camera.position.z - lampZ, 1)));
      for (let side = 0; side < 2; side++) {
        const lamp = i * 2 + side;
        const lampX = x + (side === 0 ? -0.66 : 0.66);
        this.tailLamps.setMatrixAt(lamp, scratchMatrix.compose(scratchPosition.set(lampX, lampY, lampZ), scratchQuaternion, scratchScale));
        // halos face the camera (it never turns) and fade with the fog
        scratchScale.setScalar(0.6 + 0.4 * haze);
        this.halos.setMatrixAt(lamp, scratchMatrix.compose(scratchPosition.set(lampX, lampY, lampZ + 0.1), scratchQuaternion, scratchScale));
        this.halos.setColorAt(lamp, scratchTint.setScalar(haze));
        scratchScale.set(1, 1, 1);
      }
    }
    bodies.instanceMatrix.needsUpdate = true;
    this.tailLamps.instanceMatrix.needsUpdate = true;
    this.halos.instanceMatrix.needsUpdate = true;
    if (this.halos.instanceColor !== null) this.halos.instanceColor.needsUpdate = true;
    this.spray.instanceMatrix.needsUpdate = true;
  }

  /** Renders into the target, saving and restoring the renderer's target and clear state. */
  private render(renderer: WebGLRenderer): void {
    this.state.save(renderer);
    renderer.xr.enabled = false;
    renderer.autoClear = true;
    renderer.setClearColor(this.fogColour, 1);
    if (!this.skyCached) {
      renderer.setRenderTarget(this.skyCache);
      renderer.render(this.skyCacheMesh, this.camera);
      this.skyCached = true;
    }
    renderer.setRenderTarget(this.target);
    renderer.render(this.scene, this.camera);
    this.rendered = true;
    this.frame++;
    this.lastRenderer = renderer;

    this.state.restore(renderer);
  }
}

/** Emits one object of a row's period: x, z within the period (m), scale, yaw (rad), tint. */
type Emit = (x: number, z: number, scale: number, yaw: number, tint?: number) => void;
