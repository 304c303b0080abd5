/**
 * Named scenes. Every scene is the base scene (moderate rain at town speed on FAS-coated glass)
 * plus a few changes, so a scene (and a shared link) only spells out what differs.
 */
import { defaultParams, type SimParams } from '../sim';
import { glassParams } from './params';

/** The scene a page opens on: 8 mm/h rain, 60 km/h, FAS-coated glass, wiper off. */
export function baseSceneParams(): SimParams {
  return {
    ...defaultParams(),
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
