/** Drop states (`DropPool.settled`). */
/** Integrated every step and searching for neighbours (also any drop something just touched). */
export const MOVING = 0;
/** Pinned, searched once since, and untouched: skipped by the integration and the neighbour search. */
export const SETTLED = 1;
/** Pinned in this step's integration: it searches once, then the clean-up makes it SETTLED. */
export const PINNED_UNSEARCHED = 2;
/** Pinned where a gust may still depin it: skipped until `calmUntil`, then integrated again. */
export const GUST_WATCH = 3;

let staggered = 0;

/**
 * A per-drop array whose start lies a different number of cache lines past a page boundary from
 * the last one's. Large arrays are page-aligned, so arrays of one capacity all started at the same
 * offset within a page, where a loop reading and writing several of them at one index (every pass
 * over the drops) can stall on 4K aliasing, loads waiting on stores to other arrays. Measured: the
 * step at 100k drops took 4.0–4.7 ms instead of 3.0 in most processes before, in a quarter after.
 */
export function perDrop<T extends Float64Array | Float32Array | Int32Array | Uint32Array | Uint8Array>(
  kind: { new (buffer: ArrayBuffer, byteOffset: number, length: number): T; BYTES_PER_ELEMENT: number },
  capacity: number,
): T {
  const offset = ((staggered++ * 5) % 64) * 64; // 0 … 4032 bytes, 5 lines apart, a whole number of elements
  return new kind(new ArrayBuffer(offset + capacity * kind.BYTES_PER_ELEMENT), offset, capacity);
}

/**
 * The drop pool: structure of arrays, allocated once at a fixed capacity, with a live `count`.
 * Drops 0 … count−1 are live; the simulation removes a drop by moving the last live drop into its
 * slot, so indices are not stable across steps: use `id` to follow a drop. All quantities SI (m, m/s, m³, s).
 *
 * Renderers read these arrays directly and must never write them.
 */
export class DropPool {
  readonly capacity: number;
  /** Number of live drops. */
  count = 0;

  /** Position on the glass, surface coordinates (m): u across, v up the slope. */
  readonly posU: Float64Array;
  readonly posV: Float64Array;
  /** Velocity in surface coordinates, m/s. */
  readonly velU: Float64Array;
  readonly velV: Float64Array;
  /** Volume, m³. */
  readonly volume: Float64Array;
  /** Footprint radius seen from above, m (hemisphere: R with V = (2/3) π R³). Merging and drawing use it. */
  readonly radius: Float64Array;
  /** Apex height, m (hemisphere: = radius). */
  readonly height: Float64Array;
  /** Mass, kg. */
  readonly mass: Float64Array;
  /** 1 while contact-angle hysteresis holds the drop still, else 0. */
  readonly pinned: Uint8Array;
  /** |velocity|, m/s (for rendering). */
  readonly speed: Float32Array;
  /** Elongation along the velocity for rendering (1 = round), fig. 12. */
  readonly stretch: Float32Array;
  /**
   * Simulated time at the start of the step the drop appeared in, s: its age is sim.time − born (a
   * birth time, not an age, so that the drops at rest cost nothing per step).
   */
  readonly born: Float64Array;
  /**
   * For a drop pinned where a gust may still depin it (GUST_WATCH): the simulated time before which
   * no gust can, s; its forces are rechecked from then on.
   */
  readonly calmUntil: Float64Array;
  /**
   * A GUST_WATCH drop's gust when last checked (m/s, across and up) and the change of the air it
   * holds against from there (m/s; −1: none, it settles): due at calmUntil, it is integrated again
   * only once the gust has changed by more.
   */
  readonly watchU: Float64Array;
  readonly watchV: Float64Array;
  readonly watchCalm: Float64Array;
  /** The simulated time claim() writes into `born`; the simulation sets it before each step, s. */
  readonly clock = new Float64Array(1);
  /** Stable identity, unique for the life of the simulation. */
  readonly id: Uint32Array;
  /** 1 while a wiper blade carries the drop. */
  readonly wiped: Uint8Array;
  /**
   * Where the step may skip the drop (the four states below): MOVING is integrated and searches for
   * neighbours; PINNED_UNSEARCHED was pinned this step and searches once; SETTLED has not moved
   * since and skips both; GUST_WATCH is pinned where a gust may still depin it, and is integrated
   * again once `calmUntil` has passed.
   */
  readonly settled: Uint8Array;
  /**
   * Outline of a running drop (`pearling: 'on'`, pearling.ts): 0 rounded, 1 a corner at the rear,
   * 2 a cusp shedding pearls; always 0 with pearling off. For rendering.
   */
  readonly shape: Uint8Array;
  /** Water the cusp's tail has drawn since the last pearl, m³ (pearling.ts). */
  readonly tail: Float64Array;
  /**
   * A merged drop that stays pinned keeps the oval of the two footprints it joined (stages/merge.ts):
   * its outline's second harmonic a₂ (0: round) and the long axis, rad from +u. For rendering.
   */
  readonly peanut: Float64Array;
  readonly peanutAxis: Float64Array;

  /** Per-drop constants cached when the volume or the parameters change (not per step). */
  /** Retention force magnitude k γ 2R_c Δcos, N. */
  readonly retention: Float64Array;
  /**
   * The retention force the last step held or slowed the drop with, N: `retention` scaled by the
   * contact-angle field and the wet film where they act; −1 until a step has run.
   */
  readonly holding: Float64Array;
  /** Drag prefactor ½ ρ_a S (h/δ)^{2n}, kg/m (multiply by C_D |V| to get the linear drag coefficient). */
  readonly dragFactor: Float64Array;
  /** Boundary-layer speed factor (h/δ)^n (or 1 above δ), h the drop height. */
  readonly windFactor: Float64Array;
  /** Rolling resistance coefficient c_roll μ_w h, kg/s (h the drop height, eq. 5). */
  readonly rolling: Float64Array;

  private nextId = 1;

  constructor(capacity: number) {
    if (!Number.isInteger(capacity) || capacity < 1) throw new RangeError(`capacity must be a positive integer, got ${capacity}`);
    this.capacity = capacity;
    this.posU = perDrop(Float64Array, capacity);
    this.posV = perDrop(Float64Array, capacity);
    this.velU = perDrop(Float64Array, capacity);
    this.velV = perDrop(Float64Array, capacity);
    this.volume = perDrop(Float64Array, capacity);
    this.radius = perDrop(Float64Array, capacity);
    this.height = perDrop(Float64Array, capacity);
    this.mass = perDrop(Float64Array, capacity);
    this.pinned = perDrop(Uint8Array, capacity);
    this.speed = perDrop(Float32Array, capacity);
    this.stretch = perDrop(Float32Array, capacity);
    this.born = perDrop(Float64Array, capacity);
    this.calmUntil = perDrop(Float64Array, capacity);
    this.watchU = perDrop(Float64Array, capacity);
    this.watchV = perDrop(Float64Array, capacity);
    this.watchCalm = perDrop(Float64Array, capacity);
    this.id = perDrop(Uint32Array, capacity);
    this.wiped = perDrop(Uint8Array, capacity);
    this.settled = perDrop(Uint8Array, capacity);
    this.shape = perDrop(Uint8Array, capacity);
    this.peanut = perDrop(Float64Array, capacity);
    this.peanutAxis = perDrop(Float64Array, capacity);
    this.tail = perDrop(Float64Array, capacity);
    this.retention = perDrop(Float64Array, capacity);
    this.holding = perDrop(Float64Array, capacity);
    this.dragFactor = perDrop(Float64Array, capacity);
    this.windFactor = perDrop(Float64Array, capacity);
    this.rolling = perDrop(Float64Array, capacity);
  }

  /** Appends a drop and returns its index, or −1 when the pool is full. Caller fills derived fields. */
  push(u: number, v: number, velU: number, velV: number, volume: number): number {
    const i = this.claim();
    if (i < 0) return -1;
    this.posU[i] = u;
    this.posV[i] = v;
    this.velU[i] = velU;
    this.velV[i] = velV;
    this.volume[i] = volume;
    this.pinned[i] = velU === 0 && velV === 0 ? 1 : 0;
    this.speed[i] = Math.sqrt(velU * velU + velV * velV);
    return i;
  }

  /**
   * Appends a drop at rest at the origin with a fresh id and returns its index (−1 when full); the
   * caller writes its position and volume into the arrays. Takes no floating-point arguments
   * (docs/hot-path.md H3).
   */
  claim(): number {
    if (this.count >= this.capacity) return -1;
    const i = this.count++;
    this.posU[i] = 0;
    this.posV[i] = 0;
    this.velU[i] = 0;
    this.velV[i] = 0;
    this.volume[i] = 0;
    this.pinned[i] = 1;
    this.speed[i] = 0;
    this.stretch[i] = 1;
    this.born[i] = this.clock[0];
    this.calmUntil[i] = 0;
    this.watchCalm[i] = -1;
    this.wiped[i] = 0;
    this.settled[i] = MOVING;
    this.shape[i] = 0;
    this.tail[i] = 0;
    this.peanut[i] = 0;
    this.peanutAxis[i] = 0;
    this.holding[i] = -1;
    this.id[i] = this.nextId++;
    if (this.nextId > 0x7fffffff) this.nextId = 1; // stays a small integer
    return i;
  }

  /** Removes drop i: the last live drop moves into its slot, every per-drop array with it (tests/sim/removal.test.ts). */
  swapRemove(i: number): void {
    const last = --this.count;
    if (i === last) return;
    this.posU[i] = this.posU[last];
    this.posV[i] = this.posV[last];
    this.velU[i] = this.velU[last];
    this.velV[i] = this.velV[last];
    this.volume[i] = this.volume[last];
    this.radius[i] = this.radius[last];
    this.height[i] = this.height[last];
    this.mass[i] = this.mass[last];
    this.pinned[i] = this.pinned[last];
    this.speed[i] = this.speed[last];
    this.stretch[i] = this.stretch[last];
    this.born[i] = this.born[last];
    this.calmUntil[i] = this.calmUntil[last];
    this.watchU[i] = this.watchU[last];
    this.watchV[i] = this.watchV[last];
    this.watchCalm[i] = this.watchCalm[last];
    this.id[i] = this.id[last];
    this.wiped[i] = this.wiped[last];
    this.settled[i] = this.settled[last];
    this.shape[i] = this.shape[last];
    this.tail[i] = this.tail[last];
    this.peanut[i] = this.peanut[last];
    this.peanutAxis[i] = this.peanutAxis[last];
    this.retention[i] = this.retention[last];
    this.holding[i] = this.holding[last];
    this.dragFactor[i] = this.dragFactor[last];
    this.windFactor[i] = this.windFactor[last];
    this.rolling[i] = this.rolling[last];
  }

  clear(): void {
    this.count = 0;
  }
}
