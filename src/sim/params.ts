/**
 * The one flat parameter object of the simulation, its documented defaults and units, the glass
 * presets of docs/physics.md, and validation. Parameters are in the units a user thinks in (km/h, mm/h,
 * degrees, mm); the simulation converts them to SI once when they change, never per step.
 */
import { describeValue } from './describe';

export type DropShape = 'hemisphere' | 'cap';
export const DROP_SHAPES: readonly DropShape[] = ['hemisphere', 'cap'];

export type WiperMode = 'off' | 'intermittent' | 'low' | 'high';

/** A mechanism beyond the paper: 'off' reproduces the paper's model exactly. */
export type Switch = 'off' | 'on';
export const SWITCHES: readonly Switch[] = ['off', 'on'];
export type AirflowModelName = 'uniform' | 'windshield';
export const AIRFLOW_MODELS: readonly AirflowModelName[] = ['uniform', 'windshield'];
export const WIPER_MODES: readonly WiperMode[] = ['off', 'intermittent', 'low', 'high'];

export interface SimParams {
  /** Seed of the random stream (rain positions and sizes). Integer ≥ 0. */
  seed: number;
  /** Fixed simulation time step, s. */
  timeStep: number;
  /** Most fixed steps one `update()` may take; the rest of a long frame is dropped. */
  maxSubsteps: number;
  /** Frame deltas above this are clamped (the tab was hidden), s. */
  maxFrameDelta: number;
  /** Simulated seconds per real second. */
  timeScale: number;

  /** Windshield tilt from horizontal, degrees. */
  tilt: number;
  /** Glass width (arc length across), m. */
  glassWidth: number;
  /** Glass height (length along the slope), m. */
  glassHeight: number;
  /** Horizontal curvature radius, m; 0 means flat glass. */
  curvatureRadius: number;

  /** Advancing contact angle θ_a, degrees. */
  advancingAngle: number;
  /** Receding contact angle θ_r, degrees (≤ θ_a). */
  recedingAngle: number;
  /**
   * Drop shape: the paper's hemisphere, or a spherical cap at the static contact angle
   * (θ_a + θ_r)/2 — needed for hydrophilic glass, where drops spread flat and wide.
   */
  dropShape: DropShape;
  /** k of the retention force F = k γ w (cos θ_r − cos θ_a) (π/4: Carré & Shanahan). */
  retentionCoefficient: number;
  /** c_roll of the rolling resistance F = c_roll μ_w |v| R, dimensionless. */
  rollingCoefficient: number;
  /** Standard deviation of θ_a and θ_r over the glass (contactField.ts), degrees; 0 = uniform. */
  contactAngleSpread: number;
  /** Correlation length of the contact-angle field, mm. */
  contactCorrelationLength: number;
  /** Moving drops wet glass whose receding angle is below wetRecedingLimit (wetness.ts). */
  wetTrails: Switch;
  /** Receding angle below which a moving drop leaves a wet film, degrees. */
  wetRecedingLimit: number;
  /** Drying time τ of the wet film, s. */
  wetDryingTime: number;
  /** Retention on fully wet glass over that on dry glass. */
  wetRetention: number;
  /** Drops leave the glass when the normal force would turn negative. */
  detachment: Switch;
  /** Running drops form a corner, then a cusp that sheds pearls, above the critical capillary number (pearling.ts). */
  pearling: Switch;
  /** ln(L/λ) of the Cox–Voinov law: drop size over the microscopic slip length; sets Ca_c = g(θ_r) / ln(L/λ). */
  pearlingLogRatio: number;
  /** Width of the cusp's tail at high speed over the drop's width, β (pearls about β of the drop's width). */
  pearlingTailWidth: number;

  /** Car speed, km/h; the air flows up the glass (hood → roof) at this speed × airflowFactor. */
  carSpeed: number;
  /** Crosswind across the glass (+ = towards +u, the driver's right), km/h. */
  crosswind: number;
  /** Air speed over the glass relative to the car speed (1 = free stream). */
  airflowFactor: number;
  /** Boundary-layer height δ, mm. */
  boundaryLayerHeight: number;
  /** Boundary-layer profile exponent n in V' = V (y/δ)^n (paper: 1/2; turbulent: 1/7). */
  boundaryLayerExponent: number;
  /** 'uniform' (the paper) or 'windshield': stagnation at the cowl, speed-up to the roof, spill to the pillars (airflow.ts). */
  airflowModel: AirflowModelName;
  /** Windshield airflow: speed at the top edge over the free stream. */
  roofSpeedup: number;
  /** Windshield airflow: sideways over upward air speed at the side edges. */
  pillarSpill: number;
  /** Gusts: standard deviation of each air-velocity component over the free-stream speed (turbulence.ts). */
  turbulenceIntensity: number;
  /** Gusts: length scale L, m. */
  turbulenceLength: number;

  /** Rain rate, mm/h (0 = dry). */
  rainRate: number;
  /** Smallest raindrop diameter sampled, mm. */
  dropDiameterMin: number;
  /** Largest raindrop diameter sampled, mm. */
  dropDiameterMax: number;
  /** Impacts below this diameter feed the micro-droplet (mist) layer instead of particles, mm. */
  mistDiameter: number;
  /** Impacts above the splashing threshold put part of their volume into the mist (splash.ts). */
  splash: Switch;
  /** Splashing threshold β_c of Riboux & Gordillo's lift parameter on dry smooth glass (0.14; splash.ts). */
  splashThreshold: number;
  /** Distance to the vehicle ahead, m; 0 = no traffic (no spray; spray.ts). */
  trafficDistance: number;
  /** Frontal area of the vehicle ahead, m² (car about 2.5, truck about 10). */
  trafficVehicleArea: number;
  /** Depth of the water film on the road that the traffic ahead throws up, mm. */
  roadFilmDepth: number;
  /** Relative humidity of the air once the rain has stopped (0–1; 1: nothing evaporates); while it rains the air is saturated (evaporate.ts). */
  humidity: number;

  /** Wiper mode. */
  wiperMode: WiperMode;
  /** Pause between strokes in intermittent mode, s. */
  wiperInterval: number;
  /** Wiper pivot, across the glass (u), m. */
  wiperPivotU: number;
  /** Wiper pivot, along the slope from the bottom edge (v), m (negative: below the glass). */
  wiperPivotV: number;
  /** Distance from the pivot to the blade's inner end, m. */
  wiperInnerRadius: number;
  /** Blade length, m. */
  wiperLength: number;
  /** Sweep angle of a stroke, degrees. */
  wiperSweep: number;
  /** Parked blade angle measured from +u (across the glass), degrees. */
  wiperParkAngle: number;

  /** Drop elongation per unit speed for rendering (fig. 12): stretch = 1 + this × |v|, s/m. */
  stretchPerSpeed: number;
  /** Cap on the elongation factor. */
  maxStretch: number;
}

export type ParamName = keyof SimParams;

export interface NumberSpec {
  kind: 'number';
  default: number;
  min: number;
  max: number;
  /** Unit as shown to a user, '' for dimensionless. */
  unit: string;
  /** Integer-valued. */
  integer?: boolean;
  group: 'simulation' | 'glass' | 'air' | 'rain' | 'wiper' | 'look';
  description: string;
}
export interface ChoiceSpec {
  kind: 'choice';
  default: string;
  options: readonly string[];
  unit: '';
  group: NumberSpec['group'];
  description: string;
}
export type ParamSpec = NumberSpec | ChoiceSpec;

const n = (
  group: NumberSpec['group'],
  def: number,
  min: number,
  max: number,
  unit: string,
  description: string,
  integer = false,
): NumberSpec => ({ kind: 'number', default: def, min, max, unit, group, description, integer });

/** Every parameter: default, range, unit, group and meaning. The README table is this table. */
export const PARAM_SPECS: { readonly [K in ParamName]: SimParams[K] extends number ? NumberSpec : ChoiceSpec } = {
  seed: n('simulation', 1, 0, 2 ** 32 - 1, '', 'random seed (rain sizes and positions)', true),
  timeStep: n('simulation', 1 / 240, 1 / 2000, 1 / 30, 's', 'fixed simulation time step'),
  maxSubsteps: n('simulation', 24, 1, 240, '', 'most fixed steps per update(); the rest of a long frame is dropped', true),
  maxFrameDelta: n('simulation', 0.1, 0.001, 1, 's', 'frame deltas above this are clamped'),
  timeScale: n('simulation', 1, 0, 10, '', 'simulated seconds per real second'),

  tilt: n('glass', 45, 0, 90, '°', 'windshield tilt from horizontal'),
  glassWidth: n('glass', 1, 0.05, 5, 'm', 'glass width (arc length across)'),
  glassHeight: n('glass', 0.5, 0.05, 5, 'm', 'glass height along the slope'),
  curvatureRadius: n('glass', 5, 0, 1000, 'm', 'horizontal curvature radius (0 = flat); at least width/π'),

  advancingAngle: n('glass', 105, 0, 180, '°', 'advancing contact angle θ_a'),
  recedingAngle: n('glass', 90, 0, 180, '°', 'receding contact angle θ_r (≤ θ_a)'),
  dropShape: { kind: 'choice', default: 'hemisphere', options: DROP_SHAPES, unit: '', group: 'glass', description: 'drop shape: hemisphere (paper) or spherical cap at the static angle (θ_a+θ_r)/2' },
  retentionCoefficient: n('glass', Math.PI / 4, 0, 2, '', 'k in F_ret = k γ 2R (cos θ_r − cos θ_a)'),
  rollingCoefficient: n('glass', 100, 0, 10000, '', 'c_roll in F_vis = c_roll μ_w v R (v the drop speed, R its height)'),
  contactAngleSpread: n('glass', 0, 0, 20, '°', 'std of θ_a and θ_r over the glass (0 = uniform, the paper; about 3° on a real coating)'),
  contactCorrelationLength: n('glass', 5, 0.5, 100, 'mm', 'correlation length of the contact-angle field (coating patches, about a drop size)'),
  wetTrails: { kind: 'choice', default: 'off', options: SWITCHES, unit: '', group: 'glass', description: 'moving drops leave a wet film on hydrophilic glass that later drops follow' },
  wetRecedingLimit: n('glass', 30, 0, 180, '°', 'a moving drop leaves a film where θ_r is below this (untreated glass 5–20°, coatings ≥ 70°)'),
  wetDryingTime: n('glass', 30, 0.1, 3600, 's', 'drying time τ of the film: wetness exp(−t/τ)'),
  wetRetention: n('glass', 0.2, 0, 1, '', 'retention on fully wet glass / on dry glass'),
  detachment: { kind: 'choice', default: 'off', options: SWITCHES, unit: '', group: 'glass', description: 'drops leave the convex glass when the outward pull beats their adhesion 2π R_c γ sin θ_r' },
  pearling: { kind: 'choice', default: 'off', options: SWITCHES, unit: '', group: 'glass', description: 'running drops form a rear corner, then a cusp that sheds pearls, above the critical capillary number' },
  pearlingLogRatio: n('glass', 13.8, 1, 30, '', 'pearling: ln(L/λ) of the Cox–Voinov law (drop size / slip length); Ca_c = g(θ_r) / ln(L/λ)'),
  pearlingTailWidth: n('glass', 0.1, 0, 1, '', 'pearling: tail width at high speed / drop width, β (pearls about a tenth of the drop)'),

  carSpeed: n('air', 0, 0, 400, 'km/h', 'car speed; air flows up the glass'),
  crosswind: n('air', 0, -200, 200, 'km/h', 'crosswind across the glass (+ = to the right)'),
  airflowFactor: n('air', 1, 0, 2, '', 'air speed over the glass / car speed'),
  boundaryLayerHeight: n('air', 2.5, 0.01, 100, 'mm', 'boundary-layer height δ'),
  boundaryLayerExponent: n('air', 0.5, 0, 2, '', 'profile exponent n in V′ = V (y/δ)^n'),
  airflowModel: { kind: 'choice', default: 'uniform', options: AIRFLOW_MODELS, unit: '', group: 'air', description: 'air over the glass: uniform (paper) or windshield (stagnation at the cowl, speed-up to the roof, spill to the pillars)' },
  roofSpeedup: n('air', 1.2, 0.1, 3, '', 'windshield airflow: speed at the top edge / free stream'),
  pillarSpill: n('air', 0.3, 0, 2, '', 'windshield airflow: sideways / upward air speed at the side edges'),
  turbulenceIntensity: n('air', 0, 0, 1, '', 'gusts: std of each air-velocity component / free stream (0 = steady; on-road 0.02–0.1)'),
  turbulenceLength: n('air', 2, 0.2, 100, 'm', 'gusts: length scale L (on-road 1–10 m)'),

  rainRate: n('rain', 0, 0, 500, 'mm/h', 'rain rate (Marshall–Palmer)'),
  dropDiameterMin: n('rain', 0.1, 0.01, 10, 'mm', 'smallest raindrop diameter sampled'),
  dropDiameterMax: n('rain', 6, 0.02, 10, 'mm', 'largest raindrop diameter sampled'),
  mistDiameter: n('rain', 1, 0, 10, 'mm', 'impacts below this diameter go to the micro-droplet layer'),
  splash: { kind: 'choice', default: 'off', options: SWITCHES, unit: '', group: 'rain', description: 'impacts above the splashing threshold put 20–80 % of their volume into the mist' },
  splashThreshold: n('rain', 0.14, 0.01, 1, '', "splashing threshold β_c of Riboux & Gordillo's lift parameter on dry smooth glass (wetted glass: Cossali et al.)"),
  trafficDistance: n('rain', 0, 0, 1000, 'm', 'spray: distance to the vehicle ahead (0 = no traffic, no spray)'),
  trafficVehicleArea: n('rain', 2.5, 0.5, 20, 'm²', 'spray: frontal area of the vehicle ahead (car about 2.5, truck about 10)'),
  roadFilmDepth: n('rain', 0.5, 0, 5, 'mm', 'spray: depth of the water film on the road'),
  humidity: n('rain', 1, 0, 1, '', 'relative humidity once the rain stops: drops evaporate, small ones first (1 = none, the paper; saturated while it rains)'),

  wiperMode: { kind: 'choice', default: 'off', options: WIPER_MODES, unit: '', group: 'wiper', description: 'wiper mode' },
  wiperInterval: n('wiper', 4, 0, 60, 's', 'pause between strokes in intermittent mode'),
  wiperPivotU: n('wiper', 0, -5, 5, 'm', 'pivot across the glass (u)'),
  wiperPivotV: n('wiper', -0.05, -5, 5, 'm', 'pivot along the slope from the bottom edge (v)'),
  wiperInnerRadius: n('wiper', 0.05, 0, 5, 'm', 'pivot to the blade’s inner end'),
  wiperLength: n('wiper', 0.5, 0.01, 5, 'm', 'blade length'),
  wiperSweep: n('wiper', 150, 1, 180, '°', 'sweep angle of a stroke'),
  wiperParkAngle: n('wiper', 15, -180, 180, '°', 'parked blade angle from +u'),

  stretchPerSpeed: n('look', 0.5, 0, 100, 's/m', 'drop elongation per unit speed (fig. 12)'),
  maxStretch: n('look', 3, 1, 20, '', 'cap on the elongation factor'),
};

export const PARAM_NAMES = Object.keys(PARAM_SPECS) as ParamName[];

/** A fresh parameter object holding every default. */
export function defaultParams(): SimParams {
  const p = {} as Record<string, unknown>;
  for (const name of PARAM_NAMES) p[name] = PARAM_SPECS[name].default;
  return p as unknown as SimParams;
}

/** Glass presets (docs/physics.md): typical advancing / receding contact angles, degrees. */
export interface GlassPreset {
  label: string;
  advancingAngle: number;
  recedingAngle: number;
}
export const GLASS_PRESETS = {
  untreated: { label: 'clean untreated glass', advancingAngle: 40, recedingAngle: 8 },
  silicone: { label: 'silicone repellent coating', advancingAngle: 105, recedingAngle: 80 },
  fas: { label: 'fluoroalkylsilane (FAS) coating', advancingAngle: 115, recedingAngle: 95 },
  ods: { label: 'ODS monolayer (the experiment)', advancingAngle: 105, recedingAngle: 90 },
  superhydrophobic: { label: 'superhydrophobic coating', advancingAngle: 155, recedingAngle: 148 },
} as const satisfies Record<string, GlassPreset>;
export type GlassPresetName = keyof typeof GLASS_PRESETS;

/**
 * The mechanisms beyond the paper at typical values for a coated windshield on the road: a
 * contact-angle spread of 3° (coatings vary by a few degrees over a glass), the windshield
 * airflow, 5 % gusts (on-road turbulence), splashing, wet trails (on untreated glass),
 * detachment, pearling, and air at 75 % humidity once the rain stops (drops evaporate).
 * `createSimulation({ ...REAL_GLASS })` opts in; the defaults stay the paper's model.
 */
export const REAL_GLASS: Readonly<Partial<SimParams>> = {
  contactAngleSpread: 3,
  airflowModel: 'windshield',
  turbulenceIntensity: 0.05,
  splash: 'on',
  wetTrails: 'on',
  detachment: 'on',
  pearling: 'on',
  humidity: 0.75,
};

export type ValidationResult = { ok: true } | { ok: false; message: string };

/** The one way every layer shows a bad value (./describe). */
export { describeValue };

/** Checks one value against its spec (not cross-parameter rules). */
export function validateParam(name: string, value: unknown): ValidationResult {
  if (!Object.prototype.hasOwnProperty.call(PARAM_SPECS, name)) {
    return { ok: false, message: `unknown parameter ${describeValue(name)}` }; // quoted, and clipped like any long text
  }
  const spec = PARAM_SPECS[name as ParamName] as ParamSpec;
  if (spec.kind === 'choice') {
    if (typeof value !== 'string' || !spec.options.includes(value)) {
      return {
        ok: false,
        message: `${name}: ${describeValue(value)} is not one of ${spec.options.join(', ')}`,
      };
    }
    return { ok: true };
  }
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    const what = typeof value === 'string' ? 'is a string, not a number' : 'is not a finite number';
    return { ok: false, message: `${name}: ${describeValue(value)} ${what}` };
  }
  if (value < spec.min || value > spec.max) {
    const unit = spec.unit ? ` ${spec.unit}` : '';
    return { ok: false, message: `${name}: ${value}${unit} is outside [${spec.min}, ${spec.max}]${unit}` };
  }
  if (spec.integer && !Number.isInteger(value)) {
    return { ok: false, message: `${name}: ${value} is not an integer` };
  }
  return { ok: true };
}

/** Cross-parameter rules, checked on the whole candidate object. */
export function validateParams(p: SimParams): ValidationResult {
  for (const name of PARAM_NAMES) {
    const r = validateParam(name, p[name]);
    if (!r.ok) return r;
  }
  if (p.recedingAngle > p.advancingAngle) {
    return { ok: false, message: `recedingAngle (${p.recedingAngle}°) must not exceed advancingAngle (${p.advancingAngle}°)` };
  }
  if (p.dropDiameterMin >= p.dropDiameterMax) {
    return { ok: false, message: `dropDiameterMin (${p.dropDiameterMin} mm) must be below dropDiameterMax (${p.dropDiameterMax} mm)` };
  }
  if (p.curvatureRadius !== 0 && p.curvatureRadius < p.glassWidth / Math.PI) {
    return { ok: false, message: `curvatureRadius (${p.curvatureRadius} m) must be 0 (flat) or at least glassWidth/π (${(p.glassWidth / Math.PI).toFixed(3)} m)` };
  }
  return { ok: true };
}
