/**
 * Coalescence (§3.7): drops whose contact circles overlap — or that a fast drop swept over during
 * the step — merge. Laplace pressure 2γ/R is higher in the smaller drop, so it empties into the
 * larger: volume conserved exactly, momentum conserved, centre at the centre of mass.
 *
 * The drop centres are sorted into a counting-sort grid whose cells are two small-drop diameters
 * wide (state/grid.ts). Settled drops have neither moved nor grown, so two of them cannot have come
 * into contact: only active drops search. An active drop searches for small neighbours (radius ≤
 * smallRadius) around the segment it covered this step; a large drop, settled or not, searches for
 * every neighbour whose segment may reach it. Every touching pair is thus found in O(active ·
 * cells). A small neighbour is no wider than the grid's smallReach, raised as merges grow small
 * drops, so the searches reach that far, not the whole smallRadius.
 * Hot path: docs/hot-path.md (H1, H4, H6).
 */
import type { WaterBudget } from '../budget';
import { RADIUS_SUM, type StepFrame } from '../state/frame';
import { DropGrid } from '../state/grid';
import { GUST_WATCH, MOVING, PINNED_UNSEARCHED, SETTLED, type DropPool } from '../state/pool';
import type { DropShape } from '../state/shape';
import type { Wiper } from './wiper';

export class MergeStage {
  readonly grid: DropGrid;
  /** Drops a merge made active after the start of the search, beyond the one searching: searched later in the same pass. */
  private readonly lateSearchers: Int32Array;
  /** The reach of the small drops, raised as merges grow them, m. */
  private readonly reachSlot = new Float64Array(1);
  private warnedPairs = false;

  constructor(
    private readonly pool: DropPool,
    private readonly frame: StepFrame,
    private readonly shape: DropShape,
    private readonly wiper: Wiper,
    private readonly budget: WaterBudget,
    private readonly maxPairTests: number,
    private readonly warn: (message: string) => void,
  ) {
    this.grid = new DropGrid(pool.capacity);
    this.lateSearchers = new Int32Array(pool.capacity);
  }

  /** The glass's rectangle for the grid. */
  configure(u0: number, v0: number, width: number, height: number): void {
    this.grid.setBounds(u0, v0, width, height);
  }

  /** Sorts the drop centres into the grid, then merges every touching pair. */
  run(): void {
    const pool = this.pool;
    if (pool.count <= 1) return;
    const grid = this.grid;
    grid.radiusSum[0] = this.frame.sums[RADIUS_SUM];
    grid.rebuild(pool.posU, pool.posV, pool.radius, pool.settled, pool.count);
    this.coalesceTouching();
  }

  private coalesceTouching(): void {
    const pool = this.pool;
    const frame = this.frame;
    const n = pool.count;
    const { posU, posV, velU, velV, radius, settled } = pool;
    const dead = frame.dead;
    const grid = this.grid;
    const { cellStart, sorted, cellOf, cols, rows } = grid;
    const lastCol = cols - 1;
    const lastRow = rows - 1;
    const maxPairs = this.maxPairTests;
    const dt = frame.dt;
    const small = grid.smallRadius;
    // the longest distance a drop covered this step: integrated ones, and those the blade carried
    const maxSweep = Math.max(frame.maxSweep, this.wiper.carrySweep);
    const invCell = grid.invCellSize;
    const originU = grid.originU;
    const originV = grid.originV;
    // the running reach in a slot: as a local, TurboFan kept it tagged and boxed each raise (H4)
    const reachSlot = this.reachSlot;
    reachSlot[0] = grid.smallReach;
    // No drop's segment is longer than `bound` (a merge averages velocities, so it stays one): two
    // drops whose centres are touch + that apart or more cannot meet(), which is then skipped.
    // While the blade pushes nothing, the integration's longest sweep is it: every other drop is pinned.
    let bound = frame.maxSweep;
    if (!frame.sweepFromIntegration || this.wiper.pushing) {
      let fastest2 = 0;
      for (let k = 0; k < n; k++) {
        const s2 = velU[k] * velU[k] + velV[k] * velV[k];
        if (s2 > fastest2) fastest2 = s2;
      }
      bound = Math.sqrt(fastest2) * dt;
    }
    let pairs = 0;
    // The drops that search are the active ones and the large ones: the grid lists them as it
    // sorts, and a merge that makes a drop further on active adds it (late). When they are most of
    // the drops every drop is looked at instead (the lists cost more than they save then). The
    // order is the same.
    const searchers = grid.searchers;
    const searcherCount = grid.searcherCount;
    const listed = 4 * searcherCount < n;
    const late = this.lateSearchers;
    let lateCount = 0;
    let nextSearcher = 0;
    let nextLate = 0;
    let i = -1;
    for (;;) {
      if (listed) {
        // the lower of the two sorted lists' next indices
        if (nextSearcher < searcherCount && (nextLate >= lateCount || searchers[nextSearcher] <= late[nextLate])) {
          i = searchers[nextSearcher++];
          if (nextLate < lateCount && late[nextLate] === i) nextLate++;
        } else if (nextLate < lateCount) i = late[nextLate++];
        else break;
      } else if (++i >= n) break;
      if (pairs >= maxPairs) {
        // the drops not searched stay active, so that they search next step instead of settling
        for (let k = i; k < n; k++) if (settled[k] === PINNED_UNSEARCHED) settled[k] = MOVING;
        this.pairBudgetReached(pairs);
        break;
      }
      // most drops are settled and small: decided from two arrays before a third is read
      const st = settled[i];
      const active = st !== SETTLED && st !== GUST_WATCH;
      const r = radius[i];
      if ((!active && r <= small) || dead[i]) continue;
      const sweep = Math.sqrt(velU[i] * velU[i] + velV[i] * velV[i]) * dt;
      // small neighbours i can meet are within r + smallReach of its segment (one that meets i
      // along its own, faster path finds i in its own search); a large drop also waits for any
      // active drop whose segment ends up to maxSweep away
      const smallReach = reachSlot[0];
      const reach = r > small ? 2 * r + sweep + maxSweep + smallReach : r + smallReach;
      // every drop with a centre within `reach` of i's segment: the cells of the segment's bounding box grown by it
      const u1 = posU[i];
      const v1 = posV[i];
      const u0 = u1 - velU[i] * dt;
      const v0 = v1 - velV[i] * dt;
      // (countCells()'s arithmetic; truncation is floor where it matters: below 0 is clamped to 0)
      let cx0 = ((Math.min(u0, u1) - reach - originU) * invCell) | 0;
      let cx1 = ((Math.max(u0, u1) + reach - originU) * invCell) | 0;
      let cy0 = ((Math.min(v0, v1) - reach - originV) * invCell) | 0;
      let cy1 = ((Math.max(v0, v1) + reach - originV) * invCell) | 0;
      if (cx0 < 0) cx0 = 0;
      if (cy0 < 0) cy0 = 0;
      if (cx1 > lastCol) cx1 = lastCol;
      if (cy1 > lastRow) cy1 = lastRow;
      // a row's cells cx0 … cx1 are one run of `sorted` (the grid is sorted by cell): scan it in one loop
      let ui = posU[i];
      let vi = posV[i];
      let ri = radius[i];
      search: for (let cy = cy0; cy <= cy1; cy++) {
        const first = cy * cols + cx0;
        const last = cy * cols + cx1;
        const start = cellStart[first];
        const end = cellStart[last + 1];
        for (let s = start; s < end; s++) {
          const j = sorted[s];
          if (j === i || dead[j]) continue;
          // the margin covers the rounding of this test against meet()'s
          const du = posU[j] - ui;
          const dv = posV[j] - vi;
          const far = (ri + radius[j] + bound) * (1 + 1e-9);
          if (du * du + dv * dv >= far * far) continue;
          if (this.meet(i, j)) {
            const kept = this.coalesce(i, j);
            const grown = radius[kept];
            if (grown > frame.largestRadius) frame.largestRadius = grown;
            if (grown <= small && grown > reachSlot[0]) reachSlot[0] = grown;
            // j is active now: if no list holds it yet, it searches when its index comes
            if (listed && kept > i && !contains(searchers, nextSearcher, searcherCount, kept) && !contains(late, nextLate, lateCount, kept)) {
              let k = lateCount++;
              for (; k > nextLate && late[k - 1] > kept; k--) late[k] = late[k - 1];
              late[k] = kept;
            }
            if (kept !== i) {
              // i emptied into j: the cells visited are those up to j's
              const c = cellOf[j];
              pairs += c - first + 1 + cellStart[c + 1] - start;
              break search;
            }
            ui = posU[i]; // i grew and moved to the centre of mass
            vi = posV[i];
            ri = radius[i];
          }
        }
        pairs += last - first + 1 + end - start; // the cells visited and the drops in them
      }
    }
    frame.pairTests += pairs;
  }

  /**
   * Merges drops a and b into the larger (the smaller, of higher Laplace pressure, empties into
   * it): volume and momentum conserved, the centre at the centre of mass. Returns the one kept.
   */
  private coalesce(a: number, b: number): number {
    const pool = this.pool;
    const { posU, posV, velU, velV, volume, mass, pinned, wiped, settled, radius, peanut, peanutAxis } = pool;
    const kept = volume[a] >= volume[b] ? a : b;
    const gone = kept === a ? b : a;
    const mb = mass[kept];
    const ms = mass[gone];
    const mt = mb + ms;
    // the two footprints end to end, before the centre moves: the oval a pinned result keeps
    const du = posU[gone] - posU[kept];
    const dv = posV[gone] - posV[kept];
    const span = Math.sqrt(du * du + dv * dv) + radius[kept] + radius[gone];
    posU[kept] = (mb * posU[kept] + ms * posU[gone]) / mt;
    posV[kept] = (mb * posV[kept] + ms * posV[gone]) / mt;
    velU[kept] = (mb * velU[kept] + ms * velU[gone]) / mt;
    velV[kept] = (mb * velV[kept] + ms * velV[gone]) / mt;
    volume[kept] += volume[gone];
    pinned[kept] = pinned[kept] & pinned[gone];
    wiped[kept] = wiped[kept] | wiped[gone];
    settled[kept] = MOVING;
    this.budget.mergedCount++;
    this.budget.mergedVolume += volume[gone];
    volume[gone] = 0;
    this.frame.dead[gone] = 1;
    this.shape.refresh(pool, kept);
    // pinned, the larger oval stays (a small drop joining a long one leaves it as it was)
    // peanutHarmonic(span, radius[kept]) written out (a float passed to a call can box; the
    // peanut test holds the two to each other)
    const footprint = radius[kept];
    const half = span / 2;
    const aspect = footprint > 0 ? Math.max((half * half) / (footprint * footprint), 1) : 1;
    const oval = pinned[kept] === 1 ? Math.min((aspect - 1) / (aspect + 1), PEANUT_MAX) : 0;
    if (pinned[kept] === 0) peanut[kept] = 0;
    else if (oval > peanut[kept]) {
      peanut[kept] = oval;
      peanutAxis[kept] = Math.atan2(dv, du);
    }
    return kept;
  }

  private pairBudgetReached(pairs: number): void {
    if (this.warnedPairs) return;
    this.warnedPairs = true;
    this.warn(`merge: ${pairs} neighbour tests in one step reached the work budget of ${this.maxPairTests}; the rest of the step's merging waits for the next step (reported once)`);
  }

  private meet(a: number, b: number): boolean {
    const dt = this.frame.dt;
    const { posU, posV, velU, velV, radius } = this.pool;
    const sa = velU[a] * velU[a] + velV[a] * velV[a];
    const sb = velU[b] * velU[b] + velV[b] * velV[b];
    const m = sa >= sb ? a : b; // the one whose path we follow
    const o = m === a ? b : a;
    const su = velU[m] * dt;
    const sv = velV[m] * dt;
    const u0 = posU[m] - su;
    const v0 = posV[m] - sv;
    const len2 = su * su + sv * sv;
    let t = len2 > 0 ? ((posU[o] - u0) * su + (posV[o] - v0) * sv) / len2 : 1;
    if (t < 0) t = 0;
    else if (t > 1) t = 1;
    const du = posU[o] - (u0 + t * su);
    const dv = posV[o] - (v0 + t * sv);
    const touch = radius[a] + radius[b];
    if (du * du + dv * dv >= touch * touch) return false;
    posU[m] = u0 + t * su;
    posV[m] = v0 + t * sv;
    return true;
  }

}

/** The largest outline harmonic a peanut is drawn with (an oval about 2 : 1). */
export const PEANUT_MAX = 0.35;

/**
 * The outline harmonic a₂ of the oval a merged drop keeps while pinned: the neck between the two
 * footprints fills in at once (in the capillary time √(ρR³/γ), milliseconds), leaving an ellipse
 * as long as the two footprints end to end (`span`, m) and of the merged footprint's area (radius
 * `footprint`): aspect A = (span/2)² / footprint², and r(θ) = 1 + a₂ cos 2θ with
 * a₂ = (A − 1)/(A + 1), at most PEANUT_MAX. The contact line holds it until the drop moves.
 */
export function peanutHarmonic(span: number, footprint: number): number {
  if (!(footprint > 0) || !(span > 0)) return 0;
  const half = span / 2;
  const aspect = Math.max((half * half) / (footprint * footprint), 1);
  return Math.min((aspect - 1) / (aspect + 1), PEANUT_MAX);
}

/** Whether the sorted list[from … to−1] holds x (binary search). */
function contains(list: Int32Array, from: number, to: number, x: number): boolean {
  let lo = from;
  let hi = to;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (list[mid] < x) lo = mid + 1;
    else hi = mid;
  }
  return lo < to && list[lo] === x;
}

