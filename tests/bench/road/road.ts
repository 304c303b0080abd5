// Road-scene cost breakdown (tests/bench/road/run.ts opens it): renders RoadSceneSource into its
// target with parts of the scene hidden or replaced, each frame timed to GPU completion (a 1-pixel
// readRenderTargetPixels after the render waits for SwiftShader to finish), variants interleaved.
//   ?variants=full,empty,no-sky,no-ground+no-fog,...&rounds=4&frames=4&size=1024x512
// A variant is `+`-joined edits (see EDITS) and options `samples=N`, `mipmaps=0|1`, `seed=N`,
// `rain=MM_PER_H` (the falling rain and, driving at 25 m/s, the spray). To
// compare with an earlier version of the scene, run this page from a worktree of that commit.
import {
  BackSide,
  type FogExp2,
  LinearFilter,
  LinearMipmapNearestFilter,
  DepthTexture,
  FloatType,
  UnsignedShortType,
  LinearSRGBColorSpace,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  WebGLRenderer,
  type WebGLRenderTarget,
  type InstancedMesh,
  type Material,
  type Object3D,
  type Scene,
  type ShaderMaterial,
} from 'three';
import { RoadSceneSource, type RoadSceneOptions } from '../../../src/background/roadScene';
import { rawCosts } from './raw';

interface Internals {
  scene: Scene;
  // baked chunks (earlier versions: one instanced mesh per row)
  rows: Array<{ mesh?: InstancedMesh; chunks?: Mesh[]; period: number }>;
  groundMaterial: ShaderMaterial;
  traffic: { bodies: InstancedMesh; lamps: InstancedMesh; halos: InstancedMesh; spray: InstancedMesh } | null;
  rain?: { meshes: Mesh[] };
}

function meshes(scene: Scene): Mesh[] {
  const list: Mesh[] = [];
  scene.traverse((object: Object3D) => {
    if ((object as Mesh).isMesh) list.push(object as Mesh);
  });
  return list;
}

/** Takes objects out of the scene (not just invisible: the scene culls by setting visibility). */
function hide(objects: Array<Object3D | null | undefined>): void {
  for (const object of objects) object?.removeFromParent();
}

const rowMeshes = (s: Internals, i?: number): Mesh[] =>
  s.rows.filter((_, k) => i === undefined || k === i).flatMap((r): Mesh[] => r.chunks ?? [r.mesh!]);
const sky = (s: Internals) => meshes(s.scene).find((m) => (m.material as Material).side === BackSide);
// the ground: the carriageway and the verges, sharing uniforms (earlier versions: one mesh)
const grounds = (s: Internals) => meshes(s.scene).filter((m) => (m.material as ShaderMaterial).uniforms?.uTravel !== undefined);
const ground = (s: Internals) => grounds(s)[0];
const plain = (s: Internals) =>
  meshes(s.scene).filter((m) => !(m as InstancedMesh).isInstancedMesh && m !== sky(s) && !grounds(s).includes(m) && !rowMeshes(s).includes(m));

function cullAt(s: Internals, distance: number): void {
  const fog = s.scene.fog as FogExp2;
  const density = fog.density;
  fog.density = Math.sqrt(5.8) / distance;
  (s as unknown as { updateCullFrustum(): void }).updateCullFrustum();
  fog.density = density;
}

const EDITS: Record<string, (s: Internals) => void> = {
  empty: (s) => hide(meshes(s.scene)),
  // rows culled nearer than the fog's cut-off, to see what the far woods cost (looks different)
  'cull-100': (s) => cullAt(s, 100),
  'cull-150': (s) => cullAt(s, 150),
  'cull-200': (s) => cullAt(s, 200),
  'cull-250': (s) => cullAt(s, 250),
  'cull-280': (s) => cullAt(s, 280),
  // every chunk drawn (no frustum, fog or hill culling), to check that culling changes nothing
  'no-cull': (s) => {
    (s as unknown as { cull(row: { chunks: Mesh[] }): void }).cull = (row) => {
      for (const chunk of row.chunks) chunk.visible = true;
    };
  },
  'noise-mip-nearest': (s) => void (s.groundMaterial.uniforms.uNoise.value.minFilter = LinearMipmapNearestFilter),
  'noise-linear': (s) => void (s.groundMaterial.uniforms.uNoise.value.minFilter = LinearFilter),
  'aniso-1': (s) => void (s.groundMaterial.uniforms.uNoise.value.anisotropy = 1),
  'aniso-2': (s) => void (s.groundMaterial.uniforms.uNoise.value.anisotropy = 2),
  'aniso-4': (s) => void (s.groundMaterial.uniforms.uNoise.value.anisotropy = 4),
  // pixels out of the picture: what is left is vertex processing and triangle setup
  scissor: (s) => {
    const target = (s as unknown as { target: WebGLRenderTarget }).target;
    target.scissorTest = true;
    target.scissor.set(0, 0, 1, 1);
  },
  'depth32f': (s) => {
    const target = (s as unknown as { target: WebGLRenderTarget }).target;
    target.depthTexture = new DepthTexture(target.width, target.height, FloatType);
  },
  'depth16': (s) => {
    const target = (s as unknown as { target: WebGLRenderTarget }).target;
    target.depthTexture = new DepthTexture(target.width, target.height, UnsignedShortType);
  },
  'linear-target': (s) => {
    (s as unknown as { target: { texture: { colorSpace: string } } }).target.texture.colorSpace = LinearSRGBColorSpace;
  },
  'no-depth-resolve': (s) => {
    (s as unknown as { target: { resolveDepthBuffer: boolean } }).target.resolveDepthBuffer = false;
  },
  'only-ground': (s) => hide(meshes(s.scene).filter((m) => !grounds(s).includes(m))),
  'only-sky': (s) => hide(meshes(s.scene).filter((m) => m !== sky(s))),
  'only-rows': (s) => hide(meshes(s.scene).filter((m) => !rowMeshes(s).includes(m))),
  'no-sky': (s) => hide([sky(s)]),
  'no-ground': (s) => hide(grounds(s)),
  'no-hills': (s) => hide([plain(s)[0]]),
  'only-hills': (s) => hide(meshes(s.scene).filter((m) => m !== plain(s)[0])),
  'no-beam': (s) => hide([plain(s)[1]]),
  'no-rows': (s) => hide(rowMeshes(s)),
  'no-posts': (s) => hide(rowMeshes(s, 0)),
  'no-lamps': (s) => hide(rowMeshes(s, 1)),
  'no-poles': (s) => hide(rowMeshes(s, 2)),
  'no-delineators': (s) => hide(rowMeshes(s, 3)),
  'no-conifers': (s) => hide(rowMeshes(s, 4)),
  'no-broadleaves': (s) => hide(rowMeshes(s, 5)),
  'no-traffic': (s) => hide([s.traffic?.bodies, s.traffic?.lamps, s.traffic?.halos, s.traffic?.spray]),
  'no-cars': (s) => hide([s.traffic?.bodies]),
  'no-halos': (s) => hide([s.traffic?.halos]),
  'no-spray': (s) => hide([s.traffic?.spray]),
  'no-rain': (s) => hide(s.rain?.meshes ?? []),
  'no-near-rain': (s) => hide([s.rain?.meshes[0]]),
  'no-far-rain': (s) => hide([s.rain?.meshes[1]]),
  'no-fog': (s) => {
    s.scene.fog = null;
    for (const m of meshes(s.scene)) (m.material as Material).needsUpdate = true;
  },
  'ground-basic': (s) => {
    for (const m of grounds(s)) m.material = new MeshBasicMaterial({ color: 0x333333 });
  },
  'ground-nostreaks': (s) => {
    for (const mesh of grounds(s)) {
      const m = mesh.material as ShaderMaterial;
      if (m.defines.STREAK_CARS !== undefined) m.defines.STREAK_CARS = '';
      else m.fragmentShader = m.fragmentShader.replace(/for \(int i = 0; i < (LIGHT|CAR)_COUNT[\s\S]*?\n  }\n/, '');
      m.needsUpdate = true;
    }
  },
  'ground-nonoise': (s) => {
    for (const mesh of grounds(s)) {
      const m = mesh.material as ShaderMaterial;
      m.fragmentShader = m.fragmentShader.replace(/texture2D\(uNoise, [^;]*\)\.(\w+)/g, (_, c: string) => (c.length === 1 ? '0.5' : `vec${c.length}(0.5)`));
      m.needsUpdate = true;
    }
  },
  'sky-basic': (s) => {
    sky(s)!.material = new MeshBasicMaterial({ color: 0x888888, side: BackSide, depthWrite: false, fog: false });
  },
  'lambert-basic': (s) => {
    for (const m of meshes(s.scene)) {
      const material = m.material as MeshLambertMaterial;
      if (material.isMeshLambertMaterial) {
        m.material = new MeshBasicMaterial({ color: material.color, vertexColors: material.vertexColors });
      }
    }
  },
};

interface Variant {
  name: string;
  /** Time the constructor took (CPU, JS), ms. */
  constructMs: number;
  source: RoadSceneSource;
  times: number[];
  calls: number;
  triangles: number;
}

const pixel = new Uint8Array(4);

function makeVariant(name: string, width: number, height: number): Variant {
  const options: RoadSceneOptions = { width, height };
  const edits: string[] = [];
  for (const part of name.split('+')) {
    const [key, value] = part.split('=');
    if (key === 'samples') options.samples = Number(value);
    else if (key === 'mipmaps') options.mipmaps = value === '1';
    else if (key === 'seed') options.seed = Number(value);
    else if (key === 'rain') options.rainRate = Number(value);
    else if (key !== 'full') edits.push(key);
  }
  const constructStart = performance.now();
  const source = new RoadSceneSource(options);
  const constructMs = +(performance.now() - constructStart).toFixed(1);
  for (const edit of edits) {
    if (!EDITS[edit]) throw new Error(`unknown edit ${edit}`);
    EDITS[edit](source as unknown as Internals);
  }
  return { name, source, times: [], calls: 0, triangles: 0, constructMs };
}

function frame(renderer: WebGLRenderer, variant: Variant, travel: number): number {
  const t0 = performance.now();
  variant.source.travel = travel;
  // in the rain, a 60th of a second at 25 m/s: the rain falls and the cars spray
  if (variant.source.rainRate > 0) variant.source.update(renderer, 1 / 60, 25);
  else variant.source.update(renderer, 0, 0);
  // the target drawn into (renderTarget may be a read-back copy)
  renderer.readRenderTargetPixels((variant.source as unknown as { target: WebGLRenderTarget }).target, 0, 0, 1, 1, pixel);
  return performance.now() - t0;
}

/** Set up by run() in `?driven=1` mode: the runner times batches of frames by process CPU time. */
interface Driven {
  names: string[];
  /** Renders `frames` redraws of variant `index`; returns the wall time, ms. */
  batch(index: number, frames: number): number;
}

async function run(): Promise<unknown> {
  const query = new URLSearchParams(location.search);
  const canvas = document.getElementById('view') as HTMLCanvasElement;
  const renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false, powerPreference: 'high-performance' });
  renderer.info.autoReset = true;
  const [width, height] = (query.get('size') ?? '1024x512').split('x').map(Number);
  if (query.get('compare')) return compare(renderer, query, width, height);
  if (query.get('raw')) return Object.entries(rawCosts(renderer.getContext() as WebGL2RenderingContext, width, height)).map(([k, v]) => ({ raw: k, ms: v }));
  const rounds = Number(query.get('rounds') ?? 4);
  const frames = Number(query.get('frames') ?? 4);
  const names = (query.get('variants') ?? 'full').split(',');
  const variants: Variant[] = names.map((name) => makeVariant(name, width, height));

  // every variant sees the same sequence of distinct distances (each frame really redraws)
  let travel = 400;
  if (query.get('driven')) {
    for (const variant of variants) frame(renderer, variant, travel);
    const travels = variants.map(() => travel);
    window.roadDriven = {
      names,
      batch(index, count) {
        const t0 = performance.now();
        for (let i = 0; i < count; i++) frame(renderer, variants[index], (travels[index] += 0.7));
        return performance.now() - t0;
      },
    };
    return variants.map((v) => ({ variant: v.name, calls: renderer.info.render.calls }));
  }
  for (let i = 0; i < 2; i++, travel += 0.7) {
    for (const variant of variants) {
      frame(renderer, variant, travel);
      variant.calls = renderer.info.render.calls;
      variant.triangles = renderer.info.render.triangles;
    }
  }
  for (let round = 0; round < rounds; round++) {
    for (const variant of variants) {
      for (let i = 0; i < frames; i++) variant.times.push(frame(renderer, variant, travel + 0.7 * i));
      await new Promise((r) => setTimeout(r, 0));
    }
    travel += 0.7 * frames;
  }
  const results = variants.map((v) => {
    const sorted = [...v.times].sort((a, b) => a - b);
    return {
      variant: v.name,
      medianMs: +sorted[Math.floor(sorted.length / 2)].toFixed(1),
      minMs: +sorted[0].toFixed(1),
      calls: v.calls,
      triangles: v.triangles,
      constructMs: v.constructMs,
    };
  });
  const full = results.find((r) => r.variant === 'full');
  if (full) for (const r of results) Object.assign(r, { savedMs: +(full.medianMs - r.medianMs).toFixed(1) });
  if (query.get('show')) {
    // draw the last variant's picture on the canvas for a screenshot
    const v = variants[variants.length - 1];
    const { Mesh: M, PlaneGeometry, OrthographicCamera } = await import('three');
    renderer.setSize(width, height, false);
    const plane = new M(new PlaneGeometry(2, 2), new MeshBasicMaterial({ map: v.source.texture }));
    renderer.setRenderTarget(null);
    renderer.render(plane, new OrthographicCamera(-1, 1, 1, -1, -1, 1));
  }
  return results;
}

/**
 * ?compare=A,B&positions=N&step=M: renders variants A and B at N distances M m apart and reports
 * the largest and mean difference of their pictures (linear RGBA8 bytes of the target).
 */
function compare(renderer: WebGLRenderer, query: URLSearchParams, width: number, height: number): unknown {
  const [a, b] = query.get('compare')!.split(',').map((name) => makeVariant(name, width, height));
  const positions = Number(query.get('positions') ?? 20);
  const step = Number(query.get('step') ?? 3.1);
  const pa = new Uint8Array(width * height * 4);
  const pb = new Uint8Array(width * height * 4);
  let worst = 0;
  let worstAt = 0;
  let sum = 0;
  let differing = 0;
  for (let k = 0; k < positions; k++) {
    const travel = 400 + k * step;
    for (const [v, pixels] of [[a, pa], [b, pb]] as const) {
      v.source.travel = travel;
      v.source.update(renderer, 0, 0);
      renderer.readRenderTargetPixels((v.source as unknown as { target: WebGLRenderTarget }).target, 0, 0, width, height, pixels);
    }
    for (let i = 0; i < pa.length; i++) {
      const d = Math.abs(pa[i] - pb[i]);
      sum += d;
      if (d > 0) differing++;
      if (d > worst) [worst, worstAt] = [d, travel];
    }
  }
  return [{ compare: query.get('compare'), positions, step, maxDifference: worst, at: worstAt, meanDifference: sum / (pa.length * positions), differingBytes: differing }];
}

declare global {
  interface Window {
    roadResult?: unknown;
    roadError?: string;
    roadDriven?: Driven;
  }
}

run().then(
  (value) => (window.roadResult = value),
  (error: unknown) => (window.roadError = error instanceof Error ? `${error.message}\n${error.stack}` : String(error)),
);
