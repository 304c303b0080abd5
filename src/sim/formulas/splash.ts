/**
 * Impacts splash. A raindrop that hits the glass fast enough does not just become one drop: its
 * lamella lifts off and breaks into a crown of small secondary droplets around the impact point.
 *
 * Threshold: Mundo, Sommerfeld & Tropea (Int. J. Multiphase Flow 21, 151, 1995),
 *     K = We^½ Re^¼ = Oh Re^1.25,   We = ρ_w D v_n² / γ,   Re = ρ_w D v_n / μ_w,
 * splashing above K_c = 57.7 (their dry-wall value; v_n the normal impact speed, which is what
 * they varied with the impact angle). Smooth glass splashes later than the rough walls of that
 * study (Range & Feuillebois 1998), so K_c is a parameter.
 *
 * Split: above the threshold a fraction r_m of the drop's volume leaves as secondary droplets,
 * r_m = 0.2 + 0.6 ξ, ξ uniform in [0, 1) from the seeded stream (Bai, Rusche & Gosman, Atomization
 * and Sprays 12, 2002, dry wall: mean 0.5). Mundo et al. measured secondary droplets of about
 * 0.1–0.3 D, far below the mist diameter, so that volume joins the micro-droplet layer; the rest
 * stays as the particle. Below the threshold the drop deposits whole.
 *
 * Where: each splash's mist is logged (position, volume, spread radius, time) in a ring buffer the
 * renderer reads to refill the micro-droplet layer at the impacts instead of uniformly. The spread
 * radius is 4 D, an approximation for the crown's landing ring (secondary droplets leave at
 * 5–20° above the surface; the air at speed carries them further, which is not modelled).
 */
import { SURFACE_TENSION, WATER_DENSITY, WATER_VISCOSITY } from '../constants';

/** Mundo et al.'s splashing threshold K_c. */
export const MUNDO_THRESHOLD = 57.7;
/** Bai et al. 2002, dry wall: splashed mass ratio r_m = SPLASH_MIN_FRACTION + SPLASH_FRACTION_SPAN ξ. */
export const SPLASH_MIN_FRACTION = 0.2;
export const SPLASH_FRACTION_SPAN = 0.6;
/** Spread radius of a splash's mist, in impact diameters (approximate). */
export const SPLASH_SPREAD = 4;

/** K = We^½ Re^¼ of a water drop of diameter D (m) hitting at normal speed v (m/s). */
export function splashNumber(diameter: number, speed: number): number {
  if (!(diameter > 0) || !(speed > 0)) return 0;
  const we = (WATER_DENSITY * diameter * speed * speed) / SURFACE_TENSION;
  const re = (WATER_DENSITY * diameter * speed) / WATER_VISCOSITY;
  return Math.sqrt(we) * Math.pow(re, 0.25);
}

/**
 * The normal speed (m/s) above which a drop of diameter D (m) splashes, K(D, v) = K_c solved for v:
 * K = c v^(5/4) with c = (ρ D)^¾ γ^−½ μ^−¼ ⇒ v_c = (K_c / c)^(4/5).
 */
export function splashSpeed(diameter: number, threshold = MUNDO_THRESHOLD): number {
  const c = Math.pow(WATER_DENSITY * diameter, 0.75) / (Math.sqrt(SURFACE_TENSION) * Math.pow(WATER_VISCOSITY, 0.25));
  return Math.pow(threshold / c, 0.8);
}

/** Mist fraction of an impact: 0 at or below the threshold, 0.2 + 0.6 ξ above (ξ ∈ [0, 1)). */
export function splashFraction(k: number, threshold: number, xi: number): number {
  return k > threshold ? SPLASH_MIN_FRACTION + SPLASH_FRACTION_SPAN * xi : 0;
}

/**
 * Recent events on the glass, newest last, as a ring of `capacity` entries: read entries
 * `written − min(written, capacity)` … `written − 1`, entry k at slot k % capacity. The simulation
 * keeps two: its splash deposits (`sim.splashes`) and every rain impact (`sim.impacts`). Renderers
 * and callers read them and never write them.
 */
export class ImpactLog {
  readonly capacity: number;
  /** Where, m (surface coordinates). */
  readonly u: Float32Array;
  readonly v: Float32Array;
  /** Water, m³: a splash's mist deposited, an impact's raindrop(s). */
  readonly volume: Float32Array;
  /** Radius, m: a splash deposit's spread, an impact's raindrop. */
  readonly radius: Float32Array;
  /** Simulated time of the impact, s. */
  readonly time: Float32Array;
  /** Entries written since the last clear (a small integer until 2³¹). */
  written = 0;

  constructor(capacity = 1024) {
    this.capacity = capacity;
    this.u = new Float32Array(capacity);
    this.v = new Float32Array(capacity);
    this.volume = new Float32Array(capacity);
    this.radius = new Float32Array(capacity);
    this.time = new Float32Array(capacity);
  }

  /** The slot of a new entry (the caller fills it; no float arguments, so no boxing). */
  claim(): number {
    const slot = this.written % this.capacity;
    this.written++;
    if (this.written > 0x7fffffff) this.written = this.capacity + (this.written % this.capacity);
    return slot;
  }

  clear(): void {
    this.written = 0;
  }
}
