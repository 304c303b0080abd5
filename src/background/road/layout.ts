// Scene layout, m. x grows to the right, the car drives towards −z, y is up; the road surface is
// y = 0. A divided two-lane carriageway: guard rail and lamp posts on the median (left), a wide
// shoulder, delineator posts, utility poles and woods on the right.
export const EYE_HEIGHT = 1.2;
export const EYE_X = 1.4; // driver sits left of the right lane's centre (1.8)
export const PITCH_DEGREES = -2.5;
export const DEFAULT_FOV = 40;
export const DEFAULT_FOG_DENSITY = 0.0075;
export const VISIBLE_DISTANCE = 280; // beyond this the fog has swallowed everything
export const SKY_RADIUS = 500;
// uTravel is wrapped to this, a multiple of every pattern period in ground.frag (18, 4, 24, 6 m)
export const TRAVEL_WRAP = 3600;
// The carriageway's edges (ground.frag ASPHALT_LEFT, ASPHALT_RIGHT) and the ground's extent across, m.
export const ASPHALT_LEFT = -4.7;
export const ASPHALT_RIGHT = 6.1;
export const GROUND_HALF_WIDTH = 400;
// The ground's noise texture covers NOISE_WIDTH × NOISE_LENGTH m of road and tiles (ground.frag).
export const NOISE_WIDTH = 8;
export const NOISE_LENGTH = 24;
// Length of road whose repeated roadside objects are baked into one mesh, m.
export const CHUNK_LENGTH = 30;

// Palette (sRGB hex, converted to linear by Color).
export const SKY_ZENITH = '#6f767f';
export const SKY_HORIZON = '#a9aeb3';
export const AMBIENT = '#8e959c';

// The overcast daylight. The lights are never added to the scene: the materials are lit from them
// by hand (road/flat.vert, the hills' colour).
export const HEMISPHERE = { sky: '#b7bec6', ground: '#2e3129', intensity: 2.2 };
export const DAYLIGHT = { colour: '#c9ced4', intensity: 0.7, position: [-30, 60, -40] as const };

/** A car ahead, driving at our speed; it drifts a little in its lane as a function of distance. */
export interface Car {
  x: number;
  z: number;
  phase: number;
  scaleY: number;
}

export const CARS: readonly Car[] = [
  { x: 1.8, z: -24, phase: 0, scaleY: 1 },
  { x: -1.7, z: -52, phase: 2.1, scaleY: 1.25 },
  { x: -1.9, z: -118, phase: 4.3, scaleY: 1 },
];
export const CAR_COLOURS = ['#5a5f66', '#2b3038', '#7a2a26'];
/** Two tail lamps per car. */
export const LIGHT_COUNT = 2 * CARS.length;
/** A car's tail lamps: half their spacing, height above the ground (× the car's scaleY), how far behind the car's centre, m. */
export const TAIL_LAMP = { halfSpacing: 0.66, height: 0.88, behind: 2.22 };
/** How far a car ahead drifts from its place, m, across (period 41 m of travel) and along (97 m). */
export const CAR_DRIFT = { across: 0.15, along: 2.5 };
