/**
 * `windshield-rain`: the API, without side effects (importing it registers nothing; import
 * `windshield-rain/element` for the tag, or call defineWindshieldElement()). The headless
 * simulation alone is `windshield-rain/sim`.
 */
export * from './sim';
export {
  createWindshield,
  WindshieldController,
  presetParams,
  backgroundFromUrl,
  type WindshieldOptions,
  type WindshieldValues,
  type WindshieldValueName,
  type BackgroundChoice,
} from '../widget/controller';
export { WindshieldRainElement, defineWindshieldElement, WINDSHIELD_TAG } from '../widget/element';
export { type WindshieldPlayer, type PlayerOptions, type PlayerStats } from '../widget/player';
export { LOOK_SPECS, LOOK_NAMES, DEBUG_VIEWS, DROP_PASSES, TONE_MAPPINGS, FOCUS_MODES, type Look, type LookName, type LookSpec, type ToneMapping, type FocusMode } from '../render/settings';
export { CanvasRecorder, downloadBlob, recordingSupport, type Recording, type RecordingStatus, type RecordOptions, type RecordFormat, type RecordCodec, type RecordMethod } from '../widget/recorder';
export { SCENE_PRESETS, SCENE_LOOK_NAMES, type ScenePreset, type ScenePresetName, type SceneLookName } from '../widget/presets';
export {
  WindshieldRenderer,
  defaultWindshieldSettings,
  followCanvasSize,
  placeWindshieldCamera,
  placeMountedCamera,
  fitFieldOfView,
  CAMERA_PRESETS,
  resolveCamera,
  cameraLook,
  cameraMount,
  glassBlurPixels,
  distort,
  undistort,
  type CameraModel,
  type CameraPresetName,
  type CameraMount,
  type WindshieldSettings,
  type WindshieldRendererOptions,
  type DropPass,
  type DebugView,
  type WindshieldSim,
  type WiperView,
  type MistView,
  type MicroDropletOptions,
  type Resizable,
  type CanvasSizeOptions,
  type ViewOptions,
} from '../render';
export {
  RoadSceneSource,
  VideoSource,
  WebcamSource,
  ImageSource,
  CanvasSource,
  SceneSource,
  TextureSource,
  createBackground,
  FallbackSwitch,
  type BackgroundSource,
  type BackgroundSpec,
  type BackgroundKind,
  type CreateBackgroundOptions,
  type ErrorHandler,
  type LoadableSource,
  type RoadSceneOptions,
  type RoadLighting,
  type MediaSourceOptions,
  type VideoSourceOptions,
  type WebcamSourceOptions,
  type SceneSourceOptions,
  type TextureSourceOptions,
  type CanvasSourceOptions,
  type ImageSourceOptions,
} from '../background';
export type { LoadStatus } from '../background/loadStatus';
export type { WindshieldRainAttributes, WindshieldRainOwnAttributes, WindshieldRainProps } from './jsx';

