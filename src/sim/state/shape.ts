/**
 * A drop's shape and force coefficients from its volume: the same expressions as capGeometry(),
 * retentionForce(), boundaryLayerFactor() and rollingResistance() of formulas/forces.ts, split
 * where their arithmetic allows so that refresh() scales cached constants by the volume (bit for
 * bit: tests/sim/forces.test.ts compares them with those functions).
 */
import { AIR_DENSITY, SURFACE_TENSION, WATER_DENSITY, WATER_VISCOSITY } from '../constants';
import { CAP_MIN_ANGLE } from '../formulas/forces';
import type { SimParams } from '../params';
import { DEG } from '../units';
import { MOVING, type DropPool } from './pool';

// the constants' slots (configure() fills them)
const CAP = 0; // 1 for the spherical cap, 0 for the paper's hemisphere
const CAP_VOLUME = 1; // π (2 + cos θ)(1 − cos θ)²: V = (ρ³/3) of it
const SIN = 2; // sin θ: contact radius over sphere radius
const OBTUSE = 3; // 1 when θ ≥ 90°: the footprint is the sphere's radius
const APEX = 4; // 1 − cos θ: apex height over sphere radius
const FRONTAL = 5; // θ − sin θ cos θ: frontal area over ρ²
const RETENTION = 6; // k γ 2
const HYSTERESIS = 7; // cos θ_r − cos θ_a
const LAYER = 8; // boundary-layer height δ, m
const LAYER_EXPONENT = 9; // n
const ROLLING = 10; // c_roll μ_w

export class DropShape {
  private readonly k = new Float64Array(11);

  /** Takes the constants from the parameters. */
  configure(p: SimParams, angles: ContactAngles): void {
    const k = this.k;
    const theta = angles.staticAngle > CAP_MIN_ANGLE ? angles.staticAngle : CAP_MIN_ANGLE;
    const c = Math.cos(theta);
    const s = Math.sin(theta);
    k[CAP] = p.dropShape === 'cap' ? 1 : 0;
    k[CAP_VOLUME] = Math.PI * (2 + c) * (1 - c) * (1 - c);
    k[SIN] = s;
    k[OBTUSE] = theta >= Math.PI / 2 ? 1 : 0;
    k[APEX] = 1 - c;
    k[FRONTAL] = theta - s * c;
    k[RETENTION] = p.retentionCoefficient * SURFACE_TENSION * 2;
    k[HYSTERESIS] = Math.cos(angles.receding) - Math.cos(angles.advancing);
    k[LAYER] = p.boundaryLayerHeight * 1e-3;
    k[LAYER_EXPONENT] = p.boundaryLayerExponent;
    k[ROLLING] = p.rollingCoefficient * WATER_VISCOSITY;
  }

  /**
   * Caches drop i's radius, mass and force coefficients from its volume, and wakes it (MOVING).
   * Runs for every merge, pearl and impact: it calls no function with a float (hot-path H3).
   */
  refresh(pool: DropPool, i: number): void {
    const k = this.k;
    const vol = pool.volume[i];
    let footprint: number;
    let contact: number;
    let h: number;
    let frontal: number;
    if (k[CAP] === 1) {
      // capGeometry(): ρ from V = (π/3) ρ³ (2 + cos θ)(1 − cos θ)²
      const rho = Math.cbrt((3 * vol) / k[CAP_VOLUME]);
      contact = rho * k[SIN];
      footprint = k[OBTUSE] === 1 ? rho : contact;
      h = rho * k[APEX];
      frontal = rho * rho * k[FRONTAL];
    } else {
      // the paper's hemisphere (hemisphereRadius(), frontalArea()): footprint = contact = height = R
      const r = Math.cbrt((1.5 * vol) / Math.PI);
      footprint = r;
      contact = r;
      h = r;
      frontal = 0.5 * Math.PI * r * r;
    }
    pool.radius[i] = footprint;
    pool.height[i] = h;
    pool.mass[i] = WATER_DENSITY * vol;
    pool.retention[i] = k[RETENTION] * contact * k[HYSTERESIS];
    const s = h < k[LAYER] ? Math.pow(h / k[LAYER], k[LAYER_EXPONENT]) : 1;
    pool.windFactor[i] = s;
    // D = ½ ρ_a C_D S s² |V| V with S the frontal area: dragForce() with C_D and |V| left out
    pool.dragFactor[i] = 0.5 * AIR_DENSITY * frontal * s * s;
    pool.rolling[i] = k[ROLLING] * h;
    pool.settled[i] = MOVING;
  }
}

/** The contact angles in rad: advancing θ_a, receding θ_r and the cap's static angle (θ_a + θ_r)/2. */
export interface ContactAngles {
  advancing: number;
  receding: number;
  staticAngle: number;
}

export function contactAngles(p: SimParams): ContactAngles {
  const advancing = p.advancingAngle * DEG;
  const receding = p.recedingAngle * DEG;
  return { advancing, receding, staticAngle: 0.5 * (advancing + receding) };
}
