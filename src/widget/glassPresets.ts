/**
 * The glass presets as the widget, the demo and the validation page use them: as parameter sets,
 * by their names and labels; and what to say about a name that is not a setting. (Several values
 * at once: Simulation.setParams, which checks the cross rules on the batch as a whole.)
 */
import { LOOK_NAMES } from '../render/settings';
import { GLASS_PRESETS, PARAM_NAMES, type GlassPresetName, type SimParams } from '../sim';
import { describeValue } from '../sim/describe';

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
  return preset === null ? `custom glass · ${angles}` : `${GLASS_LABELS[preset].name} · ${angles}`;
}

/**
 * User-facing names of the glass presets (GLASS_PRESETS' own labels are the long, descriptive
 * ones): `name` for the GUI's options and the split view's labels, `legend` for plot legends.
 */
export const GLASS_LABELS: Readonly<Record<GlassPresetName, { readonly name: string; readonly legend: string }>> = {
  untreated: { name: 'untreated glass', legend: 'untreated glass' },
  silicone: { name: 'silicone repellent', legend: 'silicone' },
  fas: { name: 'FAS coating', legend: 'FAS' },
  ods: { name: 'ODS monolayer', legend: 'ODS (experiment)' },
  superhydrophobic: { name: 'superhydrophobic', legend: 'superhydrophobic' },
};

/** What to say about `name`, which is neither a parameter, a look setting nor `glass`: the name meant when only the case differs. */
export function unknownSetting(name: string): string {
  const lower = name.toLowerCase();
  const meant = [...PARAM_NAMES, ...LOOK_NAMES, 'glass'].find((known) => known.toLowerCase() === lower);
  return meant !== undefined
    ? `${describeValue(name)}: unknown setting (did you mean "${meant}"?)`
    : `${describeValue(name)} is not a setting: use a parameter name (rainRate, carSpeed, crosswind, wiperMode, …), glass, or ${LOOK_NAMES.join(', ')}`;
}

