/**
 * The micro-droplet generator's random stream: the simulation's seeded generator (sfc32 seeded
 * through splitmix32, src/sim/random.ts) with normal deviates added.
 */
import { Random } from '../sim/random';

export class MistRandom extends Random {
  /** Second Box–Muller deviate, NaN when none is cached. */
  private spareNormal = Number.NaN;

  /** Standard normal deviate (Box–Muller, both deviates used). */
  nextNormal(): number {
    const spare = this.spareNormal;
    if (spare === spare) {
      this.spareNormal = Number.NaN;
      return spare;
    }
    const u = 1 - this.next(); // (0, 1]: log stays finite
    const angle = 2 * Math.PI * this.next();
    const radius = Math.sqrt(-2 * Math.log(u));
    this.spareNormal = radius * Math.sin(angle);
    return radius * Math.cos(angle);
  }
}
