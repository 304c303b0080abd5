/**
 * What a road scene of a given seed holds that never changes: the ground's noise texture, the
 * hills and their ridge, the guard-rail beam and every roadside row baked into chunks. About
 * 6.5 MB of typed arrays, the same for every windshield with that seed, so all the road scenes of
 * a page share one copy (they draw with one shared renderer): the first to ask builds it, the
 * last to let go disposes it.
 */
import { Matrix4, Quaternion, Vector3, type BufferGeometry, type DataTexture } from 'three';
import { CHUNK_LENGTH, EYE_X, LAMP_PERIOD, STREET_LAMP, VISIBLE_DISTANCE } from './layout';
import { bake, box, broadleaf, conifer, delineator, hills, lampPost, merge, utilityPole } from './props';
import { createGroundNoiseTexture, createNoise, createRandom } from './textures';

/** Emits one object of a row's period: x, z within the period (m), scale, yaw (rad), tint. */
type Emit = (x: number, z: number, scale: number, yaw: number, tint?: number) => void;

/**
 * A row of identical objects repeating every `period` m, baked into static chunks (one per side of
 * the road and CHUNK_LENGTH m of it), with each chunk's bounds in row coordinates for culling.
 */
export interface StaticRow {
  period: number;
  /** The chunks' geometries, bounding sphere and box computed. */
  geometries: BufferGeometry[];
  /** Each chunk's bounding sphere: centre (3 floats each) and radius. */
  centres: Float32Array;
  radii: Float32Array;
  /** Each chunk's bounding box: min x, y, z, max x, y, z. */
  boxes: Float32Array;
}

/** Shared and read-only: a scene makes its own meshes and materials over these. */
export interface RoadStatics {
  readonly seed: number;
  /** The ground's noise (createGroundNoiseTexture). */
  readonly noise: DataTexture;
  readonly hills: BufferGeometry;
  /** The hills' ridge per vertex, left to right: direction (rad from straight ahead), distance from the eye and height, m. */
  readonly hillRidge: readonly number[];
  /** The median's guard-rail beam (uniform along z: it does not scroll). */
  readonly beam: BufferGeometry;
  /** Guard-rail posts, lamp posts, utility poles, delineators, conifers, broadleaves. */
  readonly rows: readonly StaticRow[];
}

const scratchPosition = new Vector3();
const scratchScale = new Vector3();
const scratchQuaternion = new Quaternion();
const yAxis = new Vector3(0, 1, 0);

const shared = new Map<number, { statics: RoadStatics; users: number }>();

/** The statics of `seed`, built on first use; give each back with {@link releaseRoadStatics}. */
export function acquireRoadStatics(seed: number): RoadStatics {
  let entry = shared.get(seed);
  if (entry === undefined) shared.set(seed, (entry = { statics: buildRoadStatics(seed), users: 0 }));
  entry.users++;
  return entry.statics;
}

/** Gives back statics from {@link acquireRoadStatics}; the last user's release disposes them. */
export function releaseRoadStatics(statics: RoadStatics): void {
  const entry = shared.get(statics.seed);
  if (entry === undefined || entry.statics !== statics) return;
  if (--entry.users > 0) return;
  shared.delete(statics.seed);
  statics.noise.dispose();
  statics.hills.dispose();
  statics.beam.dispose();
  for (const row of statics.rows) for (const geometry of row.geometries) geometry.dispose();
}

/** How many seeds' statics are held now (tests). */
export function heldRoadStatics(): number {
  return shared.size;
}

/** Draws everything from one stream of `seed`, in one fixed order: the same seed, the same road. */
function buildRoadStatics(seed: number): RoadStatics {
  const random = createRandom(seed);
  const noise = createGroundNoiseTexture(createNoise(random));
  const hillRidge: number[] = [];
  const hillGeometry = hills(random, hillRidge);
  const beam = merge([box(0.06, 0.32, VISIBLE_DISTANCE + 20, 0, 0, 0, '#9ea3a6')]);
  const rows: StaticRow[] = [];
  rows.push(bakeRow(merge([box(0.1, 0.75, 0.14, 0, 0.375, 0, '#7f8487')]), 4, (emit) => emit(-5.35, 0, 1, 0)));
  rows.push(bakeRow(lampPost(), LAMP_PERIOD, (emit) => emit(STREET_LAMP.x, 0, 1, 0)));
  rows.push(bakeRow(utilityPole(), 45, (emit) => emit(13, 20, 1, 0.05)));
  rows.push(bakeRow(delineator(), 25, (emit) => emit(6.9, 0, 1, 0)));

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
  rows.push(bakeRow(conifer(), woodsPeriod, (emit) => tint(emit, conifers)));
  rows.push(bakeRow(broadleaf(), woodsPeriod, (emit) => tint(emit, broadleaves)));
  return { seed, noise, hills: hillGeometry, hillRidge, beam, rows };
}

/**
 * Bakes a row. `layout` emits one period's objects (x, z in [0, period), uniform scale, yaw,
 * optional brightness tint); the pattern is repeated enough times that, shifted by any offset in
 * [0, period), it covers the road from behind the camera to the fog. The copies are baked into
 * static geometry, one per side of the road and CHUNK_LENGTH m of it, not drawn as instances:
 * SwiftShader runs an instanced draw as one draw per instance, each a small batch on one thread,
 * where one large draw is shared by all its threads (the woods' wall time about halves).
 * `geometry` (the prototype) is disposed.
 */
function bakeRow(geometry: BufferGeometry, period: number, layout: (emit: Emit) => void): StaticRow {
  const pattern: Array<[number, number, number, number, number]> = [];
  layout((x, z, scale, yaw, tintValue = 1) => pattern.push([x, z % period, scale, yaw, tintValue]));
  const copies = Math.ceil(VISIBLE_DISTANCE / period) + 2;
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
  const row: StaticRow = {
    period,
    geometries: [],
    centres: new Float32Array(groups.size * 3),
    radii: new Float32Array(groups.size),
    boxes: new Float32Array(groups.size * 6),
  };
  for (const key of [...groups.keys()].sort((a, b) => a - b)) {
    const { transforms, tints } = groups.get(key)!;
    const chunk = bake(geometry, transforms, tints);
    chunk.computeBoundingSphere();
    chunk.computeBoundingBox();
    const i = row.geometries.length;
    chunk.boundingBox!.min.toArray(row.boxes, i * 6);
    chunk.boundingBox!.max.toArray(row.boxes, i * 6 + 3);
    chunk.boundingSphere!.center.toArray(row.centres, i * 3);
    row.radii[i] = chunk.boundingSphere!.radius;
    row.geometries.push(chunk);
  }
  geometry.dispose();
  return row;
}
