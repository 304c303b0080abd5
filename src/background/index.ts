// Background sources the windshield refracts: the procedural road (default), video, webcam,
// image and canvas, a three.js scene of yours or any texture, and the switch that falls back to the road when one of them fails.
export type { BackgroundSource } from './types';
export type { ErrorHandler, LoadableSource } from './loadStatus';
export { RoadSceneSource, type RoadSceneOptions } from './roadScene';
export { ROAD_LIGHTINGS, type RoadLighting } from './road/layout';
export {
  VideoSource,
  WebcamSource,
  type MediaSourceOptions,
  type VideoSourceOptions,
  type WebcamSourceOptions,
} from './videoSource';
export { SceneSource, TextureSource, type SceneSourceOptions, type TextureSourceOptions } from './sceneSource';
export { CanvasSource, ImageSource, type CanvasSourceOptions, type ImageSourceOptions } from './imageSource';
export {
  createBackground,
  createSource,
  FallbackSwitch,
  type BackgroundKind,
  type BackgroundSpec,
  type CreateBackgroundOptions,
} from './fallback';
