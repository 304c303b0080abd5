/**
 * The static micro-droplet distribution of paper §4.2: rain many tiny drops one by one onto a
 * periodic unit tile of glass, merging drops that touch, and keep what is left. Pure and
 * deterministic for a seed; no DOM, no three.js, so it runs in Node (scripts/gen-mist.ts) and in a
 * browser alike.
 *
 * Units. Positions and radii are in tile units: the tile is the unit square [0, 1)², periodic in x
 * and y (it tiles), and stands for `tileSize` metres of glass (0.1 m by default). A drop's radius
 * is its silhouette radius seen from above (see cap.ts), so its volume is `volumeFactor · r³`
 * (tile units³) at the fixed contact angle.
 *
 * Drop sizes. Fine drizzle and the mist a car throws up are well described by a log-normal
 * spectrum of diameters (the usual fit for fog and drizzle; Marshall–Palmer's exponential holds
 * for rain drops, not for the sub-0.2 mm end). The diameter D of the free spherical drop is
 * sampled as ln D ~ N(ln medianDiameter, diameterSpread²), truncated by rejection to
 * [minDiameter, maxDiameter] = [10 µm, 1 mm], and its volume becomes a cap on the glass. The
 * median (18.5 µm) and spread (0.6) are tuned so that 10 million drops on a 0.1 m tile end with
 * about 2 million drops, as in the paper.
 *
 * Merging. When a new drop overlaps existing drops it absorbs all of them at once: volumes add
 * (hemispherical-family caps, V ∝ r³), the centre moves to the volume-weighted centroid (taken
 * across the periodic seam), and the grown drop is tested again until it touches nothing
 * (cascades). Hence after every insertion no two drops overlap.
 *
 * Neighbour search. Drops are sorted by radius band into levels, each with a uniform grid of
 * bucketed doubly linked lists in preallocated typed arrays, resized to its population as the rain
 * goes on (see DropField), so a query reads about 2×2 cells on each level and the few drops that
 * grew large sit on coarse grids with few cells.
 */
import { capShape } from './cap';
import { MistRandom } from './random';

/** Parameters of the mist generator; SI units (m, rad) unless stated. */
export interface MistParams {
  /** Number of drops rained onto the tile. */
  drops: number;
  /** Seed of the random stream (positions and sizes). Integer ≥ 0. */
  seed: number;
  /** Side of the square tile, m. */
  tileSize: number;
  /** Median diameter of the free spherical drops, m. */
  medianDiameter: number;
  /** Standard deviation of ln D (log-normal spread). */
  diameterSpread: number;
  /** Smallest diameter sampled, m. */
  minDiameter: number;
  /** Largest diameter sampled, m. */
  maxDiameter: number;
  /** Static contact angle of the micro-droplets on the coated glass, radians. */
  contactAngle: number;
}

export const DEFAULT_MIST_PARAMS: Readonly<MistParams> = Object.freeze({
  drops: 10_000_000,
  seed: 1,
  tileSize: 0.1,
  medianDiameter: 18.5e-6,
  diameterSpread: 0.6,
  minDiameter: 10e-6,
  maxDiameter: 1e-3,
  contactAngle: (100 * Math.PI) / 180,
});

/** The surviving drops, compact structure of arrays (tile units), plus bookkeeping. */
export interface MistDrops {
  /** Number of drops. */
  count: number;
  /** Centre x in [0, 1). */
  x: Float64Array;
  /** Centre y in [0, 1). */
  y: Float64Array;
  /** Silhouette radius, tile units. */
  radius: Float64Array;
  /** Drops rained. */
  rained: number;
  /** Merge events (one absorbed drop each). */
  merges: number;
  /** Merge rounds after a drop's first: the grown drop reached further drops (cascades). */
  cascades: number;
  /** Σ r³ over every drop rained, tile units³ (multiply by volumeFactor for the volume). */
  rainedRadiusCubed: number;
  /** The parameters used. */
  params: MistParams;
}

/** Summary numbers of a generated distribution. */
export interface MistStatistics {
  rained: number;
  count: number;
  /** count / rained. */
  survivingFraction: number;
  /** Fraction of the glass covered by drop silhouettes (exact: the drops do not overlap). */
  coverage: number;
  /** Mean silhouette radius, m. */
  meanRadius: number;
  /** Largest silhouette radius, m. */
  maxRadius: number;
  /** Water on the tile spread as a film, m (volume / area). */
  waterDepth: number;
}

/**
 * Rain `params.drops` drops onto the periodic unit tile, merging touching drops, and return the
 * survivors. Same parameters → bit-identical arrays.
 */
export function generateMist(overrides: Partial<MistParams> = {}): MistDrops {
  const params: MistParams = { ...DEFAULT_MIST_PARAMS, ...overrides };
  validate(params);
  const shape = capShape(params.contactAngle);
  const random = new MistRandom(params.seed);
  const lnMedian = Math.log(params.medianDiameter);
  // free-drop diameter (m) → silhouette radius (tile units)
  const radiusPerDiameter = shape.radiusPerDiameter / params.tileSize;
  const field = new DropField(params.medianDiameter * radiusPerDiameter, Math.min(params.drops, 1 << 20));

  let rainedRadiusCubed = 0;
  let merges = 0;
  let cascades = 0;
  for (let drop = 0; drop < params.drops; drop++) {
    // rain: a new drop at a uniform position with a truncated log-normal diameter
    let x = random.next();
    let y = random.next();
    let diameter: number;
    do diameter = Math.exp(lnMedian + params.diameterSpread * random.nextNormal());
    while (diameter < params.minDiameter || diameter > params.maxDiameter);
    let r = diameter * radiusPerDiameter;
    rainedRadiusCubed += r * r * r;

    // merge: absorb everything the drop touches, again while the grown drop touches more
    let rounds = 0;
    for (let found = field.findTouching(x, y, r); found > 0; found = field.findTouching(x, y, r)) {
      if (rounds++ > 0) cascades++;
      let volume = r * r * r;
      let momentX = 0;
      let momentY = 0;
      for (let t = 0; t < found; t++) {
        const slot = field.touching[t];
        const rj = field.radiusOf(slot);
        const vj = rj * rj * rj;
        // offsets to the nearest periodic image, so the centroid is right across the seam
        let dx = field.xOf(slot) - x;
        dx -= Math.round(dx);
        let dy = field.yOf(slot) - y;
        dy -= Math.round(dy);
        volume += vj;
        momentX += vj * dx;
        momentY += vj * dy;
        field.remove(slot);
      }
      merges += found;
      x = wrapUnit(x + momentX / volume);
      y = wrapUnit(y + momentY / volume);
      r = Math.cbrt(volume);
      if (r >= 0.25) throw new RangeError('mist: a drop grew to a quarter of the tile; rain fewer or smaller drops');
    }

    // settle: the drop now touches nothing
    field.insert(x, y, r);
  }

  const survivors = field.compact();
  return { ...survivors, rained: params.drops, merges, cascades, rainedRadiusCubed, params };
}

/** x mod 1 in [0, 1). */
function wrapUnit(x: number): number {
  const w = x - Math.floor(x);
  return w < 1 ? w : 0; // −1e−17 + 1 rounds to 1
}

// Fields of one slot in DropField.slotData. The hot loop reads x, y, r and the next link of every
// candidate, so they are interleaved (32 bytes: half a cache line per drop, not four misses).
const X = 0;
const Y = 1;
const R = 2;
const NEXT = 3;
const STRIDE = 4;

/** Radius bands grow fourfold from one grid level to the next. */
const BAND_RATIO = 4;
/** Drops per cell a level's grid aims at when it is rebuilt (cells visited vs candidates tested). */
const DROPS_PER_CELL = 2;
/** Finest grid allowed, cells a side. */
const MAX_CELLS = 2048;

/**
 * The live drops and their neighbour grids. Slots hold drops; a free-slot stack recycles the
 * slots of absorbed drops. Drops are sorted into levels by radius band (level k holds radii up to
 * `bandRadius[k]`); each level has its own uniform grid, whose cells are doubly linked lists of
 * slots (heads in `cellHead`, links in `slotData[NEXT]` and `prevInCell`), all levels sharing one
 * cell index space. A query on a level reads the cells within its radius plus the level's largest
 * radius, so a level's cells are at least a band diameter wide (the query reads about 2×2 cells);
 * how much wider follows the level's population, which is only known as the rain goes on: every
 * so often (`rebuild`) the grids are resized to about DROPS_PER_CELL drops a cell and the slots
 * are renumbered in cell order (a counting sort), which also keeps the candidate reads contiguous
 * in memory.
 */
class DropField {
  /** Slots found by the last `findTouching`. */
  touching = new Int32Array(64);

  private readonly levelCount: number;
  /** Largest radius each level takes (the last level takes any), tile units. */
  private readonly bandRadius: Float64Array;
  /** Largest radius stored on each level since the last rebuild: the query reach. */
  private readonly levelMaxRadius: Float64Array;
  /** Live drops on each level (empty levels are skipped). */
  private readonly levelPopulation: Int32Array;
  /** Cells a side of each level's grid (a power of two). */
  private readonly levelCells: Int32Array;
  /** Index of each level's first cell in the shared cell space. */
  private readonly levelOffset: Int32Array;
  private totalCells = 0;
  /** First slot in each cell, −1 when empty. */
  private cellHead = new Int32Array(0);
  /** Scratch of the counting sort: cell starts, then ends. */
  private cellStart = new Int32Array(1);

  private capacity: number;
  /** STRIDE numbers per slot: x, y, r, next slot in the cell (−1 = end). */
  private slotData: Float64Array;
  /** The other buffer of the counting sort (swapped with slotData). */
  private sortedData: Float64Array;
  private prevInCell: Int32Array;
  /** Cell of each slot, −1 for a free slot. */
  private cellOf: Int32Array;
  private sortedCell: Int32Array;
  private freeSlots: Int32Array;
  private freeCount = 0;
  /** Slots 0 … usedSlots−1 have been handed out (live or free). */
  private usedSlots = 0;
  private liveCount = 0;
  private insertsSinceRebuild = 0;

  /**
   * @param typicalRadius the finest band holds radii up to twice this, tile units
   * @param initialCapacity slots allocated up front (the field doubles when it runs out)
   */
  constructor(typicalRadius: number, initialCapacity: number) {
    const bands: number[] = [];
    for (let r = 2 * typicalRadius; bands.length === 0 || bands[bands.length - 1] < 0.25; r *= BAND_RATIO) bands.push(r);
    this.levelCount = bands.length;
    this.bandRadius = new Float64Array(bands);
    this.levelMaxRadius = new Float64Array(this.levelCount);
    this.levelPopulation = new Int32Array(this.levelCount);
    this.levelCells = new Int32Array(this.levelCount);
    this.levelOffset = new Int32Array(this.levelCount);
    // before any population is known: the finest grid each band allows, up to 256 a side
    for (let k = 0; k < this.levelCount; k++) this.levelCells[k] = Math.min(256, this.widestCells(k));
    this.layOutCells();
    this.capacity = Math.max(1024, initialCapacity);
    this.slotData = new Float64Array(this.capacity * STRIDE);
    this.sortedData = new Float64Array(this.capacity * STRIDE);
    this.prevInCell = new Int32Array(this.capacity);
    this.cellOf = new Int32Array(this.capacity);
    this.sortedCell = new Int32Array(this.capacity);
    this.freeSlots = new Int32Array(this.capacity);
  }

  xOf(slot: number): number {
    return this.slotData[slot * STRIDE + X];
  }
  yOf(slot: number): number {
    return this.slotData[slot * STRIDE + Y];
  }
  radiusOf(slot: number): number {
    return this.slotData[slot * STRIDE + R];
  }

  /** Collect into `touching` every drop whose disc overlaps the disc (x, y, r); returns how many. */
  findTouching(x: number, y: number, r: number): number {
    const data = this.slotData;
    const cellHead = this.cellHead;
    let touching = this.touching;
    let found = 0;
    for (let k = 0; k < this.levelCount; k++) {
      if (this.levelPopulation[k] === 0) continue;
      const n = this.levelCells[k];
      const mask = n - 1;
      const reach = r + this.levelMaxRadius[k];
      let x0 = Math.floor((x - reach) * n);
      let x1 = Math.floor((x + reach) * n);
      let y0 = Math.floor((y - reach) * n);
      let y1 = Math.floor((y + reach) * n);
      // a reach that spans the tile visits each cell once (the periodic image is found by distance)
      if (x1 - x0 + 1 >= n) (x0 = 0), (x1 = n - 1);
      if (y1 - y0 + 1 >= n) (y0 = 0), (y1 = n - 1);
      const offset = this.levelOffset[k];
      for (let cy = y0; cy <= y1; cy++) {
        const row = offset + (cy & mask) * n;
        for (let cx = x0; cx <= x1; cx++) {
          for (let j = cellHead[row + (cx & mask)]; j >= 0; ) {
            const base = j * STRIDE;
            let dx = data[base + X] - x;
            dx -= Math.round(dx); // nearest periodic image
            let dy = data[base + Y] - y;
            dy -= Math.round(dy);
            const sum = r + data[base + R];
            if (dx * dx + dy * dy < sum * sum) {
              if (found === touching.length) {
                const more = new Int32Array(found * 2);
                more.set(touching);
                this.touching = touching = more;
              }
              touching[found++] = j;
            }
            j = data[base + NEXT];
          }
        }
      }
    }
    return found;
  }

  /** Unlink a drop from its cell and free its slot. */
  remove(slot: number): void {
    const cell = this.cellOf[slot];
    const prev = this.prevInCell[slot];
    const next = this.slotData[slot * STRIDE + NEXT];
    if (prev >= 0) this.slotData[prev * STRIDE + NEXT] = next;
    else this.cellHead[cell] = next;
    if (next >= 0) this.prevInCell[next] = prev;
    this.cellOf[slot] = -1;
    this.levelPopulation[this.levelOf(this.slotData[slot * STRIDE + R])]--;
    this.freeSlots[this.freeCount++] = slot;
    this.liveCount--;
  }

  /** Store a drop on its radius band's level. */
  insert(x: number, y: number, r: number): void {
    const k = this.levelOf(r);
    const cell = this.cellAt(k, x, y);
    let slot: number;
    if (this.freeCount > 0) slot = this.freeSlots[--this.freeCount];
    else {
      if (this.usedSlots === this.capacity) this.grow();
      slot = this.usedSlots++;
    }
    const data = this.slotData;
    const base = slot * STRIDE;
    data[base + X] = x;
    data[base + Y] = y;
    data[base + R] = r;
    this.cellOf[slot] = cell;
    this.prevInCell[slot] = -1;
    const head = this.cellHead[cell];
    data[base + NEXT] = head;
    if (head >= 0) this.prevInCell[head] = slot;
    this.cellHead[cell] = slot;
    this.levelPopulation[k]++;
    if (r > this.levelMaxRadius[k]) this.levelMaxRadius[k] = r;
    this.liveCount++;
    if (++this.insertsSinceRebuild > Math.max(1 << 16, this.liveCount >> 2)) this.rebuild();
  }

  /** The live drops in slot order (deterministic), as compact arrays. */
  compact(): { count: number; x: Float64Array; y: Float64Array; radius: Float64Array } {
    const count = this.liveCount;
    const out = { count, x: new Float64Array(count), y: new Float64Array(count), radius: new Float64Array(count) };
    let write = 0;
    for (let slot = 0; slot < this.usedSlots; slot++) {
      if (this.cellOf[slot] < 0) continue;
      out.x[write] = this.slotData[slot * STRIDE + X];
      out.y[write] = this.slotData[slot * STRIDE + Y];
      out.radius[write] = this.slotData[slot * STRIDE + R];
      write++;
    }
    return out;
  }

  private levelOf(r: number): number {
    let k = 0;
    while (k < this.levelCount - 1 && r > this.bandRadius[k]) k++;
    return k;
  }

  private cellAt(k: number, x: number, y: number): number {
    const n = this.levelCells[k];
    return this.levelOffset[k] + Math.min(n - 1, Math.floor(y * n)) * n + Math.min(n - 1, Math.floor(x * n));
  }

  /** Finest grid for level k: cells at least a band diameter wide, a power of two ≤ MAX_CELLS. */
  private widestCells(k: number): number {
    let n = 1;
    while (n < MAX_CELLS && 1 / (2 * n) >= 2 * this.bandRadius[k]) n *= 2;
    return n;
  }

  /** Offsets of the levels in the cell space; (re)allocate the heads when the total changes. */
  private layOutCells(): void {
    let total = 0;
    for (let k = 0; k < this.levelCount; k++) {
      this.levelOffset[k] = total;
      total += this.levelCells[k] * this.levelCells[k];
    }
    if (total !== this.totalCells) {
      this.totalCells = total;
      this.cellHead = new Int32Array(total);
      this.cellStart = new Int32Array(total + 1);
    }
    this.cellHead.fill(-1);
  }

  /** Resize each level's grid to its population, then counting-sort the slots by cell. */
  private rebuild(): void {
    for (let k = 0; k < this.levelCount; k++) {
      let n = 1;
      while (n < this.widestCells(k) && n * n * DROPS_PER_CELL * 2 <= this.levelPopulation[k]) n *= 2;
      this.levelCells[k] = n;
      this.levelMaxRadius[k] = 0;
    }
    this.layOutCells();
    const start = this.cellStart;
    const from = this.slotData;
    const cellOf = this.cellOf;
    const newCell = this.sortedCell; // scratch: the new cell of each old slot, −1 for free ones
    start.fill(0);
    for (let slot = 0; slot < this.usedSlots; slot++) {
      if (cellOf[slot] < 0) {
        newCell[slot] = -1;
        continue;
      }
      const r = from[slot * STRIDE + R];
      const k = this.levelOf(r);
      if (r > this.levelMaxRadius[k]) this.levelMaxRadius[k] = r;
      const cell = this.cellAt(k, from[slot * STRIDE + X], from[slot * STRIDE + Y]);
      newCell[slot] = cell;
      start[cell + 1]++;
    }
    for (let c = 0; c < this.totalCells; c++) start[c + 1] += start[c];
    const to = this.sortedData;
    for (let slot = 0; slot < this.usedSlots; slot++) {
      const cell = newCell[slot];
      if (cell < 0) continue;
      const i = start[cell]++;
      for (let f = 0; f < STRIDE; f++) to[i * STRIDE + f] = from[slot * STRIDE + f];
    }
    // start[c] now holds the end of cell c; link each cell's run in memory order
    let begin = 0;
    for (let c = 0; c < this.totalCells; c++) {
      const end = start[c];
      this.cellHead[c] = end > begin ? begin : -1;
      for (let i = begin; i < end; i++) {
        cellOf[i] = c;
        this.prevInCell[i] = i > begin ? i - 1 : -1;
        to[i * STRIDE + NEXT] = i + 1 < end ? i + 1 : -1;
      }
      begin = end;
    }
    this.sortedData = from;
    this.slotData = to;
    this.usedSlots = this.liveCount;
    this.freeCount = 0;
    this.insertsSinceRebuild = 0;
  }

  /** Double the slot capacity (rare: the free stack recycles absorbed drops' slots). */
  private grow(): void {
    const bigger = this.capacity * 2;
    const enlargeData = (from: Float64Array): Float64Array => {
      const to = new Float64Array(bigger * STRIDE);
      to.set(from);
      return to;
    };
    const enlarge = (from: Int32Array): Int32Array => {
      const to = new Int32Array(bigger);
      to.set(from);
      return to;
    };
    this.slotData = enlargeData(this.slotData);
    this.sortedData = new Float64Array(bigger * STRIDE);
    this.prevInCell = enlarge(this.prevInCell);
    this.cellOf = enlarge(this.cellOf);
    this.sortedCell = new Int32Array(bigger);
    this.freeSlots = enlarge(this.freeSlots);
    this.capacity = bigger;
  }
}

/** Count, coverage and sizes of a generated distribution (SI where dimensional). */
export function mistStatistics(drops: MistDrops): MistStatistics {
  const shape = capShape(drops.params.contactAngle);
  const tile = drops.params.tileSize;
  let sumR = 0;
  let sumR2 = 0;
  let sumR3 = 0;
  let maxR = 0;
  for (let i = 0; i < drops.count; i++) {
    const r = drops.radius[i];
    sumR += r;
    sumR2 += r * r;
    sumR3 += r * r * r;
    if (r > maxR) maxR = r;
  }
  return {
    rained: drops.rained,
    count: drops.count,
    survivingFraction: drops.count / drops.rained,
    coverage: Math.PI * sumR2,
    meanRadius: drops.count > 0 ? (sumR / drops.count) * tile : 0,
    maxRadius: maxR * tile,
    waterDepth: shape.volumeFactor * sumR3 * tile,
  };
}

function validate(p: MistParams): void {
  const fail = (what: string): never => {
    throw new RangeError(`mist: ${what}`);
  };
  if (!Number.isInteger(p.drops) || p.drops < 0) fail(`drops must be a non-negative integer, got ${p.drops}`);
  if (!Number.isInteger(p.seed) || p.seed < 0) fail(`seed must be a non-negative integer, got ${p.seed}`);
  if (!(p.tileSize > 0)) fail(`tileSize must be > 0 m, got ${p.tileSize}`);
  if (!(p.minDiameter > 0 && p.minDiameter < p.maxDiameter)) fail('need 0 < minDiameter < maxDiameter');
  if (!(p.medianDiameter > 0)) fail('medianDiameter must be > 0');
  if (!(p.diameterSpread >= 0)) fail('diameterSpread must be ≥ 0');
  // the rejection sampler must accept a reasonable fraction of draws
  const z0 = (Math.log(p.minDiameter / p.medianDiameter)) / Math.max(p.diameterSpread, 1e-300);
  const z1 = (Math.log(p.maxDiameter / p.medianDiameter)) / Math.max(p.diameterSpread, 1e-300);
  if (z0 > 3 || z1 < -3) fail('the diameter range lies far in a tail of the log-normal (rejection would stall)');
}
