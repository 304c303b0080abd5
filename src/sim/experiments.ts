/**
 * Headless experiments that reproduce the paper's figures from the simulation itself: the drop
 * acceleration vs wind speed of fig. 4 (after Hashimoto et al. 2008) and the critical sliding
 * behaviour. Used by the tests and the validation page.
 */
import type { SimParams } from './params';
import { createSimulation } from './simulation';

/**
 * Mean acceleration (m/s², + = up the slope) of a drop of `volume` (m³) released at rest in the
 * middle of flat glass under a head wind of `windSpeed` (m/s over the glass), measured by the
 * simulation over `duration` seconds. 0 means the drop stays pinned.
 */
export function windAcceleration(params: Partial<SimParams>, volume: number, windSpeed: number, duration = 0.05): number {
  const sim = createSimulation(
    { ...params, curvatureRadius: 0, rainRate: 0, wiperMode: 'off', crosswind: 0, airflowFactor: 1, carSpeed: windSpeed * 3.6, glassHeight: 5, glassWidth: 1 },
    { capacity: 4, onWarning: () => {} },
  );
  sim.addDrop({ u: 0, v: 2.5, volume });
  const steps = Math.max(1, Math.round(duration / sim.params.timeStep));
  for (let k = 0; k < steps; k++) sim.step();
  if (sim.pool.count === 0) return NaN;
  return sim.pool.velV[0] / (steps * sim.params.timeStep);
}

/** One curve of fig. 4: acceleration at each wind speed for one drop volume. */
export function accelerationCurve(params: Partial<SimParams>, volume: number, windSpeeds: readonly number[]): number[] {
  return windSpeeds.map((w) => windAcceleration(params, volume, w));
}

/**
 * The wind speeds (m/s) where a drop stops sliding down and where it starts climbing, found by
 * bisection on the simulated acceleration; NaN where the zone does not exist below `maxWind`.
 */
export function zoneBoundaries(params: Partial<SimParams>, volume: number, maxWind = 40): { stop: number; climb: number } {
  const bisect = (pred: (w: number) => boolean): number => {
    let lo = 0;
    let hi = maxWind;
    if (!pred(hi)) return NaN;
    if (pred(lo)) return 0;
    for (let k = 0; k < 40; k++) {
      const mid = 0.5 * (lo + hi);
      if (pred(mid)) hi = mid;
      else lo = mid;
    }
    return 0.5 * (lo + hi);
  };
  return {
    stop: bisect((w) => windAcceleration(params, volume, w) >= 0),
    climb: bisect((w) => windAcceleration(params, volume, w) > 0),
  };
}
