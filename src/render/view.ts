import type { PerspectiveCamera } from 'three';
import { surfaceFrame, surfacePoint, type GlassShape, type Vec3 } from '../sim/glass';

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
