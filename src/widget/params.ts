/**
 * Parameter helpers shared by the demo and the widget: the glass presets as parameter sets and
 * their names. (Several values at once: Simulation.setParams, which checks the cross rules on the
 * batch as a whole.)
 */
import { GLASS_PRESETS, type GlassPresetName, type SimParams } from '../sim';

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

