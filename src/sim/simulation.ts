/**
 * The droplet simulation of Nakata, Kakimoto & Nishita on a hydrophobic windshield. Each drop is a
 * mass point (a hemisphere) on the glass under gravity, air drag with a boundary layer,
 * contact-angle-hysteresis retention, rolling resistance and the normal force (the surface
 * constraint); drops merge on contact, rain arrives with Marshall–Palmer sizes, a wiper sweeps.
 *
 * A fixed step is a list of stages: wiper kinematics → forces + integrate → wiper push → hash →
 * merge → pearls → spawn rain → cull. Pure TypeScript: no DOM, no three.js.
 *
 * No allocation per step. A float passed to or returned from a call the compiler does not inline
 * is boxed (a heap allocation) by V8, and so is a 32-bit integer (it is no small integer); at 10⁴
 * drops × 240 steps a second that is the garbage collector's work. So every per-drop quantity
 * lives in the pool's typed arrays; the loops over drops keep their floats in locals and in those
 * arrays; a float crosses a call only into a small leaf function (the forces of forces.ts,
 * bendSine(), impactAcross()), which the optimising compiler inlines into a hot loop, or through a
 * typed slot (Random.nextInto(), the mechanisms' …For() calls); the drag table's lookup is written
 * into the integration, which left it out of line once other calls had used up the inlining
 * budget. Larger calls take drop indices and read their floats from the arrays or from fields and
 * slots set when the parameters change, never from the parameters object (its loads are generic
 * and box what they return). Code that runs once a step warms up slowly (it may run in a tier that
 * does not inline) and decides from integers when it has nothing to do.
 *
 * A loop over drops may also run as code compiled while it ran (on-stack replacement), which takes
 * the locals set before the loop as untyped values: a float that merges one of them with one
 * computed in the loop (a running sum, `let a = before; if (…) a = computed`) is boxed whenever it
 * changes, 16 B a drop. Node 20 may run a loop that way for good: once the function's own optimised
 * code is thrown away, every call enters the loop's code at its back-edge. So running sums live
 * in slots (`sums`), and a local set before the loop that merges with a float is first made a
 * float in the loop (`+x`, which costs nothing elsewhere); a running maximum, which changes a few
 * times a step, stays a local (as slots they slowed the integration). Before that entry the code
 * runs in the baseline tier, which boxes every float: merge()'s loop starts with a pass that does
 * nothing, then a pass that sets its floats in a slot array (`mergeFrame`), so that nothing before
 * the entry touches a float (it read 144 B a step in that state before). `npm run bench:sim`
 * reports the bytes allocated per step.
 */
import { AirflowModel } from './fields/airflow';
import { AIR_DENSITY, GRAVITY, SURFACE_TENSION, WATER_DENSITY, WATER_VISCOSITY } from './constants';
import { ContactField } from './fields/contactField';
import { CAP_MIN_ANGLE, DragTable, reynolds } from './formulas/forces';
import { bendSine, impactAcross, meanBendCosine, type GlassShape } from './formulas/glass';
import { DropGrid } from './state/grid';
import { defaultParams, describeValue, PARAM_SPECS, REAL_GLASS, validateParam, validateParams, type ParamName, type SimParams, type ValidationResult } from './params';
import { DropPool, perDrop } from './state/pool';
import { CUSP_FACTOR, criticalCapillaryNumber, MAX_PEARLS_PER_STEP, MIN_PEARL_WIDTH, RAYLEIGH_WAVELENGTH, SHAPE_CORNER, SHAPE_CUSP, SHAPE_ROUNDED } from './formulas/pearling';
import { ImpactSampler, impactIntegral, mpLambda, normalClosingSpeed } from './formulas/rain';
import { Random } from './random';
import { ImpactLog, SPLASH_FRACTION_SPAN, SPLASH_MIN_FRACTION, SPLASH_SPREAD, splashNumber } from './formulas/splash';
import { SPRAY_DIAMETER, sprayDeposition } from './formulas/spray';
import { GustField } from './fields/gusts';
import { DEG, kmh } from './units';
import { WetnessField } from './fields/wetness';
import { Wiper } from './stages/wiper';

/** Water bookkeeping, volumes in m³. added + rained = on glass + removed, always. */
export interface WaterBudget {
  /** Drops placed through addDrop(). */
  addedCount: number;
  addedVolume: number;
  /** Rain impacts that became drops. */
  rainedCount: number;
  rainedVolume: number;
  /** Rain impacts below the mist diameter, fed to the micro-droplet layer (splash mist and traffic spray included in the volume). */
  mistCount: number;
  mistVolume: number;
  /**
   * Impacts beyond the work budget's count per step (SimulationOptions.impactsPerStep), folded
   * into the deposits of the impacts drawn: their water and mist are in the counts and volumes
   * above, in larger deposits.
   */
  lumpedCount: number;
  /** Spray from the traffic ahead (`trafficDistance` > 0) deposited as micro-droplets (part of mistVolume), m³. */
  sprayVolume: number;
  /** Impacts that splashed (`splash: 'on'`), and the volume they put into the mist (part of mistVolume). */
  splashCount: number;
  splashVolume: number;
  /** Particle impacts lost because the pool was full. */
  overflowCount: number;
  overflowVolume: number;
  /** Drops that left the glass (over an edge, pushed off by the wiper, or removed with a non-finite state). */
  removedCount: number;
  removedVolume: number;
  /** Of those, drops the wiper pushed off. */
  wipedOffCount: number;
  /** Of those, drops that left the glass because the normal force turned negative (`detachment: 'on'`). */
  detachedCount: number;
  detachedVolume: number;
  /** Pearls running drops shed (`pearling: 'on'`), and the water they took from those drops (still on the glass). */
  pearlCount: number;
  pearlVolume: number;
  /** Merges, and the volume of the smaller drops absorbed into larger ones. */
  mergedCount: number;
  mergedVolume: number;
  /** Drops now on the glass and their total volume (summed each step). */
  onGlassCount: number;
  onGlassVolume: number;
}

/**
 * What the renderer needs to restore the micro-droplet layer under the current rain. Rates per unit
 * glass area, averaged over the glass (a bent glass catches cos φ of the centreline's flux at u).
 */
export interface MistRate {
  /** Fraction of glass area newly covered by micro-droplets per second, 1/s. */
  coverageRate: number;
  /** Micro-droplet water deposited per unit area and time, m³ m⁻² s⁻¹ (= m/s). */
  volumeRate: number;
  /** Micro-droplet impacts per unit area and time, m⁻² s⁻¹. */
  impactRate: number;
  /**
   * What splashing particle impacts add to the deposited water (0 with `splash: 'off'`), m/s; it
   * lands round the impacts, which `Simulation.splashes` lists.
   */
  splashVolumeRate: number;
  /**
   * What the spray of the traffic ahead deposits (spray.ts; 0 with no traffic), m/s; part of
   * volumeRate, and its droplets are in impactRate and coverageRate.
   */
  sprayVolumeRate: number;
}

/** One drop as a plain object (the pool arrays are the fast path). */
export interface DropState {
  id: number;
  u: number;
  v: number;
  velocityU: number;
  velocityV: number;
  volume: number;
  radius: number;
  pinned: boolean;
}

export interface AddDropOptions {
  /** Across the glass, m, in [−W/2, W/2]. */
  u: number;
  /** Up the slope from the bottom edge, m, in [0, H]. */
  v: number;
  /** Volume, m³ (use `microliters()`). */
  volume: number;
  /** Initial velocity, m/s (default 0: at rest). */
  velocityU?: number;
  velocityV?: number;
}

export interface SimulationOptions {
  /** Pool capacity, drops (default 16384, at most 2²⁴). */
  capacity?: number;
  /** Receives every warning (rejected parameter, bad input); default console.warn. */
  onWarning?: (message: string) => void;
  /**
   * Work budget: most rain impacts drawn one by one per step (default 2048). A step with more
   * spreads them over this many deposits of the same water, each standing for several impacts.
   */
  impactsPerStep?: number;
  /**
   * Work budget: most drop updates (drops on the glass, plus impacts, summed over the steps) one
   * update() may do (default 150 000). Once reached, update() stops stepping and drops the rest of
   * the frame's time, like over maxSubsteps. At least one step is always taken.
   */
  workPerUpdate?: number;
  /**
   * Work budget: most neighbour tests (grid cells visited and drops tested) the merge stage makes
   * per step (default 500 000). Beyond it the stage stops for the step; drops still touching merge
   * in the next one.
   */
  pairTestsPerStep?: number;
}

const DEFAULTS = { capacity: 16384, impactsPerStep: 2048, workPerUpdate: 150_000, pairTestsPerStep: 500_000 } as const;
/** Neighbour tests per drop update in update()'s work count (a test costs about an eighth of a moving drop's update). */
const PAIR_TESTS_PER_UNIT = 8;
/** Largest pool the options accept: 2²⁴ drops (21 arrays: about 1.9 GB). */
const MAX_CAPACITY = 1 << 24;
/**
 * Fastest drop addDrop() accepts, m/s: above the fastest air the parameters allow (400 km/h ×
 * airflowFactor 2 up the glass and 200 km/h across, 229 m/s), which is what drives a drop.
 */
export const MAX_DROP_SPEED = 250;

export type SetResult = ValidationResult;
const SET_OK: SetResult = Object.freeze({ ok: true });

export class Simulation {
  readonly pool: DropPool;
  readonly wiper = new Wiper();
  /** Geometry in SI (tilt in radians); read-only for callers. */
  readonly glass: GlassShape = { tilt: 0, width: 1, height: 0.5, curvatureRadius: 0 };
  readonly budget: WaterBudget = {
    addedCount: 0, addedVolume: 0, rainedCount: 0, rainedVolume: 0, mistCount: 0, mistVolume: 0,
    lumpedCount: 0, sprayVolume: 0, splashCount: 0, splashVolume: 0, overflowCount: 0, overflowVolume: 0, removedCount: 0,
    removedVolume: 0, wipedOffCount: 0, detachedCount: 0, detachedVolume: 0, pearlCount: 0, pearlVolume: 0, mergedCount: 0,
    mergedVolume: 0, onGlassCount: 0, onGlassVolume: 0,
  };
  readonly mist: MistRate = { coverageRate: 0, volumeRate: 0, impactRate: 0, splashVolumeRate: 0, sprayVolumeRate: 0 };
  /** Heterogeneous glass: the contact-angle field (read while `contactAngleSpread` > 0). */
  readonly contactField = new ContactField();
  /** The air over the glass (`airflowModel`). */
  readonly airflow = new AirflowModel();
  /** Gusts (`turbulenceIntensity` > 0). */
  readonly gusts = new GustField();
  /** Wet trails (`wetTrails`): the renderer draws `wetness.wetnessAt()`; only the simulation writes it. */
  readonly wetness = new WetnessField();
  /** Recent splashes and where their mist landed (`splash: 'on'`), for the renderer's mist layer. */
  readonly splashes = new ImpactLog(1024);
  /** Fixed steps taken. */
  steps = 0;

  /** Simulated time, s. */
  get time(): number {
    return this.simulatedTime;
  }
  /** Largest drop radius after the last step, m. */
  get maxRadius(): number {
    return this.largestRadius;
  }

  private readonly current: SimParams;
  /** What `params` returns: a frozen object of getters over `current`. */
  private readonly view: Readonly<SimParams>;
  private readonly maxImpacts: number;
  private readonly workBudget: number;
  private readonly maxPairTests: number;
  private warnedPairs = false;
  /** Neighbour tests the merge stage made since the start (the work update() counts). */
  private pairTests = 0;
  /** Warnings given once: the impact lumping, the update work budget. */
  private warnedLumping = false;
  private warnedWork = false;
  /** Simulated time update() dropped over its work budget, s. */
  private droppedTime = 0;
  private readonly rng!: Random;
  /** Splash fractions: a stream of its own, so switching splashing leaves the rain's draws alone. */
  private readonly splashRng!: Random;
  private readonly grid: DropGrid;
  private readonly dragTable = new DragTable();
  private readonly impacts = new ImpactSampler();
  /** Impacts drawn one by one since the start (the work update() counts). */
  private impactsDrawn = 0;
  /** A batch of the step's impact diameters, mm. */
  private readonly impactDiameters = new Float64Array(256);
  private readonly dead: Uint8Array;
  /** Drops a merge made active after the start of merge(), beyond the one searching: searched later in the same pass. */
  private readonly lateSearchers: Int32Array;
  private readonly warn: (message: string) => void;
  /** refreshDrop()'s constants (deriveShape()). */
  private readonly shapeK = new Float64Array(11);

  private simulatedTime = 0;
  private largestRadius = 0;
  /** Frame time not yet stepped, s. */
  private accumulator = 0;
  /** Longest distance an active drop covered in the last integration, m. */
  private maxSweep = 0;
  /** The integration moved every drop that moves this step (none rides the blade): maxSweep bounds them all. */
  private sweepFromIntegration = false;

  // SI constants derived from the parameters when they change.
  private dt = 1 / 240;
  private sinTilt = 0;
  private cosTilt = 1;
  private airU = 0;
  private airV = 0;
  /** Spray water the glass catches in a step, m³ (spray.ts). */
  private sprayPerStep = 0;
  /** The rain's micro-droplet rates (volume, impacts, coverage) before the spray is added, and the bend's mean cosine. */
  private readonly rainMist = new Float64Array(4);
  /** The scene's vehicle ahead (setSceneTraffic()): distance m (0: none), frontal area m². */
  private readonly scene = new Float64Array([0, 2.5]);
  /** Impacts per unit glass area and time, averaged over the bent glass, m⁻² s⁻¹. */
  private impactRatePerArea = 0;
  /** [cos θ_r − cos θ_a]'s angles, rad, and the cap's static angle (θ_a + θ_r)/2. */
  private advancing = 0;
  private receding = 0;
  private staticAngle = 0;
  /**
   * The mechanisms beyond the paper, from deriveMechanisms(): [0] 1/Δcos (0 when Δcos is 0),
   * [1] contact radius over footprint radius, [2] 1 − cos θ_s, [3] 1 when moving drops write the
   * wetness, [4] 1 − f_wet, [5] airflow model on, [6] gusts on, [7] contact field on, [8] wetness on
   * (1 or 0), [9] the largest gust |δ| (the vector's), m/s, [10] splashing on, [11] K_c, [12] detachment on,
   * [13] pearling on, [14] the corner's critical speed U_c = Ca_c γ/μ_w, m/s, [15] the tail's
   * width β, [16] the smallest pearl width, [17] the pearl spacing over the width (pearling.ts),
   * [18] the fastest change of the gust at a point, m/s², [19] the contact field's lineSlope (0 off),
   * [20] the mist diameter, mm, [21] stretchPerSpeed, s/m, [22] maxStretch.
   * The step reads parameters from these slots, never from `current`: a load from an object that
   * more than four hidden classes have passed through is a generic one, which boxes each float it
   * returns (16 B), per impact in deposit().
   */
  private readonly extra = new Float64Array(23);
  /**
   * What spawn() has this step, 1 or 0: [0] rain impacts, [1] spray. Integers, read before any
   * float: until V8 optimises spawn() (about 1,500 steps in Node 20) its baseline code boxes every
   * float it reads, 16 B each, and a glass without rain should cost nothing.
   */
  private readonly spawning = new Uint8Array(2);
  /** merge()'s reach of the small drops, raised as merges grow them, m. */
  private readonly reachSlot = new Float64Array(1);
  /** merge()'s floats, set in its loop's setup pass (see the header and merge()). */
  private readonly mergeFrame = new Float64Array(7);
  /** The step's running sums (see the header): integrate()'s [0] sum of radii, m; cull()'s [1] volume on the glass, m³. */
  private readonly sums = new Float64Array(2);
  /** deposit()'s particle volume. */
  private readonly dropScratch = new Float64Array(4);
  /** deposit()'s uniforms: [0, 1] the impact point's, [2] the splash fraction's. */
  private readonly drawScratch = new Float64Array(3);
  /** v_n at SPLASH_SAMPLES + 1 diameters over [mistDiameter, Dmax] (from deriveMechanisms()), m/s; [last + 1] the scale. */
  private readonly splashSpeeds = new Float64Array(SPLASH_SAMPLES + 3);

  constructor(params: Partial<SimParams> | null = {}, options: SimulationOptions | null = {}) {
    if (!shapesPrimed) primeShapes();
    const opts = readOptions(options);
    this.warn = opts.warn;
    this.maxImpacts = opts.impactsPerStep;
    this.workBudget = opts.workPerUpdate;
    this.maxPairTests = opts.pairTestsPerStep;
    for (const message of opts.problems) this.warn(message);
    this.pool = new DropPool(opts.capacity);
    this.grid = new DropGrid(opts.capacity);
    this.dead = perDrop(Uint8Array, opts.capacity);
    this.lateSearchers = new Int32Array(opts.capacity);
    this.current = defaultParams();
    const view = {} as Record<string, unknown>;
    const current = this.current as unknown as Record<string, unknown>;
    for (const name of Object.keys(current)) Object.defineProperty(view, name, { get: () => current[name], enumerable: true });
    this.view = Object.freeze(view) as unknown as Readonly<SimParams>;
    if (params !== undefined && params !== null && typeof params !== 'object') {
      this.warn(`createSimulation: the parameters must be an object, got ${describeValue(params)}; using the defaults`);
    } else if (params) {
      this.applyBatch(params);
    }
    this.rng = new Random(this.current.seed);
    this.splashRng = new Random(splashSeed(this.current.seed));
    this.derive();
    this.wiper.reset();
  }

  /**
   * The parameters in force: a live, frozen view (each property a getter, none writable; an
   * assignment throws in strict code and changes nothing). Change them with set() or setParams().
   */
  get params(): Readonly<SimParams> {
    return this.view;
  }

  /** Simulated seconds update() dropped because a frame reached the work budget (SimulationOptions.workPerUpdate). */
  get droppedSeconds(): number {
    return this.droppedTime;
  }

  /**
   * Sets one parameter: setParams() with a batch of one. An invalid value (NaN, wrong type, out of
   * range, breaking a cross rule) is rejected with a message, reported through onWarning, and the
   * previous value is kept. Changing `seed` restarts the random stream.
   */
  set<K extends ParamName>(name: K, value: SimParams[K]): SetResult;
  /**
   * A name known only at run time (a GUI, a query string), checked when called. A literal name
   * must be a parameter's, with a value of its type: `set('rainRat', 20)` does not compile.
   */
  set<N extends string>(name: string extends N ? N : never, value: unknown): SetResult;
  set(name: string, value: unknown): SetResult {
    if (typeof name !== 'string') {
      const r = { ok: false as const, message: `set: a parameter name is a string, got ${describeValue(name)}` };
      this.warn(r.message);
      return r;
    }
    const batch: Record<string, unknown> = {};
    Object.defineProperty(batch, name, { value, enumerable: true, configurable: true, writable: true });
    return this.applyBatch(batch)[name];
  }

  /** A rejection message with the value kept, for a known parameter (an unknown one keeps nothing). */
  private keeping(message: string, name: string): string {
    if (!Object.prototype.hasOwnProperty.call(this.current, name)) return message;
    return `${message}; keeping ${describeValue((this.current as unknown as Record<string, unknown>)[name])}`;
  }

  /**
   * Sets several parameters at once. Each value is checked on its own, then the cross rules
   * (θ_r ≤ θ_a, Dmin < Dmax, curvature) on the whole result, so `{ advancingAngle: 40,
   * recedingAngle: 8 }` works in any key order. If the cross rules fail, none of the batch is
   * applied. Results by name.
   */
  setParams(values: Partial<SimParams>): Record<string, SetResult>;
  /** A batch built at run time (`Record<string, unknown>`); an object literal must use parameter names. */
  setParams<T extends Record<string, unknown>>(values: T & (string extends keyof T ? unknown : never)): Record<string, SetResult>;
  setParams(values: Partial<SimParams> | Record<string, unknown>): Record<string, SetResult> {
    return this.applyBatch(values);
  }

  private applyBatch(values: Partial<SimParams> | Record<string, unknown>): Record<string, SetResult> {
    const out: Record<string, SetResult> = {};
    if (values === null || typeof values !== 'object') {
      this.warn(`setParams: expected an object of parameters, got ${describeValue(values)}; nothing changed`);
      return out;
    }
    let names: string[];
    try {
      names = Object.keys(values);
    } catch (error) {
      this.warn(`setParams: the parameters could not be read (${errorText(error)}); nothing changed`);
      return out;
    }
    const candidate = { ...this.current } as unknown as Record<string, unknown>;
    const accepted: string[] = [];
    for (const name of names) {
      let value: unknown;
      let r: SetResult;
      try {
        value = (values as Record<string, unknown>)[name];
        r = validateParam(name, value);
      } catch (error) {
        r = { ok: false, message: `${describeValue(name)} could not be read (${errorText(error)})` };
      }
      Object.defineProperty(out, name, { value: r, enumerable: true, configurable: true, writable: true });
      if (!r.ok) {
        this.warn(this.keeping(r.message, name));
        continue;
      }
      candidate[name] = value;
      accepted.push(name);
    }
    if (accepted.length === 0) return out;
    const cross = validateParams(candidate as unknown as SimParams);
    if (!cross.ok) {
      const was = (n: string): string => describeValue((this.current as unknown as Record<string, unknown>)[n]);
      // a batch of one (set()) names only the value kept; a larger batch names each
      this.warn(`${cross.message}; keeping ${accepted.length === 1 ? was(accepted[0]) : accepted.map((n) => `${n} = ${was(n)}`).join(', ')}`);
      for (const name of accepted) out[name] = cross;
      return out;
    }
    const reseed = accepted.includes('seed') && candidate.seed !== this.current.seed;
    Object.assign(this.current, candidate);
    if (this.rng) {
      if (reseed) this.reseedStreams();
      this.derive();
    }
    return out;
  }

  private reseedStreams(): void {
    this.rng.reseed(this.current.seed);
    this.splashRng.reseed(splashSeed(this.current.seed));
  }

  /** Recomputes SI constants, rain rates and every drop's cached coefficients. */
  private derive(): void {
    const p = this.current;
    this.dt = p.timeStep;
    const g = this.glass;
    g.tilt = p.tilt * DEG;
    g.width = p.glassWidth;
    g.height = p.glassHeight;
    g.curvatureRadius = p.curvatureRadius;
    this.sinTilt = Math.sin(g.tilt);
    this.cosTilt = Math.cos(g.tilt);
    this.airU = kmh(p.crosswind);
    this.airV = kmh(p.carSpeed) * p.airflowFactor;
    const u = kmh(p.carSpeed);
    // the flux of PHYSICS.md is that through the centreline's normal; across the bend the normal
    // leans sideways by φ = u/R_c and the closing speed falls as cos φ (glass.ts meanBendCosine)
    const bend = meanBendCosine(g);
    this.impactRatePerArea = bend * impactIntegral(p.rainRate, u, g.tilt, p.dropDiameterMin, p.dropDiameterMax);
    this.spawning[0] = p.rainRate > 0 && this.impactRatePerArea > 0 ? 1 : 0;
    const impactsPerStep = this.impactRatePerArea * g.width * g.height * this.dt;
    this.impacts.configure(mpLambda(Math.max(p.rainRate, 1e-9)), p.dropDiameterMin, p.dropDiameterMax, u, g.tilt, impactsPerStep);
    this.advancing = p.advancingAngle * DEG;
    this.receding = p.recedingAngle * DEG;
    this.staticAngle = 0.5 * (this.advancing + this.receding);
    const mistTop = Math.min(p.mistDiameter, p.dropDiameterMax);
    const r3 = Math.cbrt(4); // raindrop of diameter D → hemisphere radius D / ∛4
    this.mist.impactRate = bend * impactIntegral(p.rainRate, u, g.tilt, p.dropDiameterMin, mistTop);
    this.mist.volumeRate = bend * impactIntegral(p.rainRate, u, g.tilt, p.dropDiameterMin, mistTop, (d) => (Math.PI / 6) * (d * 1e-3) ** 3);
    this.mist.coverageRate = bend * impactIntegral(p.rainRate, u, g.tilt, p.dropDiameterMin, mistTop, (d) => Math.PI * ((d * 1e-3) / r3) ** 2);
    // splashing particle impacts put a mean 0.2 + 0.6/2 of their volume into the mist
    const splashMean = SPLASH_MIN_FRACTION + 0.5 * SPLASH_FRACTION_SPAN;
    this.mist.splashVolumeRate = p.splash === 'on' && p.dropDiameterMax > p.mistDiameter
      ? bend * impactIntegral(p.rainRate, u, g.tilt, Math.max(p.mistDiameter, p.dropDiameterMin), p.dropDiameterMax,
        (d) => (splashNumber(d * 1e-3, normalClosingSpeed(d, u, g.tilt)) > p.splashThreshold ? splashMean * (Math.PI / 6) * (d * 1e-3) ** 3 : 0))
      : 0;
    const rain = this.rainMist;
    rain[0] = this.mist.volumeRate;
    rain[1] = this.mist.impactRate;
    rain[2] = this.mist.coverageRate;
    rain[3] = bend;
    this.deriveSpray();
    this.grid.setBounds(-0.5 * g.width, 0, g.width, g.height);
    this.wiper.stepSeconds = p.timeStep;
    this.wiper.configure(p.wiperMode, p.wiperPivotU, p.wiperPivotV, p.wiperInnerRadius, p.wiperLength, p.wiperParkAngle * DEG, p.wiperSweep * DEG, p.wiperInterval);
    this.deriveMechanisms();
    this.deriveShape();
    for (let i = 0; i < this.pool.count; i++) this.refreshDrop(i);
  }

  /** The traffic's spray (spray.ts) on top of the rain's micro-droplets: micro-droplets of SPRAY_DIAMETER, through the bent normal. */
  private deriveSpray(): void {
    const p = this.current;
    const g = this.glass;
    const rain = this.rainMist;
    const own = p.trafficDistance > 0; // the user's vehicle wins over the scene's
    const distance = own ? p.trafficDistance : this.scene[0];
    const area = own ? p.trafficVehicleArea : this.scene[1];
    const spray = rain[3] * sprayDeposition(distance, area, p.roadFilmDepth * 1e-3, kmh(p.carSpeed), g.tilt);
    const sprayDrops = spray / ((Math.PI / 6) * SPRAY_DIAMETER ** 3);
    this.mist.sprayVolumeRate = spray;
    this.mist.volumeRate = rain[0] + spray;
    this.mist.impactRate = rain[1] + sprayDrops;
    this.mist.coverageRate = rain[2] + sprayDrops * Math.PI * (SPRAY_DIAMETER / Math.cbrt(4)) ** 2;
    this.sprayPerStep = spray * g.width * g.height * this.dt;
    this.spawning[1] = this.sprayPerStep > 0 ? 1 : 0;
  }

  /**
   * The vehicle ahead that the scene behind the glass knows (the widget's road scene sets its
   * nearest car each frame): distance m (0: none) and frontal area m². It sprays while
   * `trafficDistance` is 0; a trafficDistance you set (> 0) wins, with your trafficVehicleArea. The
   * parameters stay what you set. Allocates nothing and recomputes only the spray; a bad value is
   * reported and the previous one kept.
   */
  setSceneTraffic(distance: number, area: number): SetResult {
    const d = PARAM_SPECS.trafficDistance;
    const a = PARAM_SPECS.trafficVehicleArea;
    const none = distance === 0;
    if (!(typeof distance === 'number' && distance >= d.min && distance <= d.max) || !(none || (typeof area === 'number' && area >= a.min && area <= a.max))) {
      const message = `setSceneTraffic: the distance must be in [${d.min}, ${d.max}] m and the area in [${a.min}, ${a.max}] m², got ${describeValue(distance)} m, ${describeValue(area)} m²; keeping ${this.scene[0]} m, ${this.scene[1]} m²`;
      this.warn(message);
      return { ok: false, message };
    }
    if (distance !== this.scene[0] || (!none && area !== this.scene[1])) {
      this.scene[0] = distance;
      if (!none) this.scene[1] = area;
      this.deriveSpray();
    }
    return SET_OK;
  }

  /** The vehicle the spray comes from: [distance m (0: none), frontal area m²], the parameters' when trafficDistance > 0, else the scene's (setSceneTraffic()). */
  get traffic(): readonly [number, number] {
    const p = this.current;
    return p.trafficDistance > 0 ? [p.trafficDistance, p.trafficVehicleArea] : [this.scene[0], this.scene[1]];
  }

  /** Configures the mechanisms beyond the paper (each off reproduces the paper's model exactly). */
  private deriveMechanisms(): void {
    const p = this.current;
    const g = this.glass;
    const x = this.extra;
    const ta = this.advancing;
    const tr = this.receding;
    const ts = this.staticAngle;
    const hysteresis = Math.cos(tr) - Math.cos(ta);
    x[0] = hysteresis > 0 ? 1 / hysteresis : 0;
    // the cap's footprint is its sphere's radius ρ beyond 90°, its contact radius ρ sin θ
    x[1] = p.dropShape === 'cap' && ts > 0.5 * Math.PI ? Math.sin(ts) : 1;
    x[2] = 1 - Math.cos(ts);
    x[3] = p.wetTrails === 'on' && p.recedingAngle < p.wetRecedingLimit ? 1 : 0;
    x[4] = 1 - p.wetRetention;
    if (p.contactAngleSpread > 0) this.contactField.configure(p.seed, p.contactAngleSpread * DEG, p.contactCorrelationLength * 1e-3, ta, tr);
    else this.contactField.disable();
    const up = kmh(p.carSpeed) * p.airflowFactor;
    this.airflow.configure(p.airflowModel === 'windshield', up, kmh(p.crosswind), g.tilt, g.width, g.height, p.roofSpeedup, p.pillarSpill);
    this.gusts.configure(p.seed, p.turbulenceIntensity, p.turbulenceLength, kmh(p.crosswind), up, g.width, g.height);
    this.wetness.configure(p.wetTrails === 'on', g.width, g.height, p.wetDryingTime, p.wetRetention);
    x[5] = this.airflow.enabled ? 1 : 0;
    x[6] = this.gusts.enabled ? 1 : 0;
    x[7] = this.contactField.enabled ? 1 : 0;
    x[8] = this.wetness.enabled ? 1 : 0;
    x[9] = Math.SQRT2 * this.gusts.bound;
    x[18] = this.gusts.rate;
    x[19] = this.contactField.enabled ? this.contactField.lineSlope : 0;
    x[10] = p.splash === 'on' ? 1 : 0;
    x[11] = p.splashThreshold;
    x[12] = p.detachment === 'on' && g.curvatureRadius > 0 ? 1 : 0;
    x[13] = p.pearling === 'on' ? 1 : 0;
    x[14] = (criticalCapillaryNumber(tr, p.pearlingLogRatio) * SURFACE_TENSION) / WATER_VISCOSITY;
    x[15] = p.pearlingTailWidth;
    x[16] = MIN_PEARL_WIDTH;
    x[17] = RAYLEIGH_WAVELENGTH;
    x[20] = p.mistDiameter;
    x[21] = p.stretchPerSpeed;
    x[22] = p.maxStretch;
    if (x[13] === 0) this.pool.shape.fill(0);
    // K = We^½ Re^¼ grows with D (v_n does): tabulate v_n over the particle sizes
    const t = this.splashSpeeds;
    const d0 = Math.max(p.mistDiameter, p.dropDiameterMin);
    const span = Math.max(p.dropDiameterMax - d0, 1e-9);
    for (let k = 0; k <= SPLASH_SAMPLES; k++) t[k] = normalClosingSpeed(d0 + (span * k) / SPLASH_SAMPLES, kmh(p.carSpeed), g.tilt);
    t[SPLASH_SAMPLES + 1] = d0;
    t[SPLASH_SAMPLES + 2] = SPLASH_SAMPLES / span;
  }

  /**
   * The shape and force constants refreshDrop() scales by the volume, from the parameters: the
   * same expressions as capGeometry(), retentionForce(), boundaryLayerFactor() and
   * rollingResistance() of forces.ts, split where their arithmetic allows (bit for bit:
   * tests/sim/forces.test.ts compares the cached coefficients with those functions).
   */
  private deriveShape(): void {
    const p = this.current;
    const k = this.shapeK;
    const theta = this.staticAngle > CAP_MIN_ANGLE ? this.staticAngle : CAP_MIN_ANGLE;
    const c = Math.cos(theta);
    const s = Math.sin(theta);
    k[0] = p.dropShape === 'cap' ? 1 : 0;
    k[1] = Math.PI * (2 + c) * (1 - c) * (1 - c);
    k[2] = s;
    k[3] = theta >= Math.PI / 2 ? 1 : 0;
    k[4] = 1 - c;
    k[5] = theta - s * c;
    k[6] = p.retentionCoefficient * SURFACE_TENSION * 2;
    k[7] = Math.cos(this.receding) - Math.cos(this.advancing);
    k[8] = p.boundaryLayerHeight * 1e-3;
    k[9] = p.boundaryLayerExponent;
    k[10] = p.rollingCoefficient * WATER_VISCOSITY;
  }

  /**
   * Caches drop i's radius, mass and force coefficients from its volume (and unsettles it). Runs
   * for every merge, pearl and impact: it calls no function with a float (see the header).
   */
  private refreshDrop(i: number): void {
    const pool = this.pool;
    const k = this.shapeK;
    const vol = pool.volume[i];
    let footprint: number;
    let contact: number;
    let h: number;
    let frontal: number;
    if (k[0] === 1) {
      // capGeometry(): ρ from V = (π/3) ρ³ (2 + cos θ)(1 − cos θ)²
      const rho = Math.cbrt((3 * vol) / k[1]);
      contact = rho * k[2];
      footprint = k[3] === 1 ? rho : contact;
      h = rho * k[4];
      frontal = rho * rho * k[5];
    } else {
      // the paper's hemisphere (hemisphereRadius(), frontalArea()): footprint = contact = height = R
      const r = Math.cbrt((1.5 * vol) / Math.PI);
      footprint = r;
      contact = r;
      h = r;
      frontal = 0.5 * Math.PI * r * r;
    }
    pool.radius[i] = footprint;
    pool.height[i] = h;
    pool.mass[i] = WATER_DENSITY * vol;
    pool.retention[i] = k[6] * contact * k[7];
    const s = h < k[8] ? Math.pow(h / k[8], k[9]) : 1;
    pool.windFactor[i] = s;
    // D = ½ ρ_a C_D S s² |V| V with S the frontal area: dragForce() with C_D and |V| left out
    pool.dragFactor[i] = 0.5 * AIR_DENSITY * frontal * s * s;
    pool.rolling[i] = k[10] * h;
    pool.settled[i] = 0;
  }

  /**
   * Adds a drop; returns its id, or −1 (with a warning) when the input is invalid or the pool is
   * full. Volumes in m³, positions in m, velocities in m/s; a velocity faster than MAX_DROP_SPEED
   * is scaled down to it (with a warning).
   */
  addDrop(options: AddDropOptions): number {
    let u: unknown, v: unknown, volume: unknown, velocityU: unknown, velocityV: unknown;
    try {
      if (options === null || typeof options !== 'object') throw new TypeError(`expected { u, v, volume }, got ${describeValue(options)}`);
      ({ u, v, volume, velocityU, velocityV } = options);
    } catch (error) {
      this.warn(`addDrop: ${errorText(error)}; no drop added`);
      return -1;
    }
    let vu = velocityU ?? 0;
    let vv = velocityV ?? 0;
    if (!isFiniteNumber(u) || !isFiniteNumber(v) || !isFiniteNumber(volume) || !isFiniteNumber(vu) || !isFiniteNumber(vv) || !(volume > 0)) {
      this.warn(`addDrop: u, v, volume and velocity must be finite numbers and volume > 0 (got u=${describeValue(u)}, v=${describeValue(v)}, volume=${describeValue(volume)}, velocity=(${describeValue(vu)}, ${describeValue(vv)}))`);
      return -1;
    }
    const speed = Math.hypot(vu, vv);
    if (speed > MAX_DROP_SPEED) {
      this.warn(`addDrop: velocity (${vu}, ${vv}) m/s is faster than ${MAX_DROP_SPEED} m/s; scaled down to that speed`);
      vu *= MAX_DROP_SPEED / speed;
      vv *= MAX_DROP_SPEED / speed;
    }
    const g = this.glass;
    if (u < -0.5 * g.width || u > 0.5 * g.width || v < 0 || v > g.height) {
      this.warn(`addDrop: (${u}, ${v}) m is off the glass [${-0.5 * g.width}, ${0.5 * g.width}] × [0, ${g.height}]`);
      return -1;
    }
    this.pool.clock[0] = this.simulatedTime;
    const i = this.pool.push(u, v, vu, vv, volume);
    if (i < 0) {
      this.warn(`addDrop: the pool is full (${this.pool.capacity} drops)`);
      return -1;
    }
    this.refreshDrop(i);
    this.budget.addedCount++;
    this.budget.addedVolume += volume;
    this.budget.onGlassCount = this.pool.count;
    this.budget.onGlassVolume += volume;
    this.largestRadius = Math.max(this.largestRadius, this.pool.radius[i]);
    return this.pool.id[i];
  }

  /** Drop i (0 ≤ i < pool.count) as a plain object, written into `out` when given. */
  getDrop(i: number, out: DropState = { id: 0, u: 0, v: 0, velocityU: 0, velocityV: 0, volume: 0, radius: 0, pinned: false }): DropState {
    const p = this.pool;
    out.id = p.id[i];
    out.u = p.posU[i];
    out.v = p.posV[i];
    out.velocityU = p.velU[i];
    out.velocityV = p.velV[i];
    out.volume = p.volume[i];
    out.radius = p.radius[i];
    out.pinned = p.pinned[i] === 1;
    return out;
  }

  /** Index of the drop with this id, or −1 (O(n)). */
  indexOf(id: number): number {
    const ids = this.pool.id;
    for (let i = 0; i < this.pool.count; i++) if (ids[i] === id) return i;
    return -1;
  }

  /** Removes every drop, zeroes the budget and time, parks the wiper and restarts the seed's stream. */
  reset(): void {
    this.pool.clear();
    for (const k of Object.keys(this.budget) as (keyof WaterBudget)[]) this.budget[k] = 0;
    this.simulatedTime = 0;
    this.steps = 0;
    this.accumulator = 0;
    this.largestRadius = 0;
    this.maxSweep = 0;
    this.droppedTime = 0;
    this.reseedStreams();
    this.wiper.reset();
    this.wetness.clear();
    this.splashes.clear();
  }

  /**
   * Advances by a frame's duration (s): fixed steps from an accumulator, at most maxSubsteps per
   * call; a delta above maxFrameDelta is clamped and a bad one (NaN, negative) counts as 0.
   * Returns the number of steps taken.
   */
  update(frameSeconds: number): number {
    const p = this.current;
    let delta = frameSeconds;
    if (typeof delta !== 'number' || !Number.isFinite(delta) || delta < 0) {
      this.warn(`update: frame delta ${describeValue(frameSeconds)} is not a finite non-negative number; using 0`);
      delta = 0;
    }
    if (delta > p.maxFrameDelta) delta = p.maxFrameDelta;
    this.accumulator += delta * p.timeScale;
    const threshold = this.dt * (1 - 1e-9); // absorbs round-off so equal totals give equal steps
    let n = 0;
    let work = 0;
    while (this.accumulator >= threshold && n < p.maxSubsteps) {
      if (n > 0 && work >= this.workBudget) {
        this.droppedTime += this.accumulator;
        if (!this.warnedWork) {
          this.warnedWork = true;
          this.warn(`update: a frame reached the work budget of ${this.workBudget} drop updates after ${n} steps; the rest of its time (${this.accumulator.toFixed(4)} s) was dropped, so the simulation runs slower than real time while this lasts (reported once; see droppedSeconds)`);
        }
        this.accumulator = 0;
        break;
      }
      const impactsBefore = this.impactsDrawn;
      const pairsBefore = this.pairTests;
      this.step();
      work += this.pool.count + (this.impactsDrawn - impactsBefore) + Math.floor((this.pairTests - pairsBefore) / PAIR_TESTS_PER_UNIT);
      this.accumulator -= this.dt;
      n++;
    }
    if (this.accumulator >= threshold) this.accumulator = 0; // over the substep cap: drop the rest
    if (this.accumulator < 0) this.accumulator = 0;
    return n;
  }

  /**
   * One fixed step of `timeStep` seconds. Never throws. The stages run in order and each leaves
   * the pool consistent; if one throws (a bug: inputs are checked when they arrive), the stages
   * before it have applied, the ones after it are skipped, and the clean-up still runs (merged-away
   * and non-finite drops removed, the budget recounted), so time advances with a step that is part
   * done, never with a broken pool. The failure is reported with the stage's name.
   */
  step(): void {
    let stage = 0;
    this.pool.clock[0] = this.simulatedTime; // the birth time of the drops this step adds
    try {
      this.wiper.step(); // wiper kinematics
      this.dead.fill(0, 0, this.pool.count); // nothing has merged away or left yet this step
      stage = 1;
      this.integrate(); // forces → semi-implicit integration on the surface
      stage = 2;
      if (this.wiper.pushing) this.wiper.carry(this.pool); // the blade pushes the drops it meets
      stage = 3;
      if (this.pool.count > 1) {
        this.hash(); // counting-sort grid of drop centres
        stage = 4;
        this.merge(); // coalescence of touching drops
      }
      stage = 5;
      if (this.extra[13] === 1) this.shedPearls(); // cusps leave pearls behind
      stage = 6;
      this.spawn(); // rain impacts
      stage = 7;
      this.cull(); // remove dead and departed drops, update render fields and the budget
    } catch (error) {
      this.stepFailed(stage, error);
    }
    this.simulatedTime += this.dt;
    this.steps++;
  }

  private stepFailed(stage: number, error: unknown): void {
    const names = ['wiper', 'integrate', 'wiper push', 'neighbour grid', 'merge', 'pearls', 'rain', 'clean-up'];
    let reason = 'unknown error';
    try {
      reason = error instanceof Error ? error.message : describeValue(error);
    } catch {
      // a hostile error object: keep the generic reason
    }
    const skipped = stage < 7 ? `the stages after ${names[stage]} were skipped this step, the clean-up ran` : 'the pool was left as the clean-up found it';
    this.warn(`step ${this.steps} failed in ${names[stage]} (${reason}); the stages before it applied, ${skipped}`);
    if (stage < 7) {
      try {
        this.cull();
      } catch {
        // nothing more can be done this step; the next step's clean-up tries again
      }
    }
  }

  /**
   * Forces and integration. Tangential gravity and drag drive the drop; hysteresis pins it while
   * the driving force stays below the retention force (static friction) and opposes its motion
   * otherwise (kinetic friction). Drag and rolling resistance are integrated implicitly (linear
   * in the velocity over a step), so tiny drops are stable at any step.
   */
  private integrate(): void {
    const dt = this.dt;
    const pool = this.pool;
    const n = pool.count;
    const { posU, posV, velU, velV, mass, retention, dragFactor, windFactor, rolling, radius, height, pinned, wiped, settled } = pool;
    const rc = this.glass.curvatureRadius;
    const gCosTilt = GRAVITY * this.cosTilt;
    const gv = -GRAVITY * this.sinTilt;
    const airU = this.airU;
    const airV = this.airV;
    const drag = this.dragTable;
    const dragValues = drag.values;
    const dragBits = drag.bits;
    const dragWords = drag.words;
    const dragHigh = drag.high;
    const dragLow = drag.low;
    const dragFirst = (1023 + DragTable.MIN_EXPONENT) << 6;
    const dragLast = DragTable.SIZE - 1;
    // the mechanisms beyond the paper; each off leaves the paper's arithmetic as it is
    const x = this.extra;
    const flow = this.airflow;
    const flowOn = x[5] === 1;
    const gust = this.gusts;
    const gustOn = x[6] === 1;
    if (gustOn) {
      gust.now[0] = this.simulatedTime;
      gust.step();
    }
    const gustReach = x[9];
    const gustRate = x[18];
    const lineSlope = x[19];
    const now = this.simulatedTime;
    const calmUntil = pool.calmUntil;
    const field = this.contactField;
    const fieldOn = x[7] === 1;
    const wet = this.wetness;
    const wetWrites = x[3] === 1;
    // a field nothing has wetted reads 0 everywhere (coated glass with wet trails on): not read
    const wetOn = x[8] === 1 && (wetWrites || !wet.dry);
    if (wetOn) wet.input[0] = this.simulatedTime;
    const detach = x[12] === 1;
    const pull = SURFACE_TENSION * Math.PI; // γ π: the gradient force per R_c² ∇cos θ
    const sums = this.sums;
    sums[0] = 0;
    let maxR = 0;
    let maxSweep2 = 0;
    let carried = 0;
    for (let i = 0; i < n; i++) {
      const r = radius[i];
      if (r > maxR) maxR = r;
      sums[0] += r;
      if (wiped[i] === 1) {
        carried = 1;
        continue; // the blade moves it
      }
      // still pinned as last checked (1, 2); 3 is pinned where a gust may still depin it: its
      // forces are checked again once a gust could have changed enough (calmUntil), and it has
      // not moved, so it need not search
      if (settled[i] === 1 || settled[i] === 2) continue;
      if (settled[i] === 3 && calmUntil[i] > now) continue;
      const m = mass[i];
      const gu = rc > 0 ? gCosTilt * bendSine(posU[i] / rc) : 0; // towards the lower sides of the bulge
      let vu = velU[i];
      let vv = velV[i];
      // the air at the drop (aU, aV) and the extra force on it (eU, eV)
      // `+`: where the loop runs as on-stack-replacement code, it makes the local a float once, and
      // the airflow's float merged with it below is not boxed (see the header); elsewhere it is nothing
      let aU = +airU;
      let aV = +airV;
      let eU = 0;
      let eV = 0;
      if (flowOn) {
        flow.airFor(posU, posV, i);
        aU = flow.result[0];
        aV = flow.result[1];
      }
      if (gustOn) {
        gust.gustFor(posU, posV, i);
        aU += gust.result[0];
        aV += gust.result[1];
      }
      const contact = r * x[1];
      if (fieldOn) {
        // the wettability gradient pulls towards more wettable glass: γ π R_c² ∇cos θ_s
        field.gradientFor(posU, posV, i);
        eU = pull * contact * contact * field.result[1];
        eV = pull * contact * contact * field.result[2];
      }
      // air velocity relative to the drop; eq. 4 scales it inside the boundary layer
      const relU = aU - vu;
      const relV = aV - vv;
      const rel = Math.sqrt(relU * relU + relV * relV);
      // D = ½ ρ_a C_D(Re) S V'² along the relative wind, V' = s |V|: linear in V with kDrag, kg/s
      let kDrag = 0;
      if (rel > 0) {
        // C_D(Re): DragTable.lookup(), inline (see there)
        const re = reynolds(rel * windFactor[i], height[i]);
        dragBits[0] = re;
        const high = dragWords[dragHigh];
        let k = (high >>> 14) - dragFirst;
        let f = (high & 0x3fff) * (1 / 16384) + dragWords[dragLow] * (1 / 70368744177664);
        if (k < 0) {
          k = 0;
          f = 0;
        } else if (k >= dragLast) {
          k = dragLast - 1;
          f = 1;
        }
        const table = dragValues[k] + f * (dragValues[k + 1] - dragValues[k]);
        kDrag = dragFactor[i] * (re < 0.1 ? 24 / re + 0.52 * re : table) * rel;
      }
      // driving force on the drop as it moves now, N
      let fu = m * gu + kDrag * relU + eU;
      let fv = m * gv + kDrag * relV + eV;
      let dirU: number;
      let dirV: number;
      const speed = Math.sqrt(vu * vu + vv * vv);
      const atRest = speed === 0 || pinned[i] === 1;
      if (atRest) {
        const f = Math.sqrt(fu * fu + fv * fv);
        dirU = f > 0 ? fu / f : 0;
        dirV = f > 0 ? fv / f : 1;
      } else {
        dirU = vu / speed;
        dirV = vv / speed;
      }
      if (wetOn) {
        // wet glass ahead pulls the drop onto it, γ (1 − cos θ_s) ∫ w n̂ dl, and lowers its retention
        wet.input[1] = contact;
        wet.input[2] = dirU;
        wet.input[3] = dirV;
        wet.sampleFor(posU, posV, i);
        eU += SURFACE_TENSION * x[2] * wet.result[1];
        eV += SURFACE_TENSION * x[2] * wet.result[2];
        fu += SURFACE_TENSION * x[2] * wet.result[1];
        fv += SURFACE_TENSION * x[2] * wet.result[2];
      }
      let fRet = retention[i];
      if (fieldOn) {
        // the advancing angle where the line advances, the receding one where it recedes
        field.input[0] = dirU;
        field.input[1] = dirV;
        field.input[2] = contact;
        field.hysteresisFor(posU, posV, i);
        fRet = retention[i] * field.result[0] * x[0];
      }
      if (wetOn) fRet *= 1 - wet.result[0] * x[4]; // 1 − w (1 − f_wet) (wetness.ts retentionFactor)
      if (atRest) {
        // hysteresis pins the drop until gravity + drag exceed the retention force (N)
        const f = Math.sqrt(fu * fu + fv * fv);
        if (f <= fRet) {
          velU[i] = 0;
          velV[i] = 0;
          pinned[i] = 1;
          // held this step; settles at the end of it, after its neighbour search, unless a gust
          // could still depin it
          settled[i] = 2;
          if (gustOn) {
            // A gust that changes the air at the drop by δ changes the drag by at most
            // E = 2 (kDrag/V)(V + δ) δ: D(W) = k(|W|) W with k = kDrag at |W|, and as Re grows C_D
            // falls while C_D Re rises, so |∂D/∂W| ≤ 2 k(|W|) ≤ 2 kDrag |W|/V. On a contact-angle
            // field the retention depends on the drive's direction too: for E ≤ |F| the drive turns
            // by at most (π/2) E/|F|, which moves the front and rear points by R_c times that and
            // changes the retention by at most `slack` E/|F|. The drop holds while
            // |F| + E + slack E/|F| ≤ F_ret: for every change of the air up to `calm`.
            const slack = fieldOn ? retention[i] * x[0] * contact * lineSlope * (0.5 * Math.PI) : 0;
            let budget = fRet - f;
            if (slack > 0) budget = f > 0 ? Math.min(budget / (1 + slack / f), f) : 0;
            const k2 = rel > 0 ? (2 * kDrag) / rel : 0;
            const calm = k2 > 0 && budget > 0 ? 0.5 * (Math.sqrt(rel * rel + (4 * budget) / k2) - rel) : 0;
            // the air at it can change by no more than its gust now plus the strongest there can be
            const gustU = gust.result[0];
            const gustV = gust.result[1];
            if (!(calm > Math.sqrt(gustU * gustU + gustV * gustV) + gustReach)) {
              // a gust can depin it, but not before the air has changed by `calm`, which takes
              // calm / gustRate at least (the margin covers rounding). On wet glass its retention
              // changes with the film: checked every step.
              settled[i] = 3;
              if (wetOn) calmUntil[i] = now;
              else calmUntil[i] = now + (calm / gustRate) * (1 - 1e-6);
            }
          }
          continue;
        }
        vu = 0;
        vv = 0;
        pinned[i] = 0;
        settled[i] = 0;
      }
      // v' = (v + dt/m (m g + kDrag V_air + F_extra − F_ret dir)) / (1 + dt/m (kDrag + c μ R))
      const invM = dt / m;
      const denom = 1 + invM * (kDrag + rolling[i]);
      const nu = (vu + invM * (m * gu + kDrag * aU + eU - fRet * dirU)) / denom;
      const nv = (vv + invM * (m * gv + kDrag * aV + eV - fRet * dirV)) / denom;
      if (nu * dirU + nv * dirV <= 0) {
        // retention stopped the drop within the step: it is pinned until the drive beats it again
        velU[i] = 0;
        velV[i] = 0;
        pinned[i] = 1;
        continue;
      }
      if (detach && nu * nu > gCosTilt * Math.cos(posU[i] / rc) * rc) {
        // N = m (g cos φ cos α − u̇²/R_c) < 0 (glass.ts normalForce): the drop flies off the convex glass
        const b = this.budget;
        b.removedCount++;
        b.removedVolume += pool.volume[i];
        b.detachedCount++;
        b.detachedVolume += pool.volume[i];
        this.dead[i] = 1;
        continue;
      }
      velU[i] = nu;
      velV[i] = nv;
      posU[i] += nu * dt;
      posV[i] += nv * dt;
      if (wetWrites) {
        wet.input[1] = contact;
        wet.wetFor(posU, posV, i);
      }
      const sweep2 = nu * nu + nv * nv;
      if (sweep2 > maxSweep2) maxSweep2 = sweep2;
    }
    this.largestRadius = maxR;
    this.grid.radiusSum[0] = sums[0];
    this.maxSweep = Math.sqrt(maxSweep2) * dt;
    // every drop not integrated is at rest (pinned) or carried by the blade, which sets its velocity
    this.sweepFromIntegration = carried === 0;
  }

  /**
   * Sorts drop centres into a grid whose cells are two small-drop diameters wide (grid.ts): few
   * drops search (only active and large ones), so coarse cells that are cheap to rebuild win.
   */
  private hash(): void {
    const pool = this.pool;
    this.grid.rebuild(pool.posU, pool.posV, pool.radius, pool.settled, pool.count);
  }

  /**
   * Coalescence (§3.7): drops whose contact circles overlap — or that a fast drop swept over
   * during the step — merge. Laplace pressure 2γ/R is higher in the smaller drop, so it empties
   * into the larger: volume conserved exactly, momentum conserved, centre at the centre of mass.
   *
   * Settled drops have neither moved nor grown, so two of them cannot have come into contact: only
   * active drops search. An active drop searches for small neighbours (radius ≤ smallRadius) around
   * the segment it covered this step; a large drop, settled or not, searches for every neighbour
   * whose segment may reach it. Every touching pair is thus found in O(active · cells). A small
   * neighbour is no wider than the grid's smallReach, raised as merges grow small drops, so the
   * searches reach that far, not the whole smallRadius.
   */
  private merge(): void {
    const pool = this.pool;
    const n = pool.count;
    const { posU, posV, velU, velV, radius, settled, volume, mass, pinned, wiped } = pool;
    const budget = this.budget;
    const dead = this.dead;
    // the running reach in a slot: as a local, TurboFan kept it tagged and boxed each raise (16 B)
    const reachSlot = this.reachSlot;
    // the floats the search needs, set in the loop's setup pass (see the header): [0] dt, [1] the
    // small drops' radius, [2] the longest distance a drop covered this step (integrated ones, and
    // those the blade carried), [3] 1 / cell size, [4, 5] the grid's origin, [6] the longest
    // segment (below)
    const frame = this.mergeFrame;
    const grid = this.grid;
    const { cellStart, sorted, cellOf, cols, rows } = grid;
    const lastCol = cols - 1;
    const lastRow = rows - 1;
    const maxPairs = this.maxPairTests;
    let pairs = 0;
    // The drops that search are the active ones and the large ones: the grid lists them as it
    // sorts, and a merge that makes a drop further on active adds it (late). When they are most of
    // the drops every drop is looked at instead (the lists cost more than they save then). The
    // order is the same.
    const searchers = grid.searchers;
    const searcherCount = grid.searcherCount;
    const listed = 4 * searcherCount < n;
    const late = this.lateSearchers;
    let lateCount = 0;
    let nextSearcher = 0;
    let nextLate = 0;
    let i = -1;
    let pass = 0; // 0 the empty first pass, 1 the setup pass, then the drops
    for (;;) {
      if (pass !== 2) {
        if (pass === 0) {
          pass = 1; // the empty first pass (see the header)
          continue;
        }
        pass = 2;
        const dt = this.dt;
        frame[0] = dt;
        frame[1] = grid.smallRadius;
        frame[2] = Math.max(this.maxSweep, this.wiper.carrySweepSlot[0]);
        frame[3] = grid.invCellSize;
        frame[4] = grid.originU;
        frame[5] = grid.originV;
        reachSlot[0] = grid.smallReach;
        // No drop's segment is longer than frame[6] (a merge averages velocities, so it stays one):
        // two drops whose centres are touch + that apart or more cannot meet(), which is then
        // skipped. While the blade pushes nothing, the integration's longest sweep is it: every
        // other drop is pinned.
        if (!this.sweepFromIntegration || this.wiper.pushing) {
          let fastest2 = 0;
          for (let k = 0; k < n; k++) {
            const s2 = velU[k] * velU[k] + velV[k] * velV[k];
            if (s2 > fastest2) fastest2 = s2;
          }
          frame[6] = Math.sqrt(fastest2) * dt;
        } else frame[6] = this.maxSweep;
        continue;
      }
      if (listed) {
        // the lower of the two sorted lists' next indices
        if (nextSearcher < searcherCount && (nextLate >= lateCount || searchers[nextSearcher] <= late[nextLate])) {
          i = searchers[nextSearcher++];
          if (nextLate < lateCount && late[nextLate] === i) nextLate++;
        } else if (nextLate < lateCount) i = late[nextLate++];
        else break;
      } else if (++i >= n) break;
      if (pairs >= maxPairs) {
        // the drops not searched stay active, so that they search next step instead of settling
        for (let k = i; k < n; k++) if (settled[k] === 2) settled[k] = 0;
        this.pairBudgetReached(pairs);
        break;
      }
      // most drops are settled and small: decided from two arrays before a third is read
      const st = settled[i];
      const active = st !== 1 && st !== 3; // 3: pinned and unmoved, forces rechecked
      const r = radius[i];
      const small = frame[1];
      if ((!active && r <= small) || dead[i]) continue;
      const dt = frame[0];
      const maxSweep = frame[2];
      const invCell = frame[3];
      const originU = frame[4];
      const originV = frame[5];
      const bound = frame[6];
      const sweep = Math.sqrt(velU[i] * velU[i] + velV[i] * velV[i]) * dt;
      // small neighbours i can meet are within r + smallReach of its segment (one that meets i
      // along its own, faster path finds i in its own search); a large drop also waits for any
      // active drop whose segment ends up to maxSweep away
      const smallReach = reachSlot[0];
      const reach = r > small ? 2 * r + sweep + maxSweep + smallReach : r + smallReach;
      // every drop with a centre within `reach` of i's segment: the cells of the segment's bounding box grown by it
      const u1 = posU[i];
      const v1 = posV[i];
      const u0 = u1 - velU[i] * dt;
      const v0 = v1 - velV[i] * dt;
      // (countCells()'s arithmetic; truncation is floor where it matters: below 0 is clamped to 0)
      let cx0 = ((Math.min(u0, u1) - reach - originU) * invCell) | 0;
      let cx1 = ((Math.max(u0, u1) + reach - originU) * invCell) | 0;
      let cy0 = ((Math.min(v0, v1) - reach - originV) * invCell) | 0;
      let cy1 = ((Math.max(v0, v1) + reach - originV) * invCell) | 0;
      if (cx0 < 0) cx0 = 0;
      if (cy0 < 0) cy0 = 0;
      if (cx1 > lastCol) cx1 = lastCol;
      if (cy1 > lastRow) cy1 = lastRow;
      // a row's cells cx0 … cx1 are one run of `sorted` (the grid is sorted by cell): scan it in one loop
      let ui = posU[i];
      let vi = posV[i];
      let ri = radius[i];
      search: for (let cy = cy0; cy <= cy1; cy++) {
        const first = cy * cols + cx0;
        const last = cy * cols + cx1;
        const start = cellStart[first];
        const end = cellStart[last + 1];
        for (let s = start; s < end; s++) {
          const j = sorted[s];
          if (j === i || dead[j]) continue;
          // the margin covers the rounding of this test against meet()'s
          const du = posU[j] - ui;
          const dv = posV[j] - vi;
          const far = (ri + radius[j] + bound) * (1 + 1e-9);
          if (du * du + dv * dv >= far * far) continue;
          if (this.meet(i, j)) {
            // Merge them into the larger (the smaller drop, of higher Laplace pressure, empties into
            // it). Written into the loop: merges can be so rare (a few a step on a parked glass)
            // that a function of their own stayed in V8's baseline tier, which boxes every float.
            const kept = volume[i] >= volume[j] ? i : j;
            const gone = kept === i ? j : i;
            const mb = mass[kept];
            const ms = mass[gone];
            const mt = mb + ms;
            posU[kept] = (mb * posU[kept] + ms * posU[gone]) / mt;
            posV[kept] = (mb * posV[kept] + ms * posV[gone]) / mt;
            velU[kept] = (mb * velU[kept] + ms * velU[gone]) / mt;
            velV[kept] = (mb * velV[kept] + ms * velV[gone]) / mt;
            volume[kept] += volume[gone];
            pinned[kept] = pinned[kept] & pinned[gone];
            wiped[kept] = wiped[kept] | wiped[gone];
            settled[kept] = 0;
            budget.mergedCount++;
            budget.mergedVolume += volume[gone];
            volume[gone] = 0;
            dead[gone] = 1;
            this.refreshDrop(kept);
            const grown = radius[kept];
            if (grown > this.largestRadius) this.largestRadius = grown;
            if (grown <= small && grown > reachSlot[0]) reachSlot[0] = grown;
            // j is active now: if no list holds it yet, it searches when its index comes
            if (listed && kept > i && !contains(searchers, nextSearcher, searcherCount, kept) && !contains(late, nextLate, lateCount, kept)) {
              let k = lateCount++;
              for (; k > nextLate && late[k - 1] > kept; k--) late[k] = late[k - 1];
              late[k] = kept;
            }
            if (kept !== i) {
              // i emptied into j: the cells visited are those up to j's
              const c = cellOf[j];
              pairs += c - first + 1 + cellStart[c + 1] - start;
              break search;
            }
            ui = posU[i]; // i grew and moved to the centre of mass
            vi = posV[i];
            ri = radius[i];
          }
        }
        pairs += last - first + 1 + end - start; // the cells visited and the drops in them
      }
    }
    this.pairTests += pairs;
  }

  private pairBudgetReached(pairs: number): void {
    if (this.warnedPairs) return;
    this.warnedPairs = true;
    this.warn(`merge: ${pairs} neighbour tests in one step reached the work budget of ${this.maxPairTests}; the rest of the step's merging waits for the next step (reported once)`);
  }

  /**
   * Do drops a and b touch, now or along the segment the faster of them covered this step? If
   * they do, the moving one is put back where it met the other, the point the merge starts from.
   */
  private meet(a: number, b: number): boolean {
    const dt = this.dt;
    const { posU, posV, velU, velV, radius } = this.pool;
    const sa = velU[a] * velU[a] + velV[a] * velV[a];
    const sb = velU[b] * velU[b] + velV[b] * velV[b];
    const m = sa >= sb ? a : b; // the one whose path we follow
    const o = m === a ? b : a;
    const su = velU[m] * dt;
    const sv = velV[m] * dt;
    const u0 = posU[m] - su;
    const v0 = posV[m] - sv;
    const len2 = su * su + sv * sv;
    let t = len2 > 0 ? ((posU[o] - u0) * su + (posV[o] - v0) * sv) / len2 : 1;
    if (t < 0) t = 0;
    else if (t > 1) t = 1;
    const du = posU[o] - (u0 + t * su);
    const dv = posV[o] - (v0 + t * sv);
    const touch = radius[a] + radius[b];
    if (du * du + dv * dv >= touch * touch) return false;
    posU[m] = u0 + t * su;
    posV[m] = v0 + t * sv;
    return true;
  }

  /**
   * Pearling (pearling.ts): a drop running faster than the cusp's onset U_p = 2 U_c draws a tail of
   * width w = 2R_c β (1 − U_p/U) that takes its water at Q = (π w²/8) U; each V_p = (π w²/8) 4.51 w
   * of it (w at least MIN_PEARL_WIDTH) becomes a pearl at rest just behind the drop, clear of it.
   * Runs after the merge stage, so a pearl first meets its drop's next segment, which leads away.
   */
  private shedPearls(): void {
    const dt = this.dt;
    const pool = this.pool;
    const n = pool.count;
    const { posU, posV, velU, velV, volume, radius, settled, wiped, tail } = pool;
    const dead = this.dead;
    const x = this.extra;
    const onset = CUSP_FACTOR * x[14];
    const tailScale = 2 * x[1] * x[15]; // 2 β R_c / footprint radius
    // pearling.ts's constants from slots: an imported binding is a tagged value to the optimiser,
    // and `w > MIN_PEARL_WIDTH ? w : MIN_PEARL_WIDTH` would box w for every shedding drop (and so
    // would a local set before the loop: the smallest width is read in it)
    const wavelength = x[17];
    const b = this.budget;
    for (let i = 0; i < n; i++) {
      if (settled[i] !== 0 || dead[i] === 1 || wiped[i] === 1) continue;
      const vu = velU[i];
      const vv = velV[i];
      const speed = Math.sqrt(vu * vu + vv * vv);
      if (!(speed > onset)) continue;
      const w = radius[i] * tailScale * (1 - onset / speed);
      tail[i] += ((Math.PI * w * w) / 8) * speed * dt;
      const wp = w > x[16] ? w : x[16];
      const vp = ((Math.PI * wp * wp) / 8) * wavelength * wp;
      const backU = -vu / speed;
      const backV = -vv / speed;
      for (let k = 0; k < MAX_PEARLS_PER_STEP && tail[i] >= vp; k++) {
        const before = volume[i];
        // no pearl from a drop less than twice one (it keeps its water, and V − (V − V_p) stays
        // exact) or when the pool is full: the tail is dropped. One store for both outcomes: a
        // branch first taken long after V8 optimised this loop (the pool filling up) threw that
        // code away mid-step, and the rest of the loop boxed its floats (330 kB that step)
        const j = vp > 0.5 * before ? -1 : pool.claim();
        tail[i] = j < 0 ? 0 : tail[i] - vp;
        if (j < 0) break;
        const kept = before - vp;
        volume[i] = kept;
        volume[j] = before - kept;
        dead[j] = 0;
        this.refreshDrop(i);
        this.refreshDrop(j);
        // the k-th pearl of the step a wavelength further back, each just clear of the drop
        const gap = (radius[i] + radius[j]) * (1 + 1e-6) + k * wavelength * wp;
        posU[j] = posU[i] + backU * gap;
        posV[j] = posV[i] + backV * gap;
        b.pearlCount++;
        b.pearlVolume += volume[j];
      }
      if (tail[i] > vp) tail[i] = vp; // beyond the step's most pearls: the rest waits
    }
  }

  /**
   * Rain (§3.8): a Poisson number of impacts on the glass this step; sizes follow N(D) v_n(D).
   * Impacts below the mist diameter feed the micro-droplet layer, larger ones become drops at
   * rest at random points: uniform up the slope, ∝ cos(u/R_c) across a bent glass.
   */
  private spawn(): void {
    if (this.spawning[1] === 1) {
      // the traffic's spray joins the micro-droplet layer at its mean rate (no draw: the rain's stream is left alone)
      this.budget.sprayVolume += this.sprayPerStep;
      this.budget.mistVolume += this.sprayPerStep;
    }
    if (this.spawning[0] === 0) return;
    const rng = this.rng;
    const n = this.impacts.count(rng);
    // the work budget: at most maxImpacts draws; beyond that each draw stands for ⌊n/m⌋ or
    // ⌈n/m⌉ impacts (the first n mod m of them), deposited as one of that many times the water
    const m = n > this.maxImpacts ? this.maxImpacts : n;
    const each = m > 0 ? Math.floor(n / m) : 0;
    const extra = n - each * m;
    if (n > m) {
      this.budget.lumpedCount += n - m;
      if (!this.warnedLumping) {
        this.warnedLumping = true;
        this.warn(`rain: ${n} impacts in one step exceed the work budget of ${this.maxImpacts}; they land as ${this.maxImpacts} deposits of the same water and mist, ${each} to ${each + 1} impacts each (reported once; counted in budget.lumpedCount)`);
      }
    }
    this.impactsDrawn += m;
    const diameters = this.impactDiameters;
    for (let done = 0; done < m; done += diameters.length) {
      const batch = Math.min(diameters.length, m - done);
      this.impacts.fill(rng, diameters, batch);
      this.deposit(batch, done, each, extra);
    }
  }

  /**
   * Rain impacts of the diameters in impactDiameters[0 … count−1] land at random points. Draw
   * `first + k` of the step stands for `each` impacts, one more for the first `extra` of the step.
   */
  private deposit(count: number, first: number, each: number, extra: number): void {
    const g = this.glass;
    const rng = this.rng;
    const pool = this.pool;
    const b = this.budget;
    const diameters = this.impactDiameters;
    const splashOn = this.extra[10] === 1;
    const splashThreshold = this.extra[11];
    const vn = this.splashSpeeds;
    const splashD0 = vn[SPLASH_SAMPLES + 1];
    const splashScale = vn[SPLASH_SAMPLES + 2];
    const rc = g.curvatureRadius;
    const mistDiameter = this.extra[20];
    // the draws through slots: deposit() is large, and next() returning a float un-inlined allocates
    const draws = this.drawScratch;
    for (let k = 0; k < count; k++) {
      const d = diameters[k];
      if (!(d > 0)) continue;
      const impacts = first + k < extra ? each + 1 : each;
      const dm = d * 1e-3;
      const vol = impacts * (Math.PI / 6) * dm * dm * dm;
      rng.nextInto(draws, 0);
      rng.nextInto(draws, 1);
      const u = impactAcross(g, draws[0]);
      const v = draws[1] * g.height;
      if (d < mistDiameter) {
        b.mistCount += impacts;
        b.mistVolume += vol;
        continue;
      }
      // the particle's volume in a slot: splashing takes part of it
      const kept = this.dropScratch;
      kept[0] = vol;
      if (splashOn) {
        // K = We^½ Re^¼ at the normal closing speed, cos φ of it on the bent glass (splash.ts, inlined)
        const xs = Math.min(Math.max((d - splashD0) * splashScale, 0), SPLASH_SAMPLES);
        const js = Math.min(xs | 0, SPLASH_SAMPLES - 1);
        const vNormal = (vn[js] + (xs - js) * (vn[js + 1] - vn[js])) * (rc > 0 ? Math.cos(u / rc) : 1);
        const kSplash = vNormal > 0 ? Math.sqrt((WATER_DENSITY * dm * vNormal * vNormal) / SURFACE_TENSION) * Math.pow((WATER_DENSITY * dm * vNormal) / WATER_VISCOSITY, 0.25) : 0;
        if (kSplash > splashThreshold) {
          this.splashRng.nextInto(draws, 2);
          const mistPart = vol * (SPLASH_MIN_FRACTION + SPLASH_FRACTION_SPAN * draws[2]);
          kept[0] = vol - mistPart;
          b.splashCount += impacts;
          b.splashVolume += mistPart;
          b.mistVolume += mistPart;
          const log = this.splashes;
          const slot = log.claim();
          log.u[slot] = u;
          log.v[slot] = v;
          log.volume[slot] = mistPart;
          log.radius[slot] = SPLASH_SPREAD * dm;
          log.time[slot] = this.simulatedTime;
        }
      }
      const i = pool.claim();
      // a full pool's water, counted on every impact (0 while there is room): a branch taken for
      // the first time long after V8 optimised deposit() threw that code away, and the baseline
      // code it ran in then for about 1,500 steps boxed every float (1.3 kB a step, parked in drizzle)
      const full = i < 0 ? 1 : 0;
      b.overflowCount += full * impacts;
      b.overflowVolume += full * kept[0];
      if (full === 1) continue;
      pool.posU[i] = u;
      pool.posV[i] = v;
      pool.volume[i] = kept[0];
      this.dead[i] = 0;
      this.refreshDrop(i);
      if (pool.radius[i] > this.largestRadius) this.largestRadius = pool.radius[i];
      b.rainedCount += impacts;
      b.rainedVolume += kept[0];
    }
  }

  /**
   * Removes merged-away and departed drops, updates render fields and the budget. A drop goes by
   * moving the last live drop (one already visited) into its slot. That copy is written here, in
   * the loop over the drops, not made a call: on a glass at rest a drop goes a few times a step,
   * too seldom for V8 to inline a call there or to optimise a function of its own for thousands of
   * steps, and unoptimised code boxes every float it copies (16 B each, 29 B a step parked in
   * drizzle). Done later in a pass of its own, the copy would miss the cache lines this loop has
   * just read (0.2 ms a step at 100k drops).
   */
  private cull(): void {
    const pool = this.pool;
    const g = this.glass;
    const b = this.budget;
    const halfW = 0.5 * g.width;
    const h = g.height;
    const stretchPerSpeed = this.extra[21];
    const maxStretch = this.extra[22];
    const { posU, posV, velU, velV, volume, radius, height, mass, pinned, speed, stretch, born, calmUntil, id, wiped, settled, shape, tail, retention, dragFactor, windFactor, rolling } = pool;
    const dead = this.dead;
    // the outline of running drops (pearling.ts): a corner above U_c, a cusp above 2 U_c
    const outline = this.extra[13] === 1;
    const cornerSpeed = this.extra[14];
    const cuspSpeed = CUSP_FACTOR * cornerSpeed;
    const sums = this.sums;
    sums[1] = 0;
    for (let i = pool.count - 1; i >= 0; i--) {
      if (dead[i] === 0) {
        if (settled[i] === 1 || settled[i] === 3) {
          // has not moved since it was last checked: on the glass, at rest, finite
          sums[1] += volume[i];
          continue;
        }
        const u = posU[i];
        const v = posV[i];
        const finite = Number.isFinite(u + v + velU[i] + velV[i] + volume[i]);
        if (finite && u >= -halfW && u <= halfW && v >= 0 && v <= h) {
          if (settled[i] === 2) settled[i] = 1; // searched once while pinned: nothing new can touch it
          const s = Math.sqrt(velU[i] * velU[i] + velV[i] * velV[i]);
          speed[i] = s;
          stretch[i] = Math.min(1 + stretchPerSpeed * s, maxStretch);
          if (outline) shape[i] = s >= cuspSpeed ? SHAPE_CUSP : s >= cornerSpeed ? SHAPE_CORNER : SHAPE_ROUNDED;
          sums[1] += volume[i];
          continue;
        }
        b.removedCount++;
        b.removedVolume += Number.isFinite(volume[i]) ? volume[i] : 0;
        if (wiped[i]) b.wipedOffCount++;
        if (!finite) this.warn(`drop ${id[i]} had a non-finite state and was removed`);
      }
      const last = --pool.count;
      dead[i] = dead[last];
      if (i === last) continue;
      // every per-drop array of the pool (removal.test.ts checks that none is left out)
      posU[i] = posU[last];
      posV[i] = posV[last];
      velU[i] = velU[last];
      velV[i] = velV[last];
      volume[i] = volume[last];
      radius[i] = radius[last];
      height[i] = height[last];
      mass[i] = mass[last];
      pinned[i] = pinned[last];
      speed[i] = speed[last];
      stretch[i] = stretch[last];
      born[i] = born[last];
      calmUntil[i] = calmUntil[last];
      id[i] = id[last];
      wiped[i] = wiped[last];
      settled[i] = settled[last];
      shape[i] = shape[last];
      tail[i] = tail[last];
      retention[i] = retention[last];
      dragFactor[i] = dragFactor[last];
      windFactor[i] = windFactor[last];
      rolling[i] = rolling[last];
    }
    b.onGlassCount = pool.count;
    b.onGlassVolume = sums[1];
  }
}

/** Whether the sorted list[from … to−1] holds x (binary search). */
function contains(list: Int32Array, from: number, to: number, x: number): boolean {
  let lo = from;
  let hi = to;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (list[mid] < x) lo = mid + 1;
    else hi = mid;
  }
  return lo < to && list[lo] === x;
}

/** Intervals of the splash criterion's closing-speed table. */
const SPLASH_SAMPLES = 256;

/** The splash stream's seed: the rain's seed, decorrelated. */
function splashSeed(seed: number): number {
  return (seed ^ 0x68e31da4) >>> 0;
}

/**
 * Whether the objects a simulation is made of have taken their final hidden classes in this realm.
 *
 * A class's fields start as small integers (`= 0`) and become doubles once configured or stepped,
 * which moves each object to a new hidden class. Optimised code depends on the classes it saw, so
 * the next simulation built after one has run hot throws the step's optimised code away; Node 20's
 * V8 (11.3) then never optimises those loops again: the second glass of a process stepped 30 %
 * slower and allocated 150–290 kB per step (10k moving drops), for good. Chromium re-optimises.
 * So before the first simulation under Node, two small ones are built, one stepped a few times,
 * with non-integral parameters: every class reaches its final shape before any loop gets hot. A
 * browser skips them (about 20 ms at start-up for nothing measured there).
 */
let shapesPrimed = !(globalThis as { process?: { versions?: { node?: string } } }).process?.versions?.node;

function primeShapes(): void {
  shapesPrimed = true; // before the two below, which pass through the constructor too
  const base = { carSpeed: 60.5, crosswind: 5.5, rainRate: 20.5, wiperMode: 'high', seed: 7, glassWidth: 0.3, glassHeight: 0.3 } as const;
  const quiet = { capacity: 64, onWarning: () => {} };
  const coated = new Simulation(base, quiet);
  for (let k = 0; k < 40; k++) coated.addDrop({ u: -0.14 + 0.007 * k, v: 0.29 - 0.001 * k, volume: 2e-8 + 1e-9 * k });
  for (let k = 0; k < 12; k++) coated.step();
  // (the contact-angle field off: its tables take 30 ms to build and keep their class)
  const real = new Simulation({ ...base, ...REAL_GLASS, contactAngleSpread: 0, advancingAngle: 40.5, recedingAngle: 8.5, dropShape: 'cap' }, quiet);
  // the water budget's and mist's fields hold doubles sooner or later (a first pearl, a first
  // splash): all of them at once here
  for (const record of [coated.budget, coated.mist, real.budget, real.mist] as unknown as Record<string, number>[]) {
    for (const key of Object.keys(record)) if (typeof record[key] === 'number') record[key] += 0.5;
  }
}

/** Creates a simulation. Unknown or invalid parameters and options are reported and their defaults kept. Never throws. */
export function createSimulation(params: Partial<SimParams> | null = {}, options: SimulationOptions | null = {}): Simulation {
  return new Simulation(params, options);
}

function isFiniteNumber(x: unknown): x is number {
  return typeof x === 'number' && Number.isFinite(x);
}

function errorText(error: unknown): string {
  try {
    return error instanceof Error ? error.message : describeValue(error);
  } catch {
    return 'unknown error';
  }
}

/** The options with defaults for what is missing or bad, a warning function that never throws, and the problems found. */
function readOptions(options: unknown): { capacity: number; impactsPerStep: number; workPerUpdate: number; pairTestsPerStep: number; warn: (message: string) => void; problems: string[] } {
  const problems: string[] = [];
  const consoleWarn = (m: string): void => console.warn(`[windshield sim] ${m}`);
  let handler: unknown;
  const read = (name: keyof SimulationOptions): unknown => {
    try {
      return (options as Record<string, unknown>)[name];
    } catch (error) {
      problems.push(`createSimulation: option ${name} could not be read (${errorText(error)}); using the default`);
      return undefined;
    }
  };
  const count = (name: 'capacity' | 'impactsPerStep' | 'workPerUpdate' | 'pairTestsPerStep', max: number): number => {
    const value = read(name);
    if (value === undefined) return DEFAULTS[name];
    if (typeof value === 'number' && Number.isInteger(value) && value >= 1 && value <= max) return value;
    problems.push(`createSimulation: option ${name} must be an integer in [1, ${max}], got ${describeValue(value)}; using ${DEFAULTS[name]}`);
    return DEFAULTS[name];
  };
  if (options !== undefined && options !== null && typeof options !== 'object') {
    problems.push(`createSimulation: the options must be an object, got ${describeValue(options)}; using the defaults`);
    options = undefined;
  }
  if (options) handler = read('onWarning');
  if (handler !== undefined && typeof handler !== 'function') {
    problems.push(`createSimulation: onWarning must be a function, got ${describeValue(handler)}; warnings go to the console`);
    handler = undefined;
  }
  const user = handler as ((message: string) => void) | undefined;
  const warn = user
    ? (message: string): void => {
        try {
          user(message);
        } catch (error) {
          consoleWarn(`onWarning threw (${errorText(error)}) on: ${message}`);
        }
      }
    : consoleWarn;
  const out = options
    ? {
        capacity: count('capacity', MAX_CAPACITY),
        impactsPerStep: count('impactsPerStep', 1 << 20),
        workPerUpdate: count('workPerUpdate', 1 << 30),
        pairTestsPerStep: count('pairTestsPerStep', 1 << 30),
      }
    : { ...DEFAULTS };
  return { ...out, warn, problems };
}

