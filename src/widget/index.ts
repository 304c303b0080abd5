/** The embeddable windshield: <windshield-rain>, createWindshield() and the player they share. */
export { WindshieldRainElement, defineWindshieldElement, WINDSHIELD_TAG } from './element';
export { createWindshield, WindshieldController, backgroundFromUrl, presetParams, type WindshieldOptions } from './controller';
export { WindshieldPlayer, type PlayerOptions, type PlayerStats } from './player';
export { LOOK_SPECS, LOOK_NAMES, DEBUG_VIEWS, DROP_PASSES, validateLook, type LookName, type LookSpec } from '../render/settings';
export { SCENE_PRESETS, baseSceneParams, type ScenePreset, type ScenePresetName } from './presets';
export { glassParams, glassPresetOf, glassLabel, GLASS_LABELS } from './glassPresets';
export { bindGui, type GuiBinding, type GuiOptions } from './gui';
export { CanvasRecorder, recordingSupport, downloadBlob, type Recording, type RecordingStatus, type RecordOptions, type RecordFormat, type RecordCodec, type RecordMethod } from './recorder';
