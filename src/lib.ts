/**
 * windshield-rain, the library: the <windshield-rain> element (registered on import in a browser),
 * createWindshield(), the headless simulation and the WebGL2 renderer.
 */
import { defineWindshieldElement } from './widget/element';

export * from './widget';
export * from './sim';
export { WindshieldRenderer, defaultWindshieldSettings, followCanvasSize, type WindshieldSettings, type WindshieldRendererOptions, type DropPass, type DebugView, type WindshieldSim } from './render';
export {
  RoadSceneSource,
  VideoSource,
  WebcamSource,
  ImageSource,
  CanvasSource,
  SceneSource,
  TextureSource,
  type SceneSourceOptions,
  type TextureSourceOptions,
  createBackground,
  FallbackSwitch,
  type BackgroundSource,
  type BackgroundSpec,
  type BackgroundKind,
} from './background';

defineWindshieldElement();
