/** The WebGL2 renderer of the windshield: reads the simulation, never writes it. */
export { WindshieldRenderer, type WindshieldRendererOptions } from './windshieldRenderer';
export { circleOfConfusion } from './focus';
export {
  DEBUG_VIEWS,
  DROP_PASSES,
  EYE_DISTANCE,
  LOOK_NAMES,
  LOOK_SPECS,
  Look,
  TONE_MAPPINGS,
  FOCUS_MODES,
  defaultWindshieldSettings,
  isLookName,
  usesHdr,
  validateLook,
  type DebugView,
  type ToneMapping,
  type FocusMode,
  type DropPass,
  type LookName,
  type LookResult,
  type LookSpec,
  type WindshieldSettings,
} from './settings';
export { followCanvasSize, type Resizable, type CanvasSizeOptions } from './canvasSize';
export type { BackgroundSource, WindshieldSim, WiperView, MistView, WetnessView } from './types';
export { MicroDropletMap, defaultMicroDropletUrl, loadMicroDropletTexture, type MicroDropletOptions } from './microDroplets';
export { DropBuffer, DROP_DATA_GLSL, DROP_QUAD_GLSL } from './dropBuffer';
export { DropNormalMap } from './dropNormalMap';
export { TrailMap, type TrailMapOptions } from './trailMap';
export { GlassComposite, LENS_GLSL, type LensUniforms } from './composite';
export { DropLenses } from './dropLenses';
export { LinearBackground } from './linearBackground';
export { WiperMesh } from './wiperMesh';
export { BackgroundBlur } from './backgroundBlur';
export { FullScreenTriangle } from './fullScreenTriangle';
export { GlassUniforms, GLASS_GLSL } from './glassUniforms';
export { RendererStateGuard } from './renderState';
export { fitFieldOfView, placeMountedCamera, placeWindshieldCamera, type CameraMount, type ViewOptions } from './view';
export {
  CAMERA_PRESETS,
  CAMERA_FIELDS,
  resolveCamera,
  cameraLook,
  cameraMount,
  distort,
  undistort,
  distortionMap,
  focalPixels,
  glassBlurPixels,
  hasDistortion,
  pinholeFov,
  remapNearest,
  type CameraModel,
  type CameraPresetName,
  type DistortionMap,
} from './camera';
export { LensDistortion } from './lensDistortion';
