/**
 * Evaporation once the rain has stopped (docs/physics.md, Evaporation). While it rains the air at
 * the glass is saturated and nothing evaporates; with `rainRate` 0 and `humidity` below 1, every
 * drop loses water at the rate of a sessile drop whose contact angle stays put (Hu & Larson 2002):
 *   dm/dt = −π a D c_s (1 − H) (0.27 θ² + 1.30)
 * (a the contact radius, D the vapour's diffusivity, c_s the saturated vapour density, H the
 * relative humidity, θ the static angle, held at 90° above it), raised by the air over the glass as
 * a sphere's transfer is (Ranz & Marshall): × (1 + 0.3 Re^½ Sc^⅓), Re = ρ_a U 2a / μ_a with U the
 * air speed at the drop's height. Small drops go first (a drop's lifetime grows as a²); a drop
 * smaller than MIN_RADIUS is gone. Every EVERY seconds, not every step: the change is slow, and a
 * drop's shape is recomputed from its volume each time (it keeps its state: a pinned drop that
 * shrinks stays pinned). The water lost is removed from the glass (budget.removedVolume, and
 * evaporatedVolume of it).
 */
import type { MistRate, WaterBudget } from '../budget';
import { AIR_DENSITY, AIR_VISCOSITY, SATURATED_VAPOUR_DENSITY, VAPOUR_DIFFUSIVITY, WATER_DENSITY } from '../constants';
import type { SimParams } from '../params';
import type { StepFrame } from '../state/frame';
import type { DropPool } from '../state/pool';
import type { ContactAngles, DropShape } from '../state/shape';

/** Seconds between evaporation updates. */
export const EVAPORATION_EVERY = 0.1;
/** A drop whose contact radius falls below this has evaporated, m. */
export const EVAPORATED_RADIUS = 20e-6;
/** Contact radius of a typical micro-droplet of the mist layer, m (its lifetime sets MistRate.evaporationRate). */
export const MIST_DROPLET_RADIUS = 0.1e-3;
/** Schmidt number of water vapour in air, ν_a / D. */
const SCHMIDT = AIR_VISCOSITY / AIR_DENSITY / VAPOUR_DIFFUSIVITY;

/** Hu & Larson's f(θ) = 0.27 θ² + 1.30 (θ rad, held at its value at 90° above it). */
export function evaporationAngleFactor(theta: number): number {
  const t = Math.min(theta, Math.PI / 2);
  return 0.27 * t * t + 1.3;
}

// the stage's constants and clock (configure() fills them)
const ON = 0;
const RATE = 1; // π D c_s (1 − H) f(θ) / ρ_w: volume per second per metre of contact radius, m²/s
const CONTACT = 2; // contact radius over the pool's radius (footprint)
const AIR = 3; // free-stream air speed, m/s
const REYNOLDS = 4; // 2 ρ_a / μ_a: Re per (U a)
const CONVECTION = 5; // 0.3 Sc^⅓
const ELAPSED = 6; // s since the last update
const LOSS = 7; // scratch: this update's loss of one drop, m³
const SIZE = 8;

export class EvaporateStage {
  private readonly c = new Float64Array(SIZE);

  constructor(
    private readonly pool: DropPool,
    private readonly frame: StepFrame,
    private readonly budget: WaterBudget,
    private readonly shape: DropShape,
    private readonly mist: MistRate,
  ) {}

  configure(p: SimParams, angles: ContactAngles): void {
    const c = this.c;
    const theta = angles.staticAngle;
    c[ON] = p.rainRate === 0 && p.humidity < 1 ? 1 : 0;
    c[RATE] = (Math.PI * VAPOUR_DIFFUSIVITY * SATURATED_VAPOUR_DENSITY * (1 - p.humidity) * evaporationAngleFactor(theta)) / WATER_DENSITY;
    // the cap's contact radius is the sphere's sin θ where the footprint is the sphere's own radius
    c[CONTACT] = p.dropShape === 'cap' && theta > Math.PI / 2 ? Math.sin(theta) : 1;
    c[AIR] = p.carSpeed / 3.6;
    c[REYNOLDS] = (2 * AIR_DENSITY) / AIR_VISCOSITY;
    c[CONVECTION] = 0.3 * Math.cbrt(SCHMIDT);
    // a hemisphere's lifetime at this rate, V = (2/3) π a³: ∫ 2π a² da / (RATE · a · convection)
    // ≈ π a² / (RATE · convection at a), the convection taken at the droplet's starting size
    const a = MIST_DROPLET_RADIUS;
    const convection = 1 + c[CONVECTION] * Math.sqrt(c[REYNOLDS] * c[AIR] * a);
    this.mist.evaporationRate = c[ON] === 1 && c[RATE] > 0 ? (c[RATE] * convection) / (Math.PI * a * a) : 0;
  }

  run(): void {
    const c = this.c;
    if (c[ON] === 0) return;
    c[ELAPSED] += this.frame.dt;
    if (c[ELAPSED] < EVAPORATION_EVERY - 1e-12) return;
    const dt = c[ELAPSED];
    c[ELAPSED] = 0;
    const pool = this.pool;
    const b = this.budget;
    const dead = this.frame.dead;
    const { volume, radius, windFactor, settled, wiped } = pool;
    for (let i = 0; i < pool.count; i++) {
      if (dead[i] === 1 || wiped[i] === 1) continue;
      const a = radius[i] * c[CONTACT];
      const air = c[AIR] * (windFactor[i] > 0 ? windFactor[i] : 1);
      c[LOSS] = c[RATE] * a * (1 + c[CONVECTION] * Math.sqrt(c[REYNOLDS] * air * a)) * dt;
      if (c[LOSS] >= volume[i] || a < EVAPORATED_RADIUS) {
        // gone: the clean-up takes it out
        b.removedCount++;
        b.removedVolume += volume[i];
        b.evaporatedCount++;
        b.evaporatedVolume += volume[i];
        dead[i] = 1;
        continue;
      }
      volume[i] -= c[LOSS];
      b.removedVolume += c[LOSS];
      b.evaporatedVolume += c[LOSS];
      const state = settled[i];
      this.shape.refresh(pool, i);
      settled[i] = state;
    }
  }
}
