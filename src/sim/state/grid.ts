import { GUST_WATCH, perDrop, SETTLED } from './pool';

/**
 * Uniform grid over the glass's (u, v) rectangle for neighbour queries, built each step by counting
 * sort into preallocated Int32Arrays (count → prefix sum → fill), after Ten Minute Physics
 * "11-hashing". cellStart has one guard entry past the last cell. Cells are two small-drop
 * diameters wide (a drop up to twice the mean radius is small) or wider, as the cell count allows.
 */
export class DropGrid {
  /** Upper bound on the number of cells; the cell size grows to stay under it. */
  readonly maxCells: number;
  cols = 1;
  rows = 1;
  /** Cell edge, m. */
  cellSize = 1;
  /**
   * 1 / cellSize, 1/m: a point's cell is ⌊(u − originU) · invCellSize⌋, here and in every search,
   * so that a search over the cells of [a, b] finds every point in [a, b] (the same monotone
   * arithmetic on both sides).
   */
  invCellSize = 1;
  /** Lower-left corner of the gridded rectangle, m. */
  originU = 0;
  originV = 0;
  /** Drops up to this radius count as small in the last build, m: twice the mean radius, at least 0.2 mm. */
  smallRadius = 2e-4;
  /**
   * The largest radius among the small drops of the last build, m (0 with none): a small drop's
   * neighbour search reaches this far beyond its own contact circle, not the whole smallRadius.
   */
  smallReach = 0;
  /** Size of the gridded rectangle, m. */
  private width = 1;
  private height = 1;
  /** cellStart[c] … cellStart[c+1]−1 index into `sorted` for cell c. */
  readonly cellStart: Int32Array;
  /** Drop indices sorted by cell. */
  readonly sorted: Int32Array;
  /** Cell of each drop. */
  readonly cellOf: Int32Array;
  /**
   * The drops of the last build that search for neighbours, in index order (searcherCount of
   * them): every drop larger than smallRadius, and every drop not at rest as last checked (its
   * state neither SETTLED nor GUST_WATCH, a pinned drop that has not moved).
   */
  readonly searchers: Int32Array;
  searcherCount = 0;

  constructor(capacity: number, maxCells = 1 << 18) {
    this.maxCells = maxCells;
    this.cellStart = new Int32Array(maxCells + 1);
    this.sorted = perDrop(Int32Array, capacity);
    this.cellOf = perDrop(Int32Array, capacity);
    this.searchers = perDrop(Int32Array, capacity);
    // Run every loop once on two points, so the optimising compiler has type feedback for all of
    // them: a simulation that starts empty would otherwise get code that deoptimises the first
    // time drops appear.
    if (capacity >= 2) {
      const u = new Float64Array([0.1, 0.9]);
      this.build(u, u, u, new Uint8Array([0, 1]), 2, 0, 0, 1, 1);
    }
  }

  /** The rectangle [u0, u0 + width] × [v0, v0 + height] that later builds sort points into. */
  setBounds(u0: number, v0: number, width: number, height: number): void {
    this.originU = u0;
    this.originV = v0;
    this.width = width;
    this.height = height;
  }

  /** Sets the rectangle and sorts the first `count` drops (centres, radii, settled flags) into cells. */
  build(posU: Float64Array, posV: Float64Array, radius: Float64Array, settled: Uint8Array, count: number, u0: number, v0: number, width: number, height: number): void {
    this.setBounds(u0, v0, width, height);
    this.rebuild(posU, posV, radius, settled, count);
  }

  /**
   * The sum of radius[0 … count−1] in index order, when the caller has it for the next rebuild
   * (the simulation's integration reads every radius anyway); NaN: rebuild() sums them itself.
   */
  readonly radiusSum = new Float64Array([NaN]);
  /** countCells()'s sum of radii when it sums them itself (a running sum in a slot: docs/hot-path.md H4). */
  private readonly running = new Float64Array(1);

  /**
   * Sorts the first `count` drops (centres, radii) into cells over the rectangle of setBounds().
   * Its own code does no floating-point arithmetic: it runs once a step, and V8 may leave such a
   * small function unoptimised, where every float would be a heap allocation; the passes below
   * have the loops that get them optimised.
   */
  rebuild(posU: Float64Array, posV: Float64Array, radius: Float64Array, settled: Uint8Array, count: number): void {
    this.countCells(posU, posV, radius, settled, count);
    this.prefixSums(this.cols * this.rows);
    this.scatter(count);
  }

  /**
   * Pass 1: the cell size from the drops' mean radius, then the cell of every drop, the number of
   * drops in every cell, the small drops' reach and the drops that search.
   */
  private countCells(posU: Float64Array, posV: Float64Array, radius: Float64Array, settled: Uint8Array, count: number): void {
    const width = this.width;
    const height = this.height;
    const running = this.running;
    running[0] = this.radiusSum[0];
    this.radiusSum[0] = NaN;
    if (running[0] !== running[0]) {
      running[0] = 0;
      for (let i = 0; i < count; i++) running[0] += radius[i];
    }
    this.smallRadius = Math.max(count > 0 ? (2 * running[0]) / count : 0, 2e-4);
    // no more cells than about two per drop: clearing and prefix-summing empty cells is wasted work
    const cap = Math.min(this.maxCells, Math.max(256, 2 * count));
    let cell = 4 * this.smallRadius;
    while (Math.ceil(width / cell) * Math.ceil(height / cell) > cap) cell *= 1.25;
    this.cellSize = cell;
    this.cols = Math.max(1, Math.ceil(width / cell));
    this.rows = Math.max(1, Math.ceil(height / cell));
    this.cellStart.fill(0, 0, this.cols * this.rows + 1);
    const u0 = this.originU;
    const v0 = this.originV;
    const inv = 1 / this.cellSize;
    this.invCellSize = inv;
    const cols = this.cols;
    const rows = this.rows;
    const start = this.cellStart;
    const cellOf = this.cellOf;
    const small = this.smallRadius;
    const searchers = this.searchers;
    let reach = 0;
    let searching = 0;
    for (let i = 0; i < count; i++) {
      const r = radius[i];
      const st = settled[i];
      if (r > small || (st !== SETTLED && st !== GUST_WATCH)) searchers[searching++] = i;
      if (r <= small && r > reach) reach = r;
      // the drop's cell: truncation is floor for the non-negative offsets, clamped below
      let cx = ((posU[i] - u0) * inv) | 0;
      let cy = ((posV[i] - v0) * inv) | 0;
      if (cx < 0) cx = 0;
      else if (cx >= cols) cx = cols - 1;
      if (cy < 0) cy = 0;
      else if (cy >= rows) cy = rows - 1;
      const c = cy * cols + cx;
      cellOf[i] = c;
      start[c] = start[c] + 1;
    }
    this.smallReach = reach;
    this.searcherCount = searching;
  }

  /** Pass 2: inclusive prefix sums, so that after pass 3 cellStart[c] is the first slot of c. */
  private prefixSums(cells: number): void {
    const start = this.cellStart;
    let sum = 0;
    for (let c = 0; c < cells; c++) {
      sum += start[c];
      start[c] = sum;
    }
    start[cells] = sum;
  }

  /** Pass 3: drop indices into their cells' slots, filling each cell from its end. */
  private scatter(count: number): void {
    const start = this.cellStart;
    const cellOf = this.cellOf;
    const sorted = this.sorted;
    for (let i = count - 1; i >= 0; i--) {
      const c = cellOf[i];
      const slot = start[c] - 1;
      start[c] = slot;
      sorted[slot] = i;
    }
  }
}
