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
/**
 * The spray behind a car (road/spray.frag): camera-facing sheets `behind` m behind its rear
 * bumper, `width` × `height` m, each weighing `weight` of the peak opacity. The peak is `peak` at
 * `fullSpeed` m/s and above (growing as the speed squared below it) on a road whose film has
 * built up: 1 − exp(−rain rate / filmRate mm/h). At night the tail lamps light it, `nightGlow` × their radiance.
 */
export const SPRAY = {
  sheets: [
    { behind: 0.2, width: 2.4, height: 1.0, weight: 0.6 },
    { behind: 1.4, width: 3.0, height: 1.5, weight: 0.5 },
    { behind: 3.0, width: 3.8, height: 2.1, weight: 0.4 },
    { behind: 5.5, width: 4.8, height: 2.8, weight: 0.3 },
  ],
  peak: 0.85,
  fullSpeed: 25,
  filmRate: 3,
  nightGlow: 0.04,
} as const;
/**
 * The falling rain (road/rain.ts): in each box of air from `near` to `far` m ahead, `streaks`
 * instanced streaks of the drops over `minDiameter` mm (none nearer than 2.5 m: the air over the
 * bonnet carries the drops there up over the car), seen over an `exposure` of 1/60 s (a video
 * frame's). A streak stands for at most `perStreak` drops. By day a drop shows `skyFraction` of
 * the horizon's radiance (a drop refracts the sky over it); at night our own low beams light it,
 * `headlight` the radiance of a drop lit 1 m ahead.
 */
export const FALLING_RAIN = {
  boxes: [
    { near: 2.5, far: 5, streaks: 800 },
    { near: 5, far: 14, streaks: 1000 },
  ],
  minDiameter: 0.5,
  exposure: 1 / 60,
  perStreak: 24,
  skyFraction: 0.9,
  headlight: [6, 5.6, 5] as const,
} as const;
/** How far a car ahead drifts from its place, m, across (period 41 m of travel) and along (97 m). */
export const CAR_DRIFT = { across: 0.15, along: 2.5 };

/** The road by day (overcast, 8-bit) or by night (street lamps and car lights above 1, half-float). */
export type RoadLighting = 'day' | 'night';
export const ROAD_LIGHTINGS: readonly RoadLighting[] = ['day', 'night'];

// The night palette: linear RGB, values above 1 for what emits light. A lamp's sodium-white head
// is ~60× the white of the day picture, so that it stays a light after the drops, fog and bloom
// share it out.
/** Night sky: a near-black zenith, the horizon lit orange by the town's lamps in the rain clouds. */
export const NIGHT_SKY = { zenith: [0.0025, 0.003, 0.0045], horizon: [0.011, 0.008, 0.006] } as const;
/** Faint sky light on the roadside (hemisphere, × 1/π in flat.vert) and the lamps' light from above (the directional term). */
export const NIGHT_HEMISPHERE = { sky: [0.012, 0.012, 0.015], ground: [0.004, 0.0035, 0.003] } as const;
export const NIGHT_LAMPLIGHT = { colour: [1.0, 0.72, 0.42], intensity: 0.12, position: [8, 60, 2] as const };
/** Ambient light of the ground (ground.frag uAmbient) at night. */
export const NIGHT_AMBIENT = [0.02, 0.019, 0.018] as const;
/**
 * The street lamps on the median (lampPost(), every LAMP_PERIOD m): the head under the arm's end,
 * relative to the post (x, height, m), its emitted radiance (linear), and the illuminance it puts on
 * the road straight below it (ground.frag: E = E0 · h³ / r³, a point source's inverse square and cosine).
 */
export const STREET_LAMP = { x: -5.9, headX: 3.4, headHeight: 9.6, radiance: [60, 44, 26], groundIlluminance: 0.8 } as const;
export const LAMP_PERIOD = 60;
/** Tail lamps at night: radiance of the lamp, of its halo and of its streak on the wet road (linear, red). */
export const NIGHT_TAIL_LAMP = { radiance: [24, 0.9, 0.35], halo: 0.8, streak: 3 } as const;
/**
 * Oncoming cars on the far carriageway, beyond the median's guard rail (their headlights just
 * clear it from the driver's eye): lanes x (m), headlight height and half spacing (m), how far
 * apart the cars come (m), the headlights' radiance (linear) and their halos'. They pass at twice
 * our speed.
 */
export const ONCOMING = { lanes: [-12, -15.5], height: 0.72, halfSpacing: 0.7, period: 150, count: 4, radiance: [40, 40, 36], halo: 2.5 } as const;
