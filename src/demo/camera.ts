/**
 * The demo's camera: the lens a visitor first sees the glass through. A longer lens than the
 * widest one that fills the view with glass ('fit', ≈ 48° vertical at 16:9): at 30° vertical a
 * 16:9 picture is about what a 24–27″ monitor subtends at arm's length (26–31°), so drops appear at
 * the angle a driver sees them from 50 cm (a 1.6 mm drop: 0.18°, ≈ 4 px at 1280 × 720). The
 * paper's 75° stays the renderer's default and the player's `fov: 75`.
 */
import { EYE_DISTANCE } from '../render/settings';

/** Vertical field of view of the demo, degrees. */
export const DEMO_FOV = 30;

/** Simulated seconds the demo rains on a fresh glass before its first frame (the player's `settle`): its steady state. */
export const DEMO_SETTLE = 20;

/**
 * Pixels a length on the glass centre covers on a screen `screenHeight` px tall through a camera
 * of vertical field of view `fov` (degrees) `distance` m behind the glass, looking at it square on.
 */
export function glassPixels(length: number, fov: number, screenHeight: number, distance = EYE_DISTANCE): number {
  return (length * screenHeight) / (2 * distance * Math.tan((fov * Math.PI) / 360));
}
