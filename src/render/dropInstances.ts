import { BufferAttribute, DynamicDrawUsage, InstancedBufferAttribute, InstancedBufferGeometry } from 'three';
import type { DropPool } from '../sim/pool';

/**
 * The live drops as per-instance attributes of one quad, allocated once at the pool's capacity and
 * shared by every pass that draws drops (normal map, trail clearing). A frame copies only the
 * `count` live drops and uploads only that range.
 *
 * Quad corners: position.xy in {−1, 1}² (z = 0).
 */
export class DropInstances {
  readonly geometry = new InstancedBufferGeometry();
  /** Per drop: (u m, v m, hemisphere radius m, stretch ≥ 1 along the velocity). */
  private readonly drop: InstancedBufferAttribute;
  /** Per drop: (velocity u m/s, velocity v m/s, speed m/s, 1 if pinned else 0). */
  private readonly motion: InstancedBufferAttribute;
  readonly capacity: number;
  /** Drops uploaded by the last update(). */
  count = 0;

  constructor(capacity: number) {
    this.capacity = capacity;
    this.geometry.setAttribute('position', new BufferAttribute(new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]), 3));
    this.geometry.setIndex([0, 1, 2, 0, 2, 3]);
    this.drop = new InstancedBufferAttribute(new Float32Array(capacity * 4), 4).setUsage(DynamicDrawUsage);
    this.motion = new InstancedBufferAttribute(new Float32Array(capacity * 4), 4).setUsage(DynamicDrawUsage);
    this.geometry.setAttribute('aDrop', this.drop);
    this.geometry.setAttribute('aMotion', this.motion);
    this.geometry.instanceCount = 0;
  }

  /** Copies the live drops of `pool` (at most `capacity`) into the instance attributes. */
  update(pool: DropPool): void {
    const n = Math.min(pool.count, this.capacity);
    const d = this.drop.array as Float32Array;
    const m = this.motion.array as Float32Array;
    const { posU, posV, radius, stretch, velU, velV, speed, pinned } = pool;
    for (let i = 0, k = 0; i < n; i++, k += 4) {
      d[k] = posU[i];
      d[k + 1] = posV[i];
      d[k + 2] = radius[i];
      d[k + 3] = stretch[i];
      m[k] = velU[i];
      m[k + 1] = velV[i];
      m[k + 2] = speed[i];
      m[k + 3] = pinned[i];
    }
    this.count = n;
    this.geometry.instanceCount = n;
    if (n > 0) {
      this.drop.clearUpdateRanges();
      this.drop.addUpdateRange(0, n * 4);
      this.drop.needsUpdate = true;
      this.motion.clearUpdateRanges();
      this.motion.addUpdateRange(0, n * 4);
      this.motion.needsUpdate = true;
    }
  }

  dispose(): void {
    this.geometry.dispose();
  }
}
