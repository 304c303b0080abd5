/**
 * `windshield-rain/record`: rendering a video through the windshield frame-exact with ground truth
 * (renderOffline), the writers of its ground-truth files, and the canvas recorder. An entry of its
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
} from './offline';
export { groundTruthPngs, dropsLine, frameStem, encodePngSamples, rgbPng } from './groundTruthFiles';
export { resolveScene, offlineFrameSize, type OfflineScene, type ResolvedScene } from './scene';
export { CanvasRecorder, downloadBlob, recordingSupport, type Recording, type RecordingStatus, type RecordOptions, type RecordFormat, type RecordCodec, type RecordMethod } from '../widget/recorder';
