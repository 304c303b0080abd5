/**
 * Uniform grid over the glass's (u, v) rectangle for neighbour queries, built each step by counting
 * sort into preallocated Int32Arrays (count → prefix sum → fill), after Ten Minute Physics
 * "11-hashing". cellStart has one guard entry past the last cell.
 */
/** Slots of DropGrid.scalars. */
export const GRID_CELL = 0;
export const GRID_U0 = 1;
export const GRID_V0 = 2;
export const GRID_WIDTH = 3;
export const GRID_HEIGHT = 4;
export const GRID_MIN_CELL = 5;

export class DropGrid {
  /** Upper bound on the number of cells; the cell size grows to stay under it. */
  readonly maxCells: number;
  cols = 1;
  rows = 1;
  /**
   * The grid's floats: [cellSize, originU, originV, width, height, minCellSize] (m). A Float64Array
   * because V8 can box (allocate) a float stored into an object field, never one stored here; the
   * simulation reads and writes the slots (GRID_*) directly on its per-step path.
   */
  readonly scalars = new Float64Array([1, 0, 0, 1, 1, 1e-3]);
  /** Cell edge, m. */
  get cellSize(): number {
    return this.scalars[GRID_CELL];
  }
  /** Lower-left corner of the gridded rectangle, m. */
  get originU(): number {
    return this.scalars[GRID_U0];
  }
  get originV(): number {
    return this.scalars[GRID_V0];
  }
  /** cellStart[c] … cellStart[c+1]−1 index into `sorted` for cell c. */
  readonly cellStart: Int32Array;
  /** Drop indices sorted by cell. */
  readonly sorted: Int32Array;
  /** Cell of each drop. */
  readonly cellOf: Int32Array;

  constructor(capacity: number, maxCells = 1 << 18) {
    this.maxCells = maxCells;
    this.cellStart = new Int32Array(maxCells + 1);
    this.sorted = new Int32Array(capacity);
    this.cellOf = new Int32Array(capacity);
    // Run every loop once on two points, so the optimising compiler has type feedback for all of
    // them: a simulation that starts empty would otherwise get code that deoptimises (and runs
    // boxed, allocating) the first time drops appear.
    if (capacity >= 2) {
      const u = new Float64Array([0.1, 0.9]);
      this.build(u, u, 2, 0, 0, 1, 1, 0.5);
    }
  }

  /**
   * Sorts the first `count` points into cells of at least `minCellSize` over the rectangle
   * [u0, u0 + width] × [v0, v0 + height].
   */
  build(posU: Float64Array, posV: Float64Array, count: number, u0: number, v0: number, width: number, height: number, minCellSize: number): void {
    const f = this.scalars;
    f[GRID_WIDTH] = width;
    f[GRID_HEIGHT] = height;
    f[GRID_MIN_CELL] = minCellSize;
    f[GRID_U0] = u0;
    f[GRID_V0] = v0;
    this.rebuild(posU, posV, count);
  }

  /**
   * build() with the rectangle and cell size already in the fields: the per-step path, which
   * passes no float arguments (they would be boxed on every call).
   */
  rebuild(posU: Float64Array, posV: Float64Array, count: number): void {
    const f = this.scalars;
    const width = f[GRID_WIDTH];
    const height = f[GRID_HEIGHT];
    // no more cells than about two per drop: clearing and prefix-summing empty cells is wasted work.
    // (The cell size grows in its slot, not in a local: a float that a loop updates can be boxed
    // on every turn by a compiler that does not unbox loop variables.)
    f[GRID_CELL] = 1e-4;
    if (f[GRID_MIN_CELL] > 1e-4) f[GRID_CELL] = f[GRID_MIN_CELL];
    const cap = Math.min(this.maxCells, Math.max(256, 2 * count));
    while (Math.ceil(width / f[GRID_CELL]) * Math.ceil(height / f[GRID_CELL]) > cap) f[GRID_CELL] *= 1.25;
    this.cols = Math.max(1, Math.ceil(width / f[GRID_CELL]));
    this.rows = Math.max(1, Math.ceil(height / f[GRID_CELL]));
    const cells = this.cols * this.rows;
    this.cellStart.fill(0, 0, cells + 1);
    this.countCells(posU, posV, count);
    this.prefixSums(cells);
    this.scatter(count);
  }

  /** Pass 1: the cell of every drop and the number of drops in every cell. */
  private countCells(posU: Float64Array, posV: Float64Array, count: number): void {
    const f = this.scalars;
    const u0 = f[GRID_U0];
    const v0 = f[GRID_V0];
    const inv = 1 / f[GRID_CELL];
    const cols = this.cols;
    const rows = this.rows;
    const start = this.cellStart;
    const cellOf = this.cellOf;
    for (let i = 0; i < count; i++) {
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
