/**
 * The look: what a user sets about how the windshield is drawn (as PARAM_SPECS is what they set
 * about the rain). One table, LOOK_SPECS, gives each setting's default, range, unit and meaning;
 * validateLook() judges a value against it. The renderer's guard, the player, the GUI, the URL
 * state and the element all read them; no other file lists the look settings by name.
 */
import { describeValue, notANumber } from '../sim/describe';

/** The eye's distance from the glass centre along its inward normal, m: the paper's 50 cm. */
export const EYE_DISTANCE = 0.5;

/** What the debug view shows instead of the final image: the drops' normal map, the trail map, the mist. */
export const DEBUG_VIEWS = ['none', 'drops', 'trail', 'mist'] as const;
export type DebugView = (typeof DEBUG_VIEWS)[number];

/**
 * How the renderer draws drops.
 * 'lenses': each drop's quad works out its water surface and refracts the background in place,
 * over the glass (only the drops' pixels pay; the cheap choice in software rendering).
 * 'normal-map': all drops are first drawn into a screen-size normal map (normal, thickness,
 * coverage), which the glass pass refracts through for every pixel (paper §4.4's pipeline; drop
 * edges blend in linear light; one full-screen half-float target more).
 */
export const DROP_PASSES = ['lenses', 'normal-map'] as const;
export type DropPass = (typeof DROP_PASSES)[number];

/**
 * How the HDR path maps linear light to the 8-bit canvas: 'none' keeps the 8-bit path (values
 * above 1 clip; the day scenes), 'aces' (Narkowicz's fit of the ACES filmic curve) or 'agx'
 * (Troy Sobotka's AgX, three.js's fit: a gentler shoulder that desaturates very bright lights).
 */
export const TONE_MAPPINGS = ['none', 'aces', 'agx'] as const;
export type ToneMapping = (typeof TONE_MAPPINGS)[number];

/**
 * Where the eye or camera is focused: 'none' (everything sharp, the paper's picture), 'glass' (the
 * drops sharp, the road behind them blurred by the lens's circle of confusion: most photographs
 * of rain on a window) or 'road' (the road sharp, the drops soft discs: what a driver's eye and a
 * dashcam see).
 */
export const FOCUS_MODES = ['none', 'glass', 'road'] as const;
export type FocusMode = (typeof FOCUS_MODES)[number];

/** The look, bound directly by a GUI; see LOOK_SPECS. */
export interface WindshieldSettings {
  /** Contrast of the image refracted by the drops (1 = as is), paper §4.3. */
  refractionContrast: number;
  /** Brightness of the image refracted by the drops (1 = as is; > 1: lenses gather light). */
  brightness: number;
  /** Draw the micro-droplet (mist) layer. */
  mist: boolean;
  /** Draw the sun glint the drops focus. */
  specular: boolean;
  /** Show a layer instead of the final image. */
  debugView: DebugView;
  /** Rain refills the cleared mist this many times faster than its own impacts and splashes do (1: physical). */
  mistRefillGain: number;
  /** Strength of the wet film running drops leave on hydrophilic glass (0 = not drawn). */
  wetFilm: number;
  /** Tone mapping of the HDR path ('none': the 8-bit path unless exposure or bloom need HDR). */
  toneMapping: ToneMapping;
  /** Exposure before the tone mapping, stops (EV; 0 = as is). */
  exposure: number;
  /** Share of the blurred light above bloomThreshold added back (0 = no bloom). */
  bloomStrength: number;
  /** Linear value above which light blooms (1 = the 8-bit path's white). */
  bloomThreshold: number;
  /** How far the bloom reaches, as a fraction of the view's height. */
  bloomRadius: number;
  /** Where the lens is focused: nothing blurred, the glass, or the road. */
  focus: FocusMode;
  /** Aperture (entrance pupil) diameter of the eye or camera, mm. */
  aperture: number;
  /** Distance of the scene behind the glass, m (what focus 'road' focuses on and 'glass' blurs). */
  sceneDistance: number;
  /** Exposure as a share of the frame, degrees of a rotary shutter (180: half the frame; 0: no motion blur). */
  shutterAngle: number;
}

export type LookName = keyof WindshieldSettings;

interface LookSpecBase {
  /** Short label (GUI). */
  readonly label: string;
  /** One sentence: what it changes (GUI tooltip, README). */
  readonly description: string;
  /** Shown in the compact panel of the element too, not only in the demo's full one. */
  readonly essential?: boolean;
}
export interface LookNumberSpec extends LookSpecBase {
  readonly kind: 'number';
  readonly default: number;
  readonly min: number;
  readonly max: number;
  /** '' for a plain factor. */
  readonly unit: string;
}
export interface LookFlagSpec extends LookSpecBase {
  readonly kind: 'flag';
  readonly default: boolean;
}
export interface LookChoiceSpec extends LookSpecBase {
  readonly kind: 'choice';
  readonly default: string;
  readonly options: readonly string[];
}
export type LookSpec = LookNumberSpec | LookFlagSpec | LookChoiceSpec;

export const LOOK_SPECS = {
  refractionContrast: {
    kind: 'number',
    default: 1.25,
    min: 0,
    max: 3,
    unit: '',
    label: 'refraction contrast',
    description: 'contrast of the picture refracted by the drops (1 = as is), paper §4.3',
  },
  brightness: {
    kind: 'number',
    default: 1.3,
    min: 0,
    max: 3,
    unit: '',
    label: 'refraction brightness',
    description: 'brightness of the picture refracted by the drops (1 = as is; above 1 the lenses gather light)',
  },
  mist: {
    kind: 'flag',
    default: true,
    label: 'mist (micro-droplets)',
    description: 'draw the micro-droplet layer and the trails drops leave in it',
    essential: true,
  },
  specular: { kind: 'flag', default: true, label: 'sun glint', description: 'the highlight the drops focus' },
  debugView: {
    kind: 'choice',
    default: 'none',
    options: DEBUG_VIEWS,
    label: 'debug view',
    description: 'show one layer instead of the final image: drop normals, trail map or mist',
  },
  mistRefillGain: {
    kind: 'number',
    default: 1,
    min: 0,
    max: 1000,
    unit: '× rain',
    label: 'mist refill gain',
    description: "how fast cleared glass mists over again, in units of the rain's own refill (1 = physical: where the rain's mist-sized impacts and splashes land; above 1 the rest evenly; 0 = never)",
  },
  wetFilm: {
    kind: 'number',
    default: 1,
    min: 0,
    max: 2,
    unit: '',
    label: 'wet film',
    description: 'how strongly the film running drops leave on hydrophilic glass shows (0 = not drawn; needs wetTrails)',
  },
  toneMapping: {
    kind: 'choice',
    default: 'none',
    options: TONE_MAPPINGS,
    label: 'tone mapping',
    description:
      "how the linear light of the glass pass (half floats) maps to the screen: aces or agx (filmic: lights far above 1 stay bright points with a soft shoulder), none = the 8-bit path, values above 1 clip (faster; the day scenes)",
  },
  exposure: {
    kind: 'number',
    default: 0,
    min: -6,
    max: 6,
    unit: 'EV',
    label: 'exposure',
    description: 'exposure before the tone mapping, in stops (each +1 doubles the light; anything but 0 draws through the HDR path)',
  },
  bloomStrength: {
    kind: 'number',
    default: 0,
    min: 0,
    max: 2,
    unit: '',
    label: 'bloom strength',
    description: 'how much of the light above the bloom threshold is spread around it, the glow of bright lights in a wet lens or eye (0 = no bloom, the 8-bit path unless tone mapping is on)',
  },
  bloomThreshold: {
    kind: 'number',
    default: 1,
    min: 0,
    max: 100,
    unit: 'linear',
    label: 'bloom threshold',
    description: "the linear value above which light blooms, before the exposure (1 = the 8-bit path's white; the night road's lamps are ~60)",
  },
  bloomRadius: {
    kind: 'number',
    default: 0.03,
    min: 0.005,
    max: 0.25,
    unit: '× view height',
    label: 'bloom radius',
    description: "how far the bloom reaches from a light, as a fraction of the view's height (a blur pyramid of as many halvings as it takes)",
  },
  focus: {
    kind: 'choice',
    default: 'none',
    options: FOCUS_MODES,
    label: 'focus',
    description: "where the lens is focused: none (all sharp), glass (sharp drops, the road blurred by the lens's circle of confusion, as in most photographs) or road (a sharp road seen through soft, defocused drops, as a driver's eye or a dashcam sees it)",
    essential: true,
  },
  aperture: {
    kind: 'number',
    default: 4,
    min: 0,
    max: 50,
    unit: 'mm',
    label: 'aperture',
    description: "diameter of the eye's pupil or the camera's aperture (focal length ÷ f-number): the blur is a disc of aperture × |1/glass distance − 1/scene distance| radians (the eye by day: 3–4 mm)",
  },
  sceneDistance: {
    kind: 'number',
    default: 20,
    min: 1,
    max: 10000,
    unit: 'm',
    label: 'scene distance',
    description: 'how far away the scene behind the glass is, for the focus (the car ahead: ~20 m)',
  },
  shutterAngle: {
    kind: 'number',
    default: 180,
    min: 0,
    max: 360,
    unit: '°',
    label: 'shutter angle',
    description: "the exposure as a share of the frame's time, in degrees of a film camera's rotary shutter (180: half the frame, at most 1/48 s): a drop that moves more than a pixel in it is drawn smeared over its way (0: none)",
  },
} as const satisfies { readonly [K in LookName]: LookSpec };

/**
 * Whether a look draws through the HDR path (a half-float glass pass, bloom, tone mapping and
 * exposure) rather than straight to the 8-bit canvas.
 */
export function usesHdr(look: Readonly<WindshieldSettings>): boolean {
  return look.toneMapping !== 'none' || look.exposure !== 0 || look.bloomStrength > 0;
}

/** The look settings' names, in the order of LOOK_SPECS. */
export const LOOK_NAMES = Object.keys(LOOK_SPECS) as readonly LookName[];

/** True for the name of a look setting. */
export function isLookName(name: unknown): name is LookName {
  return typeof name === 'string' && Object.prototype.hasOwnProperty.call(LOOK_SPECS, name);
}

/** A fresh look holding every default. */
export function defaultWindshieldSettings(): WindshieldSettings {
  const look: Record<string, unknown> = {};
  for (const name of LOOK_NAMES) look[name] = LOOK_SPECS[name].default;
  return look as unknown as WindshieldSettings;
}

export type LookResult = { ok: true } | { ok: false; message: string };

/** Checks one look setting's value against LOOK_SPECS. */
export function validateLook(name: string, value: unknown): LookResult {
  if (!isLookName(name)) return { ok: false, message: `${describeValue(name)} is not a look setting (${LOOK_NAMES.join(', ')})` };
  const spec: LookSpec = LOOK_SPECS[name];
  switch (spec.kind) {
    case 'flag':
      return typeof value === 'boolean' ? { ok: true } : { ok: false, message: `${name}: ${describeValue(value)} is not true or false` };
    case 'choice':
      return typeof value === 'string' && spec.options.includes(value)
        ? { ok: true }
        : { ok: false, message: `${name}: ${describeValue(value)} is not one of ${spec.options.join(', ')}` };
    case 'number':
      if (typeof value !== 'number') return { ok: false, message: `${name}: ${notANumber(value)}` };
      if (!Number.isFinite(value)) return { ok: false, message: `${name}: ${value} is not a finite number` };
      if (value < spec.min || value > spec.max) return { ok: false, message: `${name}: ${value} is outside [${spec.min}, ${spec.max}]` };
      return { ok: true };
  }
}

/**
 * A look that code may write field by field (a GUI bound to `settings`, a script) and that is
 * judged once per change: check() compares each field with the last value known good (no
 * allocation while nothing changed) and puts a bad one back, with one message. Renderers sharing
 * one look (the split view's halves) check it alike; the first puts a bad field back, the second
 * finds nothing changed.
 */
export class Look {
  /** The look in force; write fields directly, or through set(). */
  readonly settings: WindshieldSettings;
  private readonly good: WindshieldSettings;

  /** `initial` may hold bad values: each is reported and its default kept. */
  constructor(
    initial: Partial<WindshieldSettings> | null | undefined,
    private readonly report: (message: string) => void,
  ) {
    this.settings = defaultWindshieldSettings();
    this.good = defaultWindshieldSettings();
    if (initial === undefined) return;
    if (typeof initial !== 'object' || initial === null) {
      report(`settings: ${describeValue(initial)} is not an object of look settings; using the defaults`);
      return;
    }
    let names: string[];
    try {
      names = Object.keys(initial);
    } catch {
      report('settings: the object could not be read; using the defaults');
      return;
    }
    for (const name of names) {
      if (!isLookName(name)) {
        report(`settings: unknown look setting ${describeValue(name)} (use ${LOOK_NAMES.join(', ')})`);
        continue;
      }
      let value: unknown;
      try {
        value = (initial as Record<string, unknown>)[name];
      } catch {
        report(`settings: ${name} could not be read; keeping ${describeValue(this.settings[name])}`);
        continue;
      }
      const result = this.set(name, value);
      if (!result.ok) report(result.message);
    }
  }

  /** Sets one look setting if LOOK_SPECS allows it; the message of a refusal names the value kept. */
  set(name: LookName, value: unknown): LookResult {
    const result = validateLook(name, value);
    if (!result.ok) return { ok: false, message: `${result.message}; keeping ${describeValue(this.settings[name])}` };
    (this.settings as unknown as Record<string, unknown>)[name] = value;
    (this.good as unknown as Record<string, unknown>)[name] = value;
    return result;
  }

  /** Judges every field changed since the last check; a bad one goes back to its last good value. */
  check(): void {
    const s = this.settings as unknown as Record<string, unknown>;
    const good = this.good as unknown as Record<string, unknown>;
    for (let i = 0; i < LOOK_NAMES.length; i++) {
      const name = LOOK_NAMES[i];
      if (s[name] === good[name]) continue;
      const value = s[name];
      s[name] = good[name];
      const result = this.set(name, value);
      if (!result.ok) this.report(result.message);
    }
  }
}
