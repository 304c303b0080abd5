/**
 * Parameter helpers shared by the demo and the widget: the glass presets as parameter sets, and a
 * way to apply several values at once whatever order the cross rules (θ_r ≤ θ_a, D_min < D_max)
 * would demand one at a time.
 */
import { GLASS_PRESETS, type GlassPresetName, type SetResult, type SimParams, type Simulation } from '../sim';

/** The glass parameters a preset sets. Hydrophilic (untreated) glass needs the spherical-cap shape. */
export function glassParams(name: GlassPresetName): Pick<SimParams, 'advancingAngle' | 'recedingAngle' | 'dropShape'> {
  const preset = GLASS_PRESETS[name];
  return {
    advancingAngle: preset.advancingAngle,
    recedingAngle: preset.recedingAngle,
    // drops spread flat and wide on hydrophilic glass; the paper's hemisphere is for repellent coatings
    dropShape: preset.advancingAngle < 90 ? 'cap' : 'hemisphere',
  };
}

/** The preset whose angles the parameters hold, or null for custom angles. */
export function glassPresetOf(params: Readonly<SimParams>): GlassPresetName | null {
  for (const name of Object.keys(GLASS_PRESETS) as GlassPresetName[]) {
    const preset = GLASS_PRESETS[name];
    if (preset.advancingAngle === params.advancingAngle && preset.recedingAngle === params.recedingAngle) return name;
  }
  return null;
}

/** A short label of a glass: the preset's name and its angles, e.g. "FAS coating · θa 115° / θr 95°". */
export function glassLabel(params: Readonly<SimParams>): string {
  const preset = glassPresetOf(params);
  const angles = `θa ${params.advancingAngle}° / θr ${params.recedingAngle}°`;
  return preset === null ? `custom glass · ${angles}` : `${GLASS_LABELS[preset]} · ${angles}`;
}

/** Short user-facing names of the presets (GUI option labels). */
export const GLASS_LABELS: Readonly<Record<GlassPresetName, string>> = {
  untreated: 'untreated glass',
  silicone: 'silicone repellent',
  fas: 'FAS coating',
  ods: 'ODS monolayer',
  superhydrophobic: 'superhydrophobic',
};

/**
 * Sets several parameters on `sim` as one batch (Simulation.setParams): each value is checked on
 * its own, then the cross rules (θ_r ≤ θ_a, Dmin < Dmax, curvature) on the result as a whole, so
 * the order of the keys never matters, and a batch that breaks a cross rule changes none of the
 * values it holds (a half-applied pair such as θ_r without its θ_a could leave glass that no preset
 * or user asked for). Every rejection is reported once, through `sim`'s onWarning.
 */
export function applyParams(sim: Simulation, values: Partial<SimParams> | Record<string, unknown>): Record<string, SetResult> {
  return sim.setParams(values);
}
