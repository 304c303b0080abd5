/**
 * Spray from the traffic ahead. At speed on a wet road most of the fine water on a windshield is
 * the spray the vehicle in front throws up, not the rain: its tyres displace the road's water film
 * and a part of it leaves as droplets of a tenth of a millimetre or so that hang in its wake.
 *
 * Model (mass conservation along the wake; the constants are chosen, not fitted). The vehicle ahead
 * (frontal area A, at distance x, at our speed U) runs through a film of depth h over a tyre track
 * W = 0.25 √A wide (two 0.2 m tracks for a 2.5 m² car) and lifts a fraction ε = 0.1 of it as fine
 * spray: ε ρ_w h W of water per metre of road. That water spreads over the wake, whose section
 * grows from the vehicle's own, (√A + x)² at x behind it, and settles out at the terminal speed
 * v_s of the spray's droplets (Gunn & Kinzer: 0.72 m/s at 0.2 mm) from the wake's height √A over
 * the x / U seconds it takes us to reach it: the liquid water content at our car is
 *     c(x) = ε ρ_w h W exp(−x v_s / (U √A)) / (√A + x)²   (kg/m³).
 * The glass sweeps through that air at U with its normal component U sin α and catches a fraction
 * η = 0.5 of the droplets in its path (inertial impaction of 0.2 mm droplets at road speeds), so
 * the deposited water per unit glass area and time is
 *     q = η c(x) U sin α / ρ_w = η ε h W U sin α exp(−x v_s / (U √A)) / (√A + x)²   (m/s),
 * in droplets of SPRAY_DIAMETER that feed the micro-droplet layer (`sim.mist`). With no traffic
 * (x = 0 means none) or at rest there is no spray. For a car 20 m ahead at 108 km/h on a 0.5 mm
 * film: 3.3e-7 m/s (1.2 mm/h of water on the glass); at 10 m four times as much, behind a 10 m²
 * truck at 20 m twice as much.
 *
 * Approximations: one vehicle, straight behind us; no crosswind carrying the wake aside; the
 * film's depth is a parameter, not derived from the rain; droplets of one size.
 */

/** Fraction of the displaced road film lifted as fine spray, ε. */
export const SPRAY_LIFT = 0.1;
/** Fraction of the droplets in the glass's path that it catches, η. */
export const SPRAY_CATCH = 0.5;
/** Tyre track width per √(frontal area), m/√m² (two 0.2 m tracks for a 2.5 m² car). */
export const SPRAY_TRACK = 0.25;
/** Diameter of the spray's droplets, m. */
export const SPRAY_DIAMETER = 2e-4;
/** Their settling (terminal) speed, m/s (Gunn & Kinzer 1949 at 0.2 mm). */
export const SPRAY_SETTLING = 0.72;

/**
 * Spray water deposited per unit glass area and time, m/s, from a vehicle of frontal area `area`
 * (m²) `distance` (m) ahead on a film `filmDepth` (m) deep, at car speed `speed` (m/s), on glass
 * tilted by `tilt` (rad). 0 when distance ≤ 0 (no traffic) or speed ≤ 0.
 */
export function sprayDeposition(distance: number, area: number, filmDepth: number, speed: number, tilt: number): number {
  if (!(distance > 0) || !(speed > 0) || !(area > 0) || !(filmDepth > 0)) return 0;
  const size = Math.sqrt(area);
  const track = SPRAY_TRACK * size;
  const wake = (size + distance) * (size + distance);
  return (SPRAY_CATCH * SPRAY_LIFT * filmDepth * track * speed * Math.sin(tilt) * Math.exp((-distance * SPRAY_SETTLING) / (speed * size))) / wake;
}
