import type { ImpactLog } from '../sim/formulas/splash';
import type { Texture, WebGLRenderer } from 'three';
import type { DropPool } from '../sim/state/pool';
import type { GlassShape } from '../sim/formulas/glass';

/** The blade as the renderer reads it (src/sim/stages/wiper.ts `Wiper` satisfies this). Angles in rad from +u towards +v. */
export interface WiperView {
  readonly pivotU: number;
  readonly pivotV: number;
  readonly innerRadius: number;
  readonly outerRadius: number;
  readonly angle: number;
  /** rad/s (+ towards +v); absent: the blade is drawn sharp (its motion blur is this × the exposure). */
  readonly angularVelocity?: number;
  /** Smallest / largest angle swept since the last consumeSweep(); NaN when none. */
  readonly sweptFrom: number;
  readonly sweptTo: number;
  consumeSweep(): void;
}

/** Micro-droplet rates of the current rain (src/sim `MistRate`). */
export interface MistView {
  /** Fraction of glass area newly covered by micro-droplets per second, 1/s. */
  readonly coverageRate: number;
  /** Of the water, the traffic's spray, m/s (no log lists its droplets); absent: none. */
  readonly sprayVolumeRate?: number;
  /** Rain impacts too small to be drops (mist-sized), per m² per s; absent: none drawn one by one. */
  readonly impactRate?: number;
  /** Once the rain stops, the fraction of the micro-droplets that evaporate per second, 1/s; absent: none. */
  readonly evaporationRate?: number;
}

/** The wet film moving drops leave on hydrophilic glass (src/sim `WetnessField` satisfies it). */
export interface WetnessView {
  /** False while the simulation keeps no wet trails (nothing to draw). */
  readonly enabled: boolean;
  /** Columns (across, from u = −W/2) and rows (up, from v = 0) of square cells. */
  readonly cols: number;
  readonly rows: number;
  /** Cell size, m. */
  readonly cell: number;
  /** Wetness of cell (i, j) now, 0 (dry) … 1 (just wetted). */
  cellWetness(i: number, j: number): number;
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
  /** The wet film on hydrophilic glass; absent: none drawn. */
  readonly wetness?: WetnessView;
  /**
   * The rain's impacts and splashes (src/sim `ImpactLog`s) and its mist diameter: with them the
   * mist refills where the rain lands (ImpactSplats); absent: evenly at `mist.coverageRate`.
   */
  readonly impacts?: ImpactLog;
  readonly splashes?: ImpactLog;
  readonly params?: { readonly mistDiameter: number };
}

/**
 * Anything that yields a background texture each frame: a video, an image, a canvas, a webcam,
 * or a three.js scene rendered into a target. The renderer only samples `texture`; whoever owns
 * the source calls update() once per frame (the player, or your own loop), so one source can
 * serve several renderers. The source owns its texture (and any render target) and frees them
 * in dispose().
 */
export interface BackgroundSource {
  /** The texture to sample this frame (sRGB colour, or linear when `hdr`). */
  readonly texture: Texture;
  /** Width / height of the picture, for aspect-correct mapping (1 until known). */
  readonly aspect: number;
  /** True once the texture holds a picture. */
  readonly ready: boolean;
  /**
   * True when the texture holds linear values above 1 (a half-float scene with lights in it, the
   * night road): the renderer's HDR path (the look's toneMapping and bloom) shows them as such.
   * Absent: false.
   */
  readonly hdr?: boolean;
  /**
   * Advances the source by dt seconds (a procedural scene moves at `speed`, m/s) and refreshes the
   * texture. Must not allocate.
   */
  update(renderer: WebGLRenderer, dt: number, speed: number): void;
  dispose(): void;
}
