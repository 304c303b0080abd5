/**
 * The clean-up: removes merged-away and departed drops (and any with a non-finite state), sets the
 * render fields (speed, stretch, outline) and recounts the water on the glass.
 * Hot path: docs/hot-path.md (H4, H6).
 */
import type { WaterBudget } from '../budget';
import { CUSP_FACTOR, SHAPE_CORNER, SHAPE_CUSP, SHAPE_ROUNDED } from '../formulas/pearling';
import type { GlassShape } from '../formulas/glass';
import type { SimParams } from '../params';
import { VOLUME_ON_GLASS, type StepFrame } from '../state/frame';
import { GUST_WATCH, PINNED_UNSEARCHED, SETTLED, type DropPool } from '../state/pool';

// the stage's constants (configure() fills them)
const STRETCH_PER_SPEED = 0; // s/m
const MAX_STRETCH = 1;
const OUTLINE = 2; // outlines are drawn (pearling on)
const CORNER_SPEED = 3; // U_c, m/s
const CUSP_SPEED = 4; // 2 U_c, m/s
const SIZE = 5;

export class CullStage {
  private readonly c = new Float64Array(SIZE);

  constructor(
    private readonly pool: DropPool,
    private readonly frame: StepFrame,
    private readonly glass: GlassShape,
    private readonly budget: WaterBudget,
    private readonly warn: (message: string) => void,
  ) {}

  /** `cornerSpeed`: U_c, m/s (PearlStage.cornerSpeed). */
  configure(p: SimParams, cornerSpeed: number): void {
    const c = this.c;
    c[STRETCH_PER_SPEED] = p.stretchPerSpeed;
    c[MAX_STRETCH] = p.maxStretch;
    c[OUTLINE] = p.pearling === 'on' ? 1 : 0;
    c[CORNER_SPEED] = cornerSpeed;
    c[CUSP_SPEED] = CUSP_FACTOR * cornerSpeed;
  }

  /** Drops leave by swap-remove, so the loop runs from the last drop down: the one moved in is already visited. */
  run(): void {
    const pool = this.pool;
    const g = this.glass;
    const b = this.budget;
    const halfW = 0.5 * g.width;
    const h = g.height;
    const c = this.c;
    const stretchPerSpeed = c[STRETCH_PER_SPEED];
    const maxStretch = c[MAX_STRETCH];
    const { posU, posV, velU, velV, volume, speed, stretch, id, wiped, settled, shape, pinned, peanut } = pool;
    const dead = this.frame.dead;
    // the outline of running drops (pearling.ts): a corner above U_c, a cusp above 2 U_c
    const outline = c[OUTLINE] === 1;
    const cornerSpeed = c[CORNER_SPEED];
    const cuspSpeed = c[CUSP_SPEED];
    const sums = this.frame.sums;
    sums[VOLUME_ON_GLASS] = 0;
    for (let i = pool.count - 1; i >= 0; i--) {
      if (dead[i] === 0) {
        if (settled[i] === SETTLED || settled[i] === GUST_WATCH) {
          // has not moved since it was last checked: on the glass, at rest, finite
          sums[VOLUME_ON_GLASS] += volume[i];
          continue;
        }
        const u = posU[i];
        const v = posV[i];
        const finite = Number.isFinite(u + v + velU[i] + velV[i] + volume[i]);
        if (finite && u >= -halfW && u <= halfW && v >= 0 && v <= h) {
          // searched once while pinned: nothing new can touch it; watched if a gust could depin it
          if (settled[i] === PINNED_UNSEARCHED) settled[i] = pool.watchCalm[i] >= 0 ? GUST_WATCH : SETTLED;
          const s = Math.sqrt(velU[i] * velU[i] + velV[i] * velV[i]);
          speed[i] = s;
          stretch[i] = Math.min(1 + stretchPerSpeed * s, maxStretch);
          if (outline) shape[i] = s >= cuspSpeed ? SHAPE_CUSP : s >= cornerSpeed ? SHAPE_CORNER : SHAPE_ROUNDED;
          // a merged drop released from its pin relaxes round (in milliseconds, within a step)
          if (pinned[i] === 0) peanut[i] = 0;
          sums[VOLUME_ON_GLASS] += volume[i];
          continue;
        }
        b.removedCount++;
        b.removedVolume += Number.isFinite(volume[i]) ? volume[i] : 0;
        if (wiped[i]) b.wipedOffCount++;
        if (!finite) this.warn(`drop ${id[i]} had a non-finite state and was removed`);
      }
      // the last live drop (already visited) moves into slot i
      dead[i] = dead[pool.count - 1];
      pool.swapRemove(i);
    }
    b.onGlassCount = pool.count;
    b.onGlassVolume = sums[VOLUME_ON_GLASS];
  }
}
