/**
 * The forces of the paper (§3.2–3.5), each a small function in SI units, and the hemisphere shape
 * (§3.1). The simulation caches each drop's constants from them when its volume or the parameters
 * change (their expressions, split into per-parameter constants, equal to these functions bit for
 * bit: tests/sim/forces.test.ts), and its integration evaluates reynolds() and DragTable.lookup()
 * per moving drop: the functions the tests check and the validation page plots are the step's.
 */
import { AIR_DENSITY, AIR_VISCOSITY, SURFACE_TENSION, WATER_DENSITY, WATER_VISCOSITY } from '../constants';

/** Hemisphere radius R (= contact radius = height, m) of a drop of volume V = (2/3) π R³ (m³). */
export function hemisphereRadius(volume: number): number {
  return Math.cbrt((1.5 * volume) / Math.PI);
}

/** Volume of a hemisphere of radius R (m → m³). */
export function hemisphereVolume(radius: number): number {
  return (2 / 3) * Math.PI * radius * radius * radius;
}

/**
 * Spherical-cap drop of volume V (m³) with static contact angle θ (rad): contact radius, height and
 * the frontal area the air flow sees (a circular segment of the sphere). θ = π/2 is the hemisphere.
 * V = (π/3) ρ³ (2 + cos θ)(1 − cos θ)², contact radius ρ sin θ, height ρ (1 − cos θ), where ρ is
 * the sphere radius; frontal area ρ² (θ − sin θ cos θ).
 */
export interface CapGeometry {
  /** Radius of the wetted circle, m. */
  contactRadius: number;
  /** Radius of the drop seen from above (= ρ beyond 90°, where the bulge overhangs), m. */
  footprintRadius: number;
  /** Apex height, m. */
  height: number;
  /** Projected area facing the air flow, m². */
  frontalArea: number;
}
export function capGeometry(volume: number, contactAngle: number, out: CapGeometry): CapGeometry {
  // θ → 0 is a film of unbounded radius (ρ = ∞, contact radius ∞ · 0 = NaN): the cap stops at 1°
  const theta = contactAngle > CAP_MIN_ANGLE ? contactAngle : CAP_MIN_ANGLE;
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  const rho = Math.cbrt((3 * volume) / (Math.PI * (2 + c) * (1 - c) * (1 - c)));
  out.contactRadius = rho * s;
  out.footprintRadius = theta >= Math.PI / 2 ? rho : rho * s;
  out.height = rho * (1 - c);
  out.frontalArea = rho * rho * (theta - s * c);
  return out;
}

/** Smallest static angle capGeometry() models, rad (1°): a 3 µL drop is then 12 mm wide and 0.05 mm high. */
export const CAP_MIN_ANGLE = Math.PI / 180;

/** Mass of a drop of volume V (m³ → kg). */
export function dropMass(volume: number): number {
  return WATER_DENSITY * volume;
}

/** Projected frontal area of the hemisphere facing the air flow, S = π R² / 2 (m²). */
export function frontalArea(radius: number): number {
  return 0.5 * Math.PI * radius * radius;
}

/** Reynolds number of the drop in air, Re = ρ_a |V'| 2R / μ_a. */
export function reynolds(speed: number, radius: number): number {
  return (AIR_DENSITY * speed * 2 * radius) / AIR_VISCOSITY;
}

/**
 * Drag coefficient of a smooth sphere, Morrison (2013), valid for Re 0.1 … 1e6. Below Re 0.1 only
 * the first two terms, in their Stokes limit 24/Re + 0.52 Re: the drag-crisis term, fitted above
 * Re 10⁵, would leave a spurious tail 0.411 (Re/2.63e5)^0.06 there (+0.07 % at Re 0.1). Re ≤ 0
 * gives +∞ (no flow: dragForce() returns 0 for it).
 */
export function dragCoefficient(re: number): number {
  if (!(re >= 0.1)) return re > 0 ? 24 / re + 0.52 * re : Infinity;
  const a = re / 5;
  const b = re / 2.63e5;
  const c = re / 1e6;
  return (
    24 / re +
    (2.6 * a) / (1 + Math.pow(a, 1.52)) +
    (0.411 * Math.pow(b, -7.94)) / (1 + Math.pow(b, -8)) +
    (0.25 * c) / (1 + c)
  );
}

/**
 * Boundary-layer factor of eq. 4: the wind a drop of height y feels is V' = V (y/δ)^n below δ and
 * V above it.
 */
export function boundaryLayerFactor(height: number, delta: number, exponent: number): number {
  return height < delta ? Math.pow(height / delta, exponent) : 1;
}

/**
 * Drag force magnitude D = ½ ρ_a C_D(Re) S V'² (eq. 3, N) on a hemisphere of radius R in a flow of
 * relative speed V (m/s) outside the boundary layer, with V' from eq. 4.
 */
export function dragForce(relativeSpeed: number, radius: number, delta: number, exponent: number): number {
  const vEff = relativeSpeed * boundaryLayerFactor(radius, delta, exponent);
  if (!(vEff > 0)) return 0;
  const cd = dragCoefficient(reynolds(vEff, radius));
  return 0.5 * AIR_DENSITY * cd * frontalArea(radius) * vEff * vEff;
}

/**
 * Contact-angle-hysteresis retention force (paper eq. 2 corrected in docs/physics.md, N):
 * F = k γ w (cos θ_r − cos θ_a), w = 2R the contact-line width. Angles in radians.
 */
export function retentionForce(radius: number, advancing: number, receding: number, k: number): number {
  return k * SURFACE_TENSION * 2 * radius * (Math.cos(receding) - Math.cos(advancing));
}

/** Rolling resistance (paper eq. 5), F_vis = c_roll μ_w |v| R, opposing the drop's velocity (N). */
export function rollingResistance(speed: number, radius: number, cRoll: number): number {
  return cRoll * WATER_VISCOSITY * speed * radius;
}

/** Laplace pressure ΔP = 2γ/R (Pa): the smaller of two touching drops empties into the larger. */
export function laplacePressure(radius: number): number {
  return (2 * SURFACE_TENSION) / radius;
}

/**
 * Critical volume (m³) above which a drop at rest slides on glass tilted by `tilt` (rad) with no
 * wind: m g sin α = F_ret ⇒ ρ (2/3)π R³ g sin α = k γ 2R Δcos ⇒ R² = 3 k γ Δcos / (π ρ g sin α).
 */
export function criticalVolume(tilt: number, advancing: number, receding: number, k: number, g: number): number {
  const s = Math.sin(tilt);
  if (s <= 0) return Infinity;
  const r2 = (3 * k * SURFACE_TENSION * (Math.cos(receding) - Math.cos(advancing))) / (Math.PI * WATER_DENSITY * g * s);
  return hemisphereVolume(Math.sqrt(Math.max(r2, 0)));
}

/**
 * Critical sliding angle (rad) of a drop of volume V with no wind: sin α = F_ret / (m g); π/2 when
 * the drop sticks even on vertical glass.
 */
export function criticalAngle(volume: number, advancing: number, receding: number, k: number, g: number): number {
  const r = hemisphereRadius(volume);
  const s = retentionForce(r, advancing, receding, k) / (dropMass(volume) * g);
  return s >= 1 ? Math.PI / 2 : Math.asin(Math.max(s, 0));
}

/**
 * Drag coefficient lookup over Re ∈ [2⁻⁴, 2²⁰] (0.0625 … 1.05e6), 64 samples per octave, linear
 * in Re between them (relative error < 0.05 % against Morrison); below Re 0.1 the Stokes limit
 * dragCoefficient() uses there, 24/Re + 0.52 Re, exactly. The simulation's integration calls it
 * for every moving drop, in place of three pow() calls. The sample is found from Re's IEEE-754
 * bits, the exponent and the top six bits of the mantissa, which is an index spaced evenly in
 * log2 Re with no logarithm (with Math.log10 here and Math.sin for the bend, the integration of
 * 10k moving drops took 0.93 ms; with neither, 0.36 ms).
 * Both branches are computed inline and chosen by one conditional expression (docs/hot-path.md H3:
 * dragCoefficient() has three pow()s and is not inlined).
 */
export class DragTable {
  /** log2 of the first sample's Re. */
  static readonly MIN_EXPONENT = -4;
  static readonly OCTAVES = 24;
  /** Samples per octave: 2^MANTISSA_BITS. */
  static readonly MANTISSA_BITS = 6;
  static readonly SIZE = 24 * 64 + 1;
  /** C_D at Re = 2^(MIN_EXPONENT + ⌊k/64⌋) (1 + (k mod 64)/64). */
  readonly values = new Float64Array(DragTable.SIZE);
  /** Re as a double and as its two 32-bit words: words[high] holds sign, exponent and top mantissa. */
  readonly bits = new Float64Array(1);
  readonly words = new Uint32Array(this.bits.buffer);
  readonly high: number;
  readonly low: number;

  constructor() {
    const per = 1 << DragTable.MANTISSA_BITS;
    for (let k = 0; k < DragTable.SIZE; k++) {
      const octave = Math.floor(k / per);
      this.values[k] = dragCoefficient(2 ** (DragTable.MIN_EXPONENT + octave) * (1 + (k - octave * per) / per));
    }
    // the word order is the platform's: read it once from a number whose high word is known
    this.bits[0] = 1;
    this.high = this.words[1] === 0x3ff00000 ? 1 : 0;
    this.low = 1 - this.high;
  }

  /**
   * C_D(Re) for Re > 0 (Re ≤ 0 has no flow: callers give no drag for it); clamped above 2²⁰.
   * The integrate stage has these lines written out, on the arrays above (docs/hot-path.md H3);
   * tests/sim/inlineTwins.test.ts holds that copy to this function.
   */
  lookup(re: number): number {
    this.bits[0] = re;
    const high = this.words[this.high];
    // (biased exponent, top 6 mantissa bits) counted from 2^MIN_EXPONENT; the other 46 bits are the fraction
    let k = (high >>> 14) - ((1023 + DragTable.MIN_EXPONENT) << 6);
    let f = (high & 0x3fff) * (1 / 16384) + this.words[this.low] * (1 / 70368744177664);
    if (k < 0) {
      k = 0;
      f = 0;
    } else if (k >= DragTable.SIZE - 1) {
      k = DragTable.SIZE - 2;
      f = 1;
    }
    const table = this.values[k] + f * (this.values[k + 1] - this.values[k]);
    return re < 0.1 ? 24 / re + 0.52 * re : table;
  }
}

export { AIR_DENSITY, AIR_VISCOSITY, WATER_VISCOSITY };
