import type { DropPool } from '../sim/pool';
import type { GlassShape } from '../sim/glass';

/** The blade as the renderer reads it (src/sim/wiper.ts `Wiper` satisfies this). Angles in rad from +u towards +v. */
export interface WiperView {
  readonly pivotU: number;
  readonly pivotV: number;
  readonly innerRadius: number;
  readonly outerRadius: number;
  readonly angle: number;
  /** Smallest / largest angle swept since the last consumeSweep(); NaN when none. */
  readonly sweptFrom: number;
  readonly sweptTo: number;
  consumeSweep(): void;
}

/** Micro-droplet rates of the current rain (src/sim `MistRate`). */
export interface MistView {
  /** Fraction of glass area newly covered by micro-droplets per second, 1/s. */
  readonly coverageRate: number;
}

/**
 * What the renderer reads from the simulation, never writes (src/sim `Simulation` satisfies it).
 * Tests build it by hand from a `DropPool` and plain objects.
 */
export interface WindshieldSim {
  readonly pool: DropPool;
  readonly glass: GlassShape;
  readonly wiper: WiperView;
  readonly mist: MistView;
  /** Car speed, km/h (drives a procedural background). */
  readonly params: { readonly carSpeed: number };
}
