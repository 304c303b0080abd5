import { DataTexture, FloatType, NearestFilter, RedFormat } from 'three';
import type { WiperView } from './types';

/** Angle bins round the wiper's pivot: the time the blade last passed each. */
const BINS = 720;

/**
 * The film the wiper blade leaves (issue 24, item 6). A rubber edge wipes the water off the glass
 * but not all of it: a film of a few micrometres that evaporates within about a second, and
 * thicker streaks where the edge chatters or is worn, drying in two or three. It is drawn from the
 * time since the blade last passed each point. That time is kept per angle round the pivot
 * (BINS bins, a float texture), because the blade sweeps whole sectors. How the film looks and
 * dries is composite.frag's BLADE_FILM (its time constants are FILM_DRYING and STREAK_DRYING
 * there).
 */
export class BladeFilm {
  readonly texture: DataTexture;
  private readonly data = new Float32Array(BINS);
  /** Whether the blade has passed at all (until it has, there is no film to draw). */
  active = false;

  constructor() {
    // never passed: long ago
    this.data.fill(-1e6);
    this.texture = new DataTexture(this.data, BINS, 1, RedFormat, FloatType);
    this.texture.minFilter = this.texture.magFilter = NearestFilter;
    this.texture.generateMipmaps = false;
    this.texture.name = 'bladeFilm';
    this.texture.needsUpdate = true;
  }

  /**
   * Records the sector the blade swept since the wiper's last consumeSweep() (call before the
   * trail map consumes it) as passed at `time` (the renderer's clock, s), widened by the blade's
   * half-width at mid-radius.
   */
  update(time: number, wiper: WiperView, bladeHalfWidth: number): void {
    const from = wiper.sweptFrom;
    const to = wiper.sweptTo;
    if (!(to >= from)) return;
    const widen = bladeHalfWidth / Math.max(0.5 * (wiper.innerRadius + wiper.outerRadius), 1e-3);
    const first = Math.floor(BladeFilm.bin(from - widen));
    const last = Math.ceil(BladeFilm.bin(to + widen));
    for (let k = first; k <= last; k++) this.data[((k % BINS) + BINS) % BINS] = time;
    this.active = true;
    this.texture.needsUpdate = true;
  }

  /** The bin (fractional) of an angle, rad from +u towards +v: [−π, π) over 0…BINS. */
  static bin(angle: number): number {
    return ((angle / (2 * Math.PI) + 0.5) * BINS);
  }

  dispose(): void {
    this.texture.dispose();
  }
}
