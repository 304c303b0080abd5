import type { PerspectiveCamera } from 'three';
import { surfaceFrame, surfacePoint, type GlassShape, type Vec3 } from '../sim/formulas/glass';

export interface ViewOptions {
  /** Vertical field of view, degrees. Default 75 (the paper's camera, §4.5). */
  fov?: number;
  /** Eye distance from the glass centre along its inward normal, m. Default 0.5. */
  distance?: number;
}

const centre: Vec3 = { x: 0, y: 0, z: 0 };
const tangentU: Vec3 = { x: 0, y: 0, z: 0 };
const tangentV: Vec3 = { x: 0, y: 0, z: 0 };
const normal: Vec3 = { x: 0, y: 0, z: 0 };

/**
 * The paper's view (§4.5): the eye `distance` behind the middle of the glass along its inward
 * normal, looking out through it at the glass centre (forward, −z, and up the tilt), world y up.
 */
export function placeWindshieldCamera(camera: PerspectiveCamera, glass: GlassShape, distance: number): void {
  surfacePoint(glass, 0, 0.5 * glass.height, centre);
  surfaceFrame(glass, 0, tangentU, tangentV, normal);
  camera.position.set(centre.x - distance * normal.x, centre.y - distance * normal.y, centre.z - distance * normal.z);
  camera.up.set(0, 1, 0);
  camera.lookAt(centre.x, centre.y, centre.z);
  camera.updateMatrixWorld();
}

/**
 * The "fit" view: the widest vertical field of view, degrees, in which the glass still fills the
 * picture, leaving 10 % of it beyond each edge across and up the slope, for an eye `distance`
 * behind its centre and a picture of `aspect` (width / height).
 */
export function fitFieldOfView(glass: GlassShape, aspect: number, distance = 0.5): number {
  const up = (0.9 * 0.5 * glass.height) / distance;
  const across = (0.9 * 0.5 * glass.width) / distance / Math.max(aspect, 1e-6);
  return (2 * Math.atan(Math.min(up, across)) * 180) / Math.PI;
}

/** Where a camera behind the glass sits and looks (a dashcam, a car's front camera). */
export interface CameraMount {
  /** Lens to glass along the optical axis, m (a few centimetres for a dashcam). */
  distance: number;
  /** The optical axis above the horizontal, degrees (0: level, at the road ahead). */
  pitch: number;
  /** Where the axis meets the glass: across from the centre line, m … */
  across: number;
  /** … and up the slope, as a share of the glass's height (0 bottom, 1 top). */
  up: number;
}

const aim: Vec3 = { x: 0, y: 0, z: 0 };

/**
 * A camera mounted behind the glass: its optical axis pitched `mount.pitch` from the horizontal
 * (forward is −z, world y up), meeting the glass at (across, up·height) `mount.distance` from the
 * lens. Unlike the eye it does not look at the glass square on: the glass is met at its tilt.
 */
export function placeMountedCamera(camera: PerspectiveCamera, glass: GlassShape, mount: CameraMount): void {
  surfacePoint(glass, mount.across, mount.up * glass.height, aim);
  const pitch = (mount.pitch * Math.PI) / 180;
  const ax = 0;
  const ay = Math.sin(pitch);
  const az = -Math.cos(pitch);
  camera.position.set(aim.x - mount.distance * ax, aim.y - mount.distance * ay, aim.z - mount.distance * az);
  camera.up.set(0, 1, 0);
  camera.lookAt(aim.x, aim.y, aim.z);
  camera.near = Math.min(0.01, mount.distance / 4);
  camera.updateProjectionMatrix();
  camera.updateMatrixWorld();
}
