/**
 * `windshield-rain/record`: rendering a video or an image sequence through the windshield
 * frame-exact with ground truth (renderOffline), seen by the eye or by cameras behind the glass,
 * the writers of its ground-truth files (PNGs, drops.jsonl, COCO), and the canvas recorder. An entry of its
 * own, so a page that only shows the widget never loads the offline renderer.
 */
export {
  renderOffline,
  DEFAULT_MAX_GAP,
  MAX_SIMULATED_GAP,
  type OfflineRenderOptions,
  type OfflineProgress,
  type OfflineFrame,
  type OfflineResult,
  type DropRecord,
  type GroundTruth,
  type OfflineTimings,
} from './offline';
export { DEFAULT_SEQUENCE_FPS, type ImageSequence } from './frameSource';
export { instanceOf, cocoAnnotations, COCO_CATEGORIES, MAX_INSTANCE, type CocoAnnotation } from './instances';
export { CAMERA_PRESETS, resolveCamera, distortionMap, glassBlurPixels, type CameraModel, type CameraPresetName, type DistortionMap } from '../render/camera';
export { groundTruthPngs, dropsLine, frameStem, encodePngSamples, rgbPng } from './groundTruthFiles';
export { resolveScene, offlineFrameSize, type OfflineScene, type ResolvedScene } from './scene';
export { CanvasRecorder, downloadBlob, recordingSupport, type Recording, type RecordingStatus, type RecordOptions, type RecordFormat, type RecordCodec, type RecordMethod } from '../widget/recorder';
