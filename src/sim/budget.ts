/** The water budget and the mist rates a simulation keeps (Simulation.budget, Simulation.mist). */

/** Water bookkeeping, volumes in m³. added + rained = on glass + removed, always. */
export interface WaterBudget {
  /** Drops placed through addDrop(). */
  addedCount: number;
  addedVolume: number;
  /** Rain impacts that became drops. */
  rainedCount: number;
  rainedVolume: number;
  /** Rain impacts below the mist diameter, fed to the micro-droplet layer (splash mist and traffic spray included in the volume). */
  mistCount: number;
  mistVolume: number;
  /**
   * Impacts beyond the work budget's count per step (SimulationOptions.impactsPerStep), folded
   * into the deposits of the impacts drawn: their water and mist are in the counts and volumes
   * above, in larger deposits.
   */
  lumpedCount: number;
  /** Spray from the traffic ahead (`trafficDistance` > 0) deposited as micro-droplets (part of mistVolume), m³. */
  sprayVolume: number;
  /** Impacts that splashed (`splash: 'on'`), and the volume they put into the mist (part of mistVolume). */
  splashCount: number;
  splashVolume: number;
  /** Particle impacts lost because the pool was full. */
  overflowCount: number;
  overflowVolume: number;
  /** Drops that left the glass (over an edge, pushed off by the wiper, evaporated, or removed with a non-finite state), and the water that left it (with what evaporated from the drops still on it). */
  removedCount: number;
  removedVolume: number;
  /** Of those, drops that evaporated (`humidity` below 1 once the rain stops), and the water evaporated from every drop. */
  evaporatedCount: number;
  evaporatedVolume: number;
  /** Of those, drops the wiper pushed off. */
  wipedOffCount: number;
  /** Of those, drops that left the glass because the normal force turned negative (`detachment: 'on'`). */
  detachedCount: number;
  detachedVolume: number;
  /**
   * Of the removed volume, the water running drops left in their film (wet trails on glass that
   * wets); of the removed drops, those that gave the film all they had.
   */
  filmVolume: number;
  filmCount: number;
  /** Pearls running drops shed (`pearling: 'on'`), and the water they took from those drops (still on the glass). */
  pearlCount: number;
  pearlVolume: number;
  /** Merges, and the volume of the smaller drops absorbed into larger ones. */
  mergedCount: number;
  mergedVolume: number;
  /** Drops now on the glass and their total volume (summed each step). */
  onGlassCount: number;
  onGlassVolume: number;
}

/**
 * What the renderer needs to restore the micro-droplet layer under the current rain. Rates per unit
 * glass area, averaged over the glass (a bent glass catches cos φ of the centreline's flux at u).
 */
export interface MistRate {
  /**
   * Once the rain stops, the fraction of the micro-droplets that evaporate per second, 1/s: one
   * over the lifetime of a micro-droplet MIST_DROPLET_RADIUS wide at the glass's evaporation rate
   * (stages/evaporate.ts); 0 while it rains or in saturated air.
   */
  evaporationRate: number;
  /** Fraction of glass area newly covered by micro-droplets per second, 1/s. */
  coverageRate: number;
  /** Micro-droplet water deposited per unit area and time, m³ m⁻² s⁻¹ (= m/s). */
  volumeRate: number;
  /** Micro-droplet impacts per unit area and time, m⁻² s⁻¹. */
  impactRate: number;
  /**
   * What splashing particle impacts add to the deposited water (0 with `splash: 'off'`), m/s; it
   * lands round the impacts, which `Simulation.splashes` lists.
   */
  splashVolumeRate: number;
  /**
   * What the spray of the traffic ahead deposits (spray.ts; 0 with no traffic), m/s; part of
   * volumeRate, and its droplets are in impactRate and coverageRate.
   */
  sprayVolumeRate: number;
}

export function emptyBudget(): WaterBudget {
  return {
    addedCount: 0, addedVolume: 0, rainedCount: 0, rainedVolume: 0, mistCount: 0, mistVolume: 0,
    lumpedCount: 0, sprayVolume: 0, splashCount: 0, splashVolume: 0, overflowCount: 0, overflowVolume: 0, removedCount: 0,
    removedVolume: 0, evaporatedCount: 0, evaporatedVolume: 0, wipedOffCount: 0, detachedCount: 0, detachedVolume: 0, filmVolume: 0, filmCount: 0, pearlCount: 0, pearlVolume: 0, mergedCount: 0,
    mergedVolume: 0, onGlassCount: 0, onGlassVolume: 0,
  };
}

export function emptyMistRate(): MistRate {
  return { coverageRate: 0, volumeRate: 0, impactRate: 0, splashVolumeRate: 0, sprayVolumeRate: 0, evaporationRate: 0 };
}
