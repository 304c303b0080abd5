/**
 * A camera behind the glass, named as camera makers name it: focal length and sensor size (the
 * field of view), f-number and focus distance (the thin-lens blur of the drops on the glass a few
 * centimetres in front of it), Brown–Conrady distortion (k1, k2 radial, p1, p2 tangential, OpenCV's
 * convention), and where it is mounted. Pure arithmetic: the renderer's options and the distortion
 * map come out of it; the offline renderer draws with them.
 */
import type { CameraMount } from './view';
import type { WindshieldSettings } from './settings';

export interface CameraModel {
  /** Focal length, mm. */
  focalLength: number;
  /** f-number N: the aperture's diameter is focalLength / N. */
  fNumber: number;
  /** Distance the lens is focused at, m (a fixed-focus camera: its hyperfocal distance). */
  focusDistance: number;
  /** Sensor's active area, mm: its width spans the image's width (square pixels). */
  sensorWidth: number;
  sensorHeight: number;
  /** Lens to glass along the optical axis, m. */
  glassDistance: number;
  /** The optical axis above the horizontal, degrees (negative: down at the road). */
  pitch: number;
  /** Where the axis meets the glass: across from the centre line, m (a stereo rig's offsets), … */
  across: number;
  /** … and up the slope as a share of the glass's height (behind the mirror: near the top). */
  up: number;
  /** Radial distortion coefficients (k1 < 0: barrel). */
  k1: number;
  k2: number;
  /** Tangential (decentring) distortion coefficients. */
  p1: number;
  p2: number;
  /** Exposure time, s: drops that move are smeared over their way in it (a daylight exposure: milliseconds). */
  exposureTime: number;
}

export type CameraPresetName = 'dashcam' | 'adas';

/**
 * Two typical cameras. Both are fixed-focus lenses set at their hyperfocal distance f²/(N·c) for a
 * circle of confusion c of one pixel, so the road from a few metres to infinity is sharp and the
 * glass, centimetres away, is far out of focus.
 * - dashcam: a 1/2.8-inch 1080p sensor (2.9 µm pixels, 5.57 × 3.13 mm) behind a 3 mm f/1.8 wide
 *   lens with strong barrel distortion, 3 cm behind the glass by the mirror, aimed a little down.
 * - adas: a car's front camera, a 1/2.7-inch 1080p sensor (3 µm, 5.76 × 3.24 mm) behind a 6 mm f/1.6
 *   lens (52° across), little distortion, 2 cm behind the glass in its light shield.
 * Both expose for a few milliseconds (1/250 s and 1/500 s), as by day: a drop running at 1 m/s
 * smears over 4 and 2 mm of glass.
 */
export const CAMERA_PRESETS: Readonly<Record<CameraPresetName, Readonly<CameraModel>>> = {
  dashcam: { focalLength: 3, fNumber: 1.8, focusDistance: 1.7, sensorWidth: 5.57, sensorHeight: 3.13, glassDistance: 0.03, pitch: -4, across: 0, up: 0.85, k1: -0.28, k2: 0.07, p1: 0, p2: 0, exposureTime: 1 / 250 },
  adas: { focalLength: 6, fNumber: 1.6, focusDistance: 7.5, sensorWidth: 5.76, sensorHeight: 3.24, glassDistance: 0.02, pitch: -2, across: 0, up: 0.85, k1: -0.05, k2: 0.01, p1: 0, p2: 0, exposureTime: 1 / 500 },
};

/** The camera's names, in order, and each field's accepted range. */
export const CAMERA_FIELDS: Readonly<Record<keyof CameraModel, readonly [number, number]>> = {
  focalLength: [0.5, 500],
  fNumber: [0.7, 64],
  focusDistance: [1, 10000],
  sensorWidth: [0.5, 100],
  sensorHeight: [0.5, 100],
  glassDistance: [0.005, 2],
  pitch: [-60, 60],
  across: [-1, 1],
  up: [0, 1],
  k1: [-1, 1],
  k2: [-1, 1],
  p1: [-0.1, 0.1],
  p2: [-0.1, 0.1],
  exposureTime: [0, 0.1],
};

/**
 * A camera model from a preset name and/or changes on top of it (default the dashcam); a field that
 * is not a number in its range is reported through `warn` and the preset's kept.
 */
export function resolveCamera(given: Partial<CameraModel> & { preset?: string }, warn: (message: string) => void): CameraModel {
  let name = given.preset ?? 'dashcam';
  if (!(name in CAMERA_PRESETS)) {
    warn(`camera preset ${JSON.stringify(String(name)).slice(0, 40)} is not one of ${Object.keys(CAMERA_PRESETS).join(', ')}; using dashcam`);
    name = 'dashcam';
  }
  const model: CameraModel = { ...CAMERA_PRESETS[name as CameraPresetName] };
  for (const [field, [min, max]] of Object.entries(CAMERA_FIELDS) as [keyof CameraModel, readonly [number, number]][]) {
    const value = (given as Record<string, unknown>)[field];
    if (value === undefined) continue;
    if (typeof value === 'number' && value >= min && value <= max) model[field] = value;
    else warn(`camera.${field} ${String(value).slice(0, 40)} is not a number in [${min}, ${max}]; keeping ${model[field]}`);
  }
  return model;
}

/** Focal length over pixel pitch: the focal length in pixels of an image `width` pixels across. */
export function focalPixels(model: CameraModel, width: number): number {
  return (model.focalLength * width) / model.sensorWidth;
}

/** The mount the renderer places its camera at. */
export function cameraMount(model: CameraModel): CameraMount {
  return { distance: model.glassDistance, pitch: model.pitch, across: model.across, up: model.up };
}

/**
 * The look that makes the renderer's focus this lens's: focused on the road at the focus distance,
 * the aperture's diameter f/N; the drops on the glass are then blurred by the circle of confusion
 * A·|1/glass − 1/focus| (focus.ts).
 */
export function cameraLook(model: CameraModel): Pick<WindshieldSettings, 'focus' | 'aperture' | 'sceneDistance'> {
  return { focus: 'road', aperture: model.focalLength / model.fNumber, sceneDistance: model.focusDistance };
}

/**
 * The thin-lens circle of confusion on the sensor, in pixels (diameter), for a point on the glass
 * at the axis: c = A·f·|s_focus − s_glass| / (s_glass·(s_focus − f)), divided by the pixel pitch.
 */
export function glassBlurPixels(model: CameraModel, width: number): number {
  const f = model.focalLength / 1000;
  const a = f / model.fNumber;
  const c = (a * f * Math.abs(model.focusDistance - model.glassDistance)) / (model.glassDistance * (model.focusDistance - f));
  return c / (model.sensorWidth / 1000 / width);
}

/** Brown–Conrady: the distorted normalised image point of the ideal (pinhole) point (x, y), y up. */
export function distort(model: CameraModel, x: number, y: number, out: { x: number; y: number }): { x: number; y: number } {
  const r2 = x * x + y * y;
  const radial = 1 + model.k1 * r2 + model.k2 * r2 * r2;
  out.x = x * radial + 2 * model.p1 * x * y + model.p2 * (r2 + 2 * x * x);
  out.y = y * radial + model.p1 * (r2 + 2 * y * y) + 2 * model.p2 * x * y;
  return out;
}

/** The ideal point that distorts to (xd, yd), by fixed-point iteration (OpenCV's undistortPoints); false where it does not converge. */
export function undistort(model: CameraModel, xd: number, yd: number, out: { x: number; y: number }): boolean {
  let x = xd;
  let y = yd;
  const check = { x: 0, y: 0 };
  for (let i = 0; i < 40; i++) {
    const r2 = x * x + y * y;
    const radial = 1 + model.k1 * r2 + model.k2 * r2 * r2;
    if (!(radial > 0.05)) return false;
    const dx = 2 * model.p1 * x * y + model.p2 * (r2 + 2 * x * x);
    const dy = model.p1 * (r2 + 2 * y * y) + 2 * model.p2 * x * y;
    x = (xd - dx) / radial;
    y = (yd - dy) / radial;
  }
  out.x = x;
  out.y = y;
  distort(model, x, y, check);
  return Math.hypot(check.x - xd, check.y - yd) < 1e-6 && Number.isFinite(x) && Number.isFinite(y);
}

/** Whether the model distorts at all. */
export function hasDistortion(model: CameraModel): boolean {
  return model.k1 !== 0 || model.k2 !== 0 || model.p1 !== 0 || model.p2 !== 0;
}

/** The largest side the undistorted (pinhole) render may have, pixels. */
export const MAX_RENDER_SIDE = 4096;

export interface DistortionMap {
  /** The output (distorted) image, pixels. */
  width: number;
  height: number;
  /** The pinhole render the output samples: pixels (even), and its vertical field of view, degrees. */
  renderWidth: number;
  renderHeight: number;
  renderFov: number;
  /** Per output pixel (rows from the top), the render's pixel coordinates it shows (x right, y down, pixel centres at +0.5); NaN where nothing maps. */
  source: Float32Array;
}

/**
 * Where each pixel of a distorted `width` × `height` image comes from in a pinhole render of the
 * same focal length in pixels (so the centre keeps its resolution), sized to hold every pixel the
 * distorted image reaches (larger for barrel distortion, smaller for pincushion).
 */
export function distortionMap(model: CameraModel, width: number, height: number): DistortionMap {
  const f = focalPixels(model, width);
  const source = new Float32Array(2 * width * height);
  const ideal = { x: 0, y: 0 };
  let reachX = 0;
  let reachY = 0;
  for (let py = 0; py < height; py++) {
    for (let px = 0; px < width; px++) {
      const k = 2 * (py * width + px);
      if (undistort(model, (px + 0.5 - width / 2) / f, (height / 2 - py - 0.5) / f, ideal)) {
        source[k] = ideal.x * f;
        source[k + 1] = -ideal.y * f;
        reachX = Math.max(reachX, Math.abs(source[k]));
        reachY = Math.max(reachY, Math.abs(source[k + 1]));
      } else {
        source[k] = source[k + 1] = NaN;
      }
    }
  }
  // one scale for both sides (the render keeps the output's aspect, so the picture is not cropped
  // differently), with a pixel to spare for the bilinear fetch
  const scale = Math.max(reachX / (width / 2), reachY / (height / 2));
  const even = (half: number): number => Math.min(MAX_RENDER_SIDE, Math.max(16, 2 * Math.ceil(half + 1)));
  const renderWidth = even((scale * width) / 2);
  const renderHeight = even((scale * height) / 2);
  for (let k = 0; k < source.length; k += 2) {
    source[k] += renderWidth / 2;
    source[k + 1] += renderHeight / 2;
  }
  const renderFov = (2 * Math.atan(renderHeight / 2 / f) * 180) / Math.PI;
  return { width, height, renderWidth, renderHeight, renderFov, source };
}

/** Vertical field of view, degrees, of the camera's pinhole image `width` × `height` pixels. */
export function pinholeFov(model: CameraModel, width: number, height: number): number {
  return (2 * Math.atan(height / 2 / focalPixels(model, width)) * 180) / Math.PI;
}

/** Samples `image` (renderWidth × renderHeight × `channels`, rows from the top) at the map's pixels, nearest: ground truth that must not mix values (ids, masks). */
export function remapNearest<T extends Uint8Array | Uint16Array | Float32Array>(map: DistortionMap, image: T, channels: number): T {
  const out = new (image.constructor as new (n: number) => T)(map.width * map.height * channels);
  const { renderWidth, renderHeight, source } = map;
  for (let p = 0; p < map.width * map.height; p++) {
    const sx = Math.floor(source[2 * p]);
    const sy = Math.floor(source[2 * p + 1]);
    if (!(sx >= 0 && sy >= 0 && sx < renderWidth && sy < renderHeight)) continue;
    const s = (sy * renderWidth + sx) * channels;
    for (let c = 0; c < channels; c++) out[p * channels + c] = image[s + c];
  }
  return out;
}
