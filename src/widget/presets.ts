/**
 * Named scenes. Every scene is the base scene (moderate rain at town speed on FAS-coated glass)
 * plus a few changes, so a scene (and a shared link) only spells out what differs.
 */
import { REAL_GLASS, defaultParams, type SimParams } from '../sim';
import { glassParams } from './params';

/**
 * The scene a page opens on: 8 mm/h rain, 60 km/h, FAS-coated glass, wiper off, with the
 * mechanisms of real glass (REAL_GLASS: a varying coating, the windshield's airflow, wet trails,
 * detachment, pearling) so paths wander, water gathers where the air stagnates at the cowl, and
 * drops depin one by one. Two stay off for their cost: gusts (every pinned drop a gust could
 * depin is re-checked each step: about 9× the simulation's time per frame) and splashing (its
 * fragments add half again as many drops); `turbulenceIntensity: 0.05` and `splash: 'on'` turn
 * them on. `createSimulation()` on its own keeps the paper's model.
 */
export function baseSceneParams(): SimParams {
  return {
    ...defaultParams(),
    ...REAL_GLASS,
    turbulenceIntensity: 0,
    splash: 'off',
    rainRate: 8,
    carSpeed: 60,
    ...glassParams('fas'),
  };
}

export interface ScenePreset {
  /** Shown in the GUI. */
  label: string;
  /** Changes from the base scene. */
  params: Partial<SimParams>;
  /** Split view (untreated left, the preset's glass right). */
  split?: boolean;
}

export const SCENE_PRESETS = {
  'default': { label: 'moderate rain in town (FAS glass)', params: {} },
  'drizzle-parked': {
    label: 'light drizzle, parked',
    params: { rainRate: 1.5, carSpeed: 0, dropDiameterMax: 2.5, ...glassParams('silicone') },
  },
  'highway-heavy-rain': {
    label: 'heavy rain on the highway, wiper on',
    params: { rainRate: 35, carSpeed: 120, wiperMode: 'high' },
  },
  'highway-shedding': {
    label: 'highway, no wiper: the coating sheds the rain',
    params: { rainRate: 12, carSpeed: 110 },
  },
  'coating-vs-untreated': {
    label: 'coating vs untreated glass (split)',
    params: { rainRate: 12, carSpeed: 90, wetTrails: 'on' },
    split: true,
  },
  'untreated-intermittent': {
    label: 'untreated glass, intermittent wiper',
    params: { rainRate: 6, carSpeed: 50, wiperMode: 'intermittent', wiperInterval: 5, wetTrails: 'on', ...glassParams('untreated') },
  },
  'superhydrophobic-crosswind': {
    label: 'superhydrophobic glass in a crosswind',
    params: { rainRate: 10, carSpeed: 80, crosswind: 40, ...glassParams('superhydrophobic') },
  },
} as const satisfies Record<string, ScenePreset>;

export type ScenePresetName = keyof typeof SCENE_PRESETS;
