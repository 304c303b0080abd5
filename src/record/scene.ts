/**
 * A scene as a plain object (what a JSON file or the batch command's flags hold): a named preset,
 * parameter changes on top of it, the seed, and the look. Resolving it gives the simulation's
 * parameters; bad entries are reported and left out, never thrown.
 */
import { PARAM_NAMES, validateParam, validateParams, type SimParams } from '../sim';
import { LOOK_NAMES, defaultWindshieldSettings, validateLook, type DropPass, type WindshieldSettings } from '../render/settings';
import { SCENE_PRESETS, baseSceneParams, presetLook, type ScenePresetName } from '../widget/presets';

export interface OfflineScene {
  /** A preset of SCENE_PRESETS (default 'default'); a split preset renders its coated glass only. */
  preset?: string;
  /** Parameter changes on top of the preset (names and units of SimParams). */
  params?: Partial<SimParams> | Record<string, unknown>;
  /** The random seed (same as params.seed; this one wins). */
  seed?: number;
  /**
   * Look settings (any of LOOK_SPECS; the scene's own, SCENE_LOOK_NAMES: tone mapping, exposure,
   * bloom, default to the preset's, as loading the preset on screen sets them).
   */
  look?: Partial<WindshieldSettings>;
  /** How drops are drawn (default 'lenses', as on screen). */
  dropPass?: DropPass;
  /** Vertical field of view, degrees (default 75, the paper's camera). */
  fov?: number;
}

export interface ResolvedScene {
  preset: ScenePresetName;
  params: SimParams;
  /** Every look setting: the default, the preset's scene rows over it, the scene's over those. */
  look: WindshieldSettings;
  dropPass: DropPass;
  fov: number;
  /** One line per entry that was left out, and why. */
  warnings: string[];
}

/** The preset's parameters with the scene's changes, each checked like the panel checks it. */
export function resolveScene(scene: OfflineScene = {}): ResolvedScene {
  const warnings: string[] = [];
  let preset: ScenePresetName = 'default';
  if (scene.preset !== undefined) {
    const name = String(scene.preset).trim().toLowerCase();
    if (Object.prototype.hasOwnProperty.call(SCENE_PRESETS, name)) preset = name as ScenePresetName;
    else warnings.push(`preset ${JSON.stringify(scene.preset)} is not one of ${Object.keys(SCENE_PRESETS).join(', ')}; using 'default'`);
  }
  const params: SimParams = { ...baseSceneParams(), ...SCENE_PRESETS[preset].params };
  const changes: Record<string, unknown> = { ...(scene.params ?? {}) };
  if (scene.seed !== undefined) changes.seed = scene.seed;
  const known = new Set<string>(PARAM_NAMES);
  for (const [name, value] of Object.entries(changes)) {
    if (!known.has(name)) {
      warnings.push(`unknown parameter ${JSON.stringify(name)} left out`);
      continue;
    }
    const check = validateParam(name, value);
    if (!check.ok) {
      warnings.push(`${check.message ?? `${name} rejected`}; keeping ${String(params[name as keyof SimParams])}`);
      continue;
    }
    (params as unknown as Record<string, unknown>)[name] = value;
  }
  const together = validateParams(params);
  if (!together.ok) {
    warnings.push(`${together.message ?? 'the parameters break a rule together'}; using the preset's parameters`);
    const seed = params.seed;
    Object.assign(params, baseSceneParams(), SCENE_PRESETS[preset].params, { seed });
  }
  // the preset's look rows (the night road's tone mapping and bloom) as on screen, then the scene's
  const look: WindshieldSettings = { ...defaultWindshieldSettings(), ...presetLook(preset) };
  for (const key of LOOK_NAMES) {
    const value = scene.look?.[key];
    if (value === undefined) continue;
    const check = validateLook(key, value);
    if (check.ok) (look as unknown as Record<string, unknown>)[key] = value;
    else warnings.push(`look.${check.message}; left out`);
  }
  let dropPass: DropPass = 'lenses';
  if (scene.dropPass !== undefined) {
    if (scene.dropPass === 'lenses' || scene.dropPass === 'normal-map') dropPass = scene.dropPass;
    else warnings.push(`dropPass ${JSON.stringify(scene.dropPass)} is not lenses or normal-map; using lenses`);
  }
  let fov = 75;
  if (scene.fov !== undefined) {
    if (typeof scene.fov === 'number' && scene.fov >= 1 && scene.fov <= 150) fov = scene.fov;
    else warnings.push(`fov ${JSON.stringify(scene.fov)} is not a number of degrees in [1, 150]; using 75`);
  }
  return { preset, params, look, dropPass, fov, warnings };
}
