/**
 * The droplet simulation of Nakata, Kakimoto & Nishita on a hydrophobic windshield. Each drop is a
 * mass point (a hemisphere) on the glass under gravity, air drag with a boundary layer,
 * contact-angle-hysteresis retention, rolling resistance and the normal force (the surface
 * constraint); drops merge on contact, rain arrives with Marshall–Palmer sizes, a wiper sweeps.
 *
 * A fixed step is a list of stages: wiper kinematics → forces + integrate → wiper push → hash →
 * merge → spawn rain → cull. Pure TypeScript: no DOM, no three.js, no allocation per step.
 */
import { AirflowModel } from './airflow';
import { AIR_DENSITY, AIR_VISCOSITY, GRAVITY, SURFACE_TENSION, WATER_DENSITY, WATER_VISCOSITY } from './constants';
import { ContactField } from './contactField';
import { CAP_ANGLE, CAP_CONTACT, CAP_FOOTPRINT, CAP_FRONTAL, CAP_HEIGHT, CAP_VOLUME, capGeometrySlots, DragTable } from './forces';
import { meanBendCosine, type GlassShape } from './glass';
import { DropGrid, GRID_CELL, GRID_HEIGHT, GRID_MIN_CELL, GRID_U0, GRID_V0, GRID_WIDTH } from './grid';
import { defaultParams, describeValue, validateParam, validateParams, type ParamName, type SimParams, type ValidationResult } from './params';
import { DropPool } from './pool';
import { impactIntegral, mpLambda, normalClosingSpeed } from './rain';
import { Random } from './random';
import { ImpactLog, SPLASH_FRACTION_SPAN, SPLASH_MIN_FRACTION, SPLASH_SPREAD, splashNumber } from './splash';
import { GustField } from './turbulence';
import { DEG, kmh } from './units';
import { WetnessField } from './wetness';
import { WIPER_ANGLE, WIPER_PREVIOUS_ANGLE, Wiper } from './wiper';

// Slots of Simulation.scalars
const TIME = 0; // simulated time, s
const MAX_RADIUS = 1; // largest drop radius, m
const ACCUMULATOR = 2; // frame time not yet stepped, s
const MAX_SWEEP = 3; // longest distance an active drop covered in the last integration, m
const SMALL_RADIUS = 4; // below it a drop counts as small for the neighbour search, m
const SEARCH_REACH = 5; // reach of the next searchAround(), m
const CONTACT_U = 6; // where touching() found the moving drop when it met the other, m
const CONTACT_V = 7;

/** 2^−32: uniform floats from random 32-bit integers, drawn in the caller (a call returning a float would box it). */
const INV_2_32 = 2.3283064365386963e-10;

/** Water bookkeeping, volumes in m³. added + rained = on glass + removed, always. */
export interface WaterBudget {
  /** Drops placed through addDrop(). */
  addedCount: number;
  addedVolume: number;
  /** Rain impacts that became drops. */
  rainedCount: number;
  rainedVolume: number;
  /** Rain impacts below the mist diameter, fed to the micro-droplet layer (splash mist included). */
  mistCount: number;
  mistVolume: number;
  /** Impacts that splashed (`splash: 'on'`), and the volume they put into the mist (part of mistVolume). */
  splashCount: number;
  splashVolume: number;
  /** Particle impacts lost because the pool was full. */
  overflowCount: number;
  overflowVolume: number;
  /** Drops that left the glass (over an edge, or pushed off by the wiper). */
  removedCount: number;
  removedVolume: number;
  /** Of those, drops the wiper pushed off. */
  wipedOffCount: number;
  /** Of those, drops that left the glass because the normal force turned negative (`detachment: 'on'`). */
  detachedCount: number;
  detachedVolume: number;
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
   * Of the volume rate, what splashing particle impacts add (0 with `splash: 'off'`), m/s: it lands
   * round the impacts, which `Simulation.impacts` lists.
   */
  splashVolumeRate: number;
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
  /** Pool capacity, drops (default 16384). */
  capacity?: number;
  /** Receives every warning (rejected parameter, bad input); default console.warn. */
  onWarning?: (message: string) => void;
}

export type SetResult = ValidationResult;

export class Simulation {
  readonly pool: DropPool;
  readonly wiper = new Wiper();
  /** Geometry in SI (tilt in radians); read-only for callers. */
  readonly glass: GlassShape = { tilt: 0, width: 1, height: 0.5, curvatureRadius: 0 };
  readonly budget: WaterBudget = {
    addedCount: 0, addedVolume: 0, rainedCount: 0, rainedVolume: 0, mistCount: 0, mistVolume: 0,
    splashCount: 0, splashVolume: 0, overflowCount: 0, overflowVolume: 0, removedCount: 0,
    removedVolume: 0, wipedOffCount: 0, detachedCount: 0, detachedVolume: 0, mergedCount: 0,
    mergedVolume: 0, onGlassCount: 0, onGlassVolume: 0,
  };
  readonly mist: MistRate = { coverageRate: 0, volumeRate: 0, impactRate: 0, splashVolumeRate: 0 };
  /** Heterogeneous glass: the contact-angle field (read while `contactAngleSpread` > 0). */
  readonly contactField = new ContactField();
  /** The air over the glass (`airflowModel`). */
  readonly airflow = new AirflowModel();
  /** Gusts (`turbulenceIntensity` > 0). */
  readonly gusts = new GustField();
  /** Wet trails (`wetTrails`): the renderer draws `wetness.wetnessAt()`; only the simulation writes it. */
  readonly wetness = new WetnessField();
  /** Recent splashes and where their mist landed (`splash: 'on'`), for the renderer's mist layer. */
  readonly impacts = new ImpactLog(1024);
  /** Fixed steps taken. */
  steps = 0;
  /**
   * The per-step floats, in the slots named at the top of this file. A Float64Array because V8
   * can box (allocate) a float stored into an object field, never one stored into a typed array.
   */
  private readonly scalars = new Float64Array(8);

  /** Simulated time, s. */
  get time(): number {
    return this.scalars[TIME];
  }
  /** Largest drop radius after the last step, m. */
  get maxRadius(): number {
    return this.scalars[MAX_RADIUS];
  }

  private readonly current: SimParams;
  private readonly rng!: Random;
  /** Splash fractions: a stream of its own, so switching splashing leaves the rain's draws alone. */
  private readonly splashRng!: Random;
  private readonly grid: DropGrid;
  private readonly dragTable = new DragTable();
  private readonly dead: Uint8Array;
  private readonly warn: (message: string) => void;
  /** Drops the wiper carried in the last step (a merge may have absorbed some). */
  private carried = 0;
  /** [cos θ_r − cos θ_a], refreshed by derive(). */
  private readonly hysteresis = new Float64Array(1);
  /** refreshDrop()'s shape, in the slots of capGeometrySlots() (CAP_*). */
  private readonly shapeSlots = new Float64Array(6);

  // SI constants derived from the parameters when they change.
  private dt = 1 / 240;
  private sinTilt = 0;
  private cosTilt = 1;
  private airU = 0;
  private airV = 0;
  /** Impacts per unit glass area and time, averaged over the bent glass, m⁻² s⁻¹. */
  private impactRatePerArea = 0;
  private lambda = 1;
  /** sin(W / 2R_c) of the bent glass (0 when flat): rain lands across it with density ∝ cos(u/R_c). */
  private impactSinHalf = 0;
  /**
   * The mechanisms beyond the paper, from derive(): [0] 1/Δcos (0 when Δcos is 0), [1] contact
   * radius over footprint radius, [2] 1 − cos θ_s, [3] 1 when moving drops write the wetness,
   * [4] 1 − f_wet, [5] airflow model on, [6] gusts on, [7] contact field on, [8] wetness on (1 or 0),
   * [9] the largest gust |δ|, m/s.
   */
  private readonly extra = new Float64Array(10);
  /** integrate()'s per-drop air velocity and extra force, in slots (see `scalars`). */
  private readonly dropScratch = new Float64Array(4);

  constructor(params: Partial<SimParams> = {}, options: SimulationOptions = {}) {
    this.warn = options.onWarning ?? ((m) => console.warn(`[windshield sim] ${m}`));
    const capacity = options.capacity ?? 16384;
    this.pool = new DropPool(capacity);
    this.grid = new DropGrid(capacity);
    this.dead = new Uint8Array(capacity);
    this.current = defaultParams();
    this.applyBatch(params);
    this.rng = new Random(this.current.seed);
    this.splashRng = new Random((this.current.seed ^ 0x68e31da4) >>> 0);
    this.derive();
    this.wiper.reset();
  }

  /** The parameters in force (read-only; change them with set()). */
  get params(): Readonly<SimParams> {
    return this.current;
  }

  /**
   * Sets one parameter. An invalid value (NaN, wrong type, out of range, breaking a cross rule) is
   * rejected with a message, reported through onWarning, and the previous value is kept.
   * Changing `seed` restarts the random stream.
   */
  set<K extends ParamName>(name: K, value: SimParams[K]): SetResult;
  set(name: string, value: unknown): SetResult;
  set(name: string, value: unknown): SetResult {
    const r = this.trySet(this.current, name, value);
    if (!r.ok) {
      this.warn(this.keeping(r.message, name));
      return r;
    }
    if (name === 'seed') this.reseedStreams();
    this.derive();
    return r;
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
  setParams(values: Partial<SimParams> | Record<string, unknown>): Record<string, SetResult> {
    return this.applyBatch(values);
  }

  private applyBatch(values: Partial<SimParams> | Record<string, unknown>): Record<string, SetResult> {
    const out: Record<string, SetResult> = {};
    const candidate = { ...this.current } as unknown as Record<string, unknown>;
    const accepted: string[] = [];
    for (const name of Object.keys(values)) {
      const value = (values as Record<string, unknown>)[name];
      const r = validateParam(name, value);
      out[name] = r;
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
      this.warn(`${cross.message}; keeping ${accepted.map((n) => `${n} = ${describeValue((this.current as unknown as Record<string, unknown>)[n])}`).join(', ')}`);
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
    this.splashRng.reseed((this.current.seed ^ 0x68e31da4) >>> 0);
  }

  private trySet(target: SimParams, name: string, value: unknown): ValidationResult {
    const single = validateParam(name, value);
    if (!single.ok) return single;
    const key = name as ParamName;
    const record = target as unknown as Record<string, unknown>;
    const previous = record[key];
    record[key] = value;
    const all = validateParams(target);
    if (!all.ok) {
      record[key] = previous;
      return all;
    }
    return single;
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
    this.lambda = mpLambda(Math.max(p.rainRate, 1e-9));
    // the flux of PHYSICS.md is that through the centreline's normal; across the bend the normal
    // leans sideways by φ = u/R_c and the closing speed falls as cos φ (glass.ts meanBendCosine)
    const bend = meanBendCosine(g);
    this.impactSinHalf = g.curvatureRadius > 0 ? Math.sin((0.5 * g.width) / g.curvatureRadius) : 0;
    this.impactRatePerArea = bend * impactIntegral(p.rainRate, u, g.tilt, p.dropDiameterMin, p.dropDiameterMax);
    this.hysteresis[0] = Math.cos(p.recedingAngle * DEG) - Math.cos(p.advancingAngle * DEG);
    const vn = this.closingSpeeds;
    for (let k = 0; k < vn.length; k++) {
      vn[k] = normalClosingSpeed(p.dropDiameterMin + ((p.dropDiameterMax - p.dropDiameterMin) * k) / (vn.length - 1), u, g.tilt);
    }
    const mistTop = Math.min(p.mistDiameter, p.dropDiameterMax);
    const r3 = Math.cbrt(4); // raindrop of diameter D → hemisphere radius D / ∛4
    this.mist.impactRate = bend * impactIntegral(p.rainRate, u, g.tilt, p.dropDiameterMin, mistTop);
    this.mist.volumeRate = bend * impactIntegral(p.rainRate, u, g.tilt, p.dropDiameterMin, mistTop, (d) => (Math.PI / 6) * (d * 1e-3) ** 3);
    this.mist.coverageRate = bend * impactIntegral(p.rainRate, u, g.tilt, p.dropDiameterMin, mistTop, (d) => Math.PI * ((d * 1e-3) / r3) ** 2);
    // splashing particle impacts put a mean (0.2 + 0.6 / 2) of their volume into the mist
    const splashMean = SPLASH_MIN_FRACTION + 0.5 * SPLASH_FRACTION_SPAN;
    this.mist.splashVolumeRate = p.splash === 'on' && p.dropDiameterMax > p.mistDiameter
      ? bend * impactIntegral(p.rainRate, u, g.tilt, Math.max(p.mistDiameter, p.dropDiameterMin), p.dropDiameterMax,
        (d) => (splashNumber(d * 1e-3, normalClosingSpeed(d, u, g.tilt)) > p.splashThreshold ? splashMean * (Math.PI / 6) * (d * 1e-3) ** 3 : 0))
      : 0;
    this.deriveMechanisms();
    this.wiper.stepSeconds = p.timeStep;
    this.wiper.configure(p.wiperMode, p.wiperPivotU, p.wiperPivotV, p.wiperInnerRadius, p.wiperLength, p.wiperParkAngle * DEG, p.wiperSweep * DEG, p.wiperInterval);
    for (let i = 0; i < this.pool.count; i++) this.refreshDrop(i);
  }

  /** Configures the mechanisms beyond the paper (each off reproduces the paper's model exactly). */
  private deriveMechanisms(): void {
    const p = this.current;
    const g = this.glass;
    const x = this.extra;
    const ta = p.advancingAngle * DEG;
    const tr = p.recedingAngle * DEG;
    const ts = 0.5 * (ta + tr);
    x[0] = this.hysteresis[0] > 0 ? 1 / this.hysteresis[0] : 0;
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
    // read once per step from slots: a getter called once a step may run unoptimised, boxing its floats
    x[5] = this.airflow.enabled ? 1 : 0;
    x[6] = this.gusts.enabled ? 1 : 0;
    x[7] = this.contactField.enabled ? 1 : 0;
    x[8] = this.wetness.enabled ? 1 : 0;
    x[9] = Math.SQRT2 * this.gusts.bound;
  }

  /** Caches drop i's radius, mass and force coefficients from its volume (and unsettles it). */
  private refreshDrop(i: number): void {
    const p = this.current;
    const pool = this.pool;
    const vol = pool.volume[i];
    // the shape's floats go through typed-array slots (see capGeometrySlots): this runs on every
    // merge, and a float variable that a branch reassigns can be boxed by some of V8's compilers
    const t = this.shapeSlots;
    if (p.dropShape === 'cap') {
      t[CAP_VOLUME] = vol;
      t[CAP_ANGLE] = 0.5 * (p.advancingAngle + p.recedingAngle) * DEG;
      capGeometrySlots(t);
    } else {
      // hemisphere: footprint = contact = height = R, frontal area π R²/2 (hemisphereRadius(), inlined)
      t[CAP_FOOTPRINT] = Math.cbrt((1.5 * vol) / Math.PI);
      t[CAP_CONTACT] = t[CAP_FOOTPRINT];
      t[CAP_HEIGHT] = t[CAP_FOOTPRINT];
      t[CAP_FRONTAL] = 0.5 * Math.PI * t[CAP_FOOTPRINT] * t[CAP_FOOTPRINT];
    }
    const h = t[CAP_HEIGHT];
    pool.radius[i] = t[CAP_FOOTPRINT];
    pool.height[i] = h;
    pool.mass[i] = WATER_DENSITY * vol;
    // retention k γ 2R_c (cos θ_r − cos θ_a), N; Δcos is cached when the parameters change
    pool.retention[i] = p.retentionCoefficient * SURFACE_TENSION * 2 * t[CAP_CONTACT] * this.hysteresis[0];
    const delta = p.boundaryLayerHeight * 1e-3;
    pool.windFactor[i] = 1;
    if (h < delta) pool.windFactor[i] = Math.pow(h / delta, p.boundaryLayerExponent);
    const s = pool.windFactor[i];
    // D = ½ ρ_a C_D S s² |V| V with S the frontal area (π R²/2 for the hemisphere)
    pool.dragFactor[i] = 0.5 * AIR_DENSITY * t[CAP_FRONTAL] * s * s;
    pool.rolling[i] = p.rollingCoefficient * WATER_VISCOSITY * h;
    pool.settled[i] = 0;
  }

  /**
   * Adds a drop; returns its id, or −1 (with a warning) when the input is invalid or the pool is
   * full. Volumes in m³, positions in m, velocities in m/s.
   */
  addDrop(options: AddDropOptions): number {
    const { u, v, volume } = options;
    const vu = options.velocityU ?? 0;
    const vv = options.velocityV ?? 0;
    if (![u, v, volume, vu, vv].every(Number.isFinite) || !(volume > 0)) {
      this.warn(`addDrop: u, v, volume and velocity must be finite and volume > 0 (got u=${u}, v=${v}, volume=${volume}, velocity=(${vu}, ${vv}))`);
      return -1;
    }
    const g = this.glass;
    if (u < -0.5 * g.width || u > 0.5 * g.width || v < 0 || v > g.height) {
      this.warn(`addDrop: (${u}, ${v}) m is off the glass [${-0.5 * g.width}, ${0.5 * g.width}] × [0, ${g.height}]`);
      return -1;
    }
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
    this.scalars[MAX_RADIUS] = Math.max(this.scalars[MAX_RADIUS], this.pool.radius[i]);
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
    this.scalars[TIME] = 0;
    this.steps = 0;
    this.scalars[ACCUMULATOR] = 0;
    this.scalars[MAX_RADIUS] = 0;
    this.scalars[MAX_SWEEP] = 0;
    this.carried = 0;
    this.reseedStreams();
    this.wiper.reset();
    this.wetness.clear();
    this.impacts.clear();
  }

  /**
   * Advances by a frame's duration (s): fixed steps from an accumulator, at most maxSubsteps per
   * call; a delta above maxFrameDelta is clamped and a bad one (NaN, negative) counts as 0.
   * Returns the number of steps taken.
   */
  update(frameSeconds: number): number {
    const p = this.current;
    let delta = frameSeconds;
    if (!Number.isFinite(delta) || delta < 0) {
      this.warn(`update: frame delta ${frameSeconds} is not a finite non-negative number; using 0`);
      delta = 0;
    }
    if (delta > p.maxFrameDelta) delta = p.maxFrameDelta;
    this.scalars[ACCUMULATOR] += delta * p.timeScale;
    const threshold = this.dt * (1 - 1e-9); // absorbs round-off so equal totals give equal steps
    let n = 0;
    while (this.scalars[ACCUMULATOR] >= threshold && n < p.maxSubsteps) {
      this.step();
      this.scalars[ACCUMULATOR] -= this.dt;
      n++;
    }
    if (this.scalars[ACCUMULATOR] >= threshold) this.scalars[ACCUMULATOR] = 0; // over the substep cap: drop the rest
    if (this.scalars[ACCUMULATOR] < 0) this.scalars[ACCUMULATOR] = 0;
    return n;
  }

  /** One fixed step of `timeStep` seconds. Never throws; a failure is reported and the step skipped. */
  step(): void {
    try {
      const dt = this.dt;
      // (the stages read the step from this.dt: a float argument would be boxed on every call)
      this.wiper.step(); // wiper kinematics
      this.dead.fill(0, 0, this.pool.count); // nothing has merged away or left yet this step
      this.integrate(); // forces → semi-implicit integration on the surface
      this.wipe(); // the blade pushes the drops it meets
      if (this.pool.count > 1) {
        this.hash(); // counting-sort grid of drop centres
        this.merge(); // coalescence of touching drops
      }
      this.spawn(); // rain impacts
      this.cull(); // remove dead and departed drops, update render fields and the budget
      this.scalars[TIME] += dt;
      this.steps++;
    } catch (error) {
      this.warn(`step failed and was skipped: ${(error as Error)?.message ?? String(error)}`);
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
    const reScale = (2 * AIR_DENSITY) / AIR_VISCOSITY;
    const cdTable = this.dragTable.values;
    const cdLast = DragTable.SIZE - 2;
    // the mechanisms beyond the paper; each off leaves the paper's arithmetic untouched
    const x = this.extra;
    const flow = this.airflow;
    const flowOn = x[5] === 1;
    const gust = this.gusts;
    const gustOn = x[6] === 1;
    if (gustOn) {
      gust.now[0] = this.scalars[TIME];
      gust.step();
    }
    // a pinned drop settles only if no gust can depin it: |δ| ≤ √2 × the bound of each component
    const gustReach = x[9];
    const field = this.contactField;
    const fieldOn = x[7] === 1;
    const wet = this.wetness;
    const wetOn = x[8] === 1;
    const wetWrites = x[3] === 1;
    if (wetOn) wet.input[0] = this.scalars[TIME];
    const detach = this.current.detachment === 'on' && rc > 0;
    const air = this.dropScratch; // [0, 1] the air at the drop, [2, 3] the extra force on it
    const pull = SURFACE_TENSION * Math.PI; // γ π: the gradient force per (R_c² ∇cos θ)
    let maxR = 0;
    let sumR = 0;
    let maxSweep2 = 0;
    for (let i = 0; i < n; i++) {
      const r = radius[i];
      if (r > maxR) maxR = r;
      sumR += r;
      // still pinned as last checked (1, 2) / the blade moves it; 3 is pinned where a gust may still
      // depin it: its forces are checked every step, but it has not moved, so it need not search
      if (settled[i] === 1 || settled[i] === 2 || wiped[i] === 1) continue;
      const m = mass[i];
      const gu = rc > 0 ? gCosTilt * Math.sin(posU[i] / rc) : 0; // towards the lower sides of the bulge
      let vu = velU[i];
      let vv = velV[i];
      air[0] = airU;
      air[1] = airV;
      air[2] = 0;
      air[3] = 0;
      if (flowOn) {
        flow.airFor(posU, posV, i);
        air[0] = flow.result[0];
        air[1] = flow.result[1];
      }
      if (gustOn) {
        gust.gustFor(posU, posV, i);
        air[0] += gust.result[0];
        air[1] += gust.result[1];
      }
      const contact = r * x[1];
      if (fieldOn) {
        // the wettability gradient pulls towards more wettable glass: γ π R_c² ∇cos θ_s
        field.gradientFor(posU, posV, i);
        air[2] = pull * contact * contact * field.result[1];
        air[3] = pull * contact * contact * field.result[2];
      }
      // air velocity relative to the drop; eq. 4 scales it inside the boundary layer
      const relU = air[0] - vu;
      const relV = air[1] - vv;
      const rel = Math.sqrt(relU * relU + relV * relV);
      const re = reScale * rel * windFactor[i] * height[i]; // Re = ρ_a V' 2h / μ_a
      // C_D(Re) from the table, inlined (a call returning a double would allocate a heap number)
      let cd: number;
      if (re < 0.1) {
        cd = re > 1e-12 ? 24 / re + 0.52 * re : 2.4e13; // Stokes regime of Morrison's curve
      } else {
        let lx = (Math.log10(re) + 1) * 128; // (log10 Re − MIN_LOG) × PER_DECADE
        if (lx >= cdLast) lx = cdLast;
        const k = lx | 0;
        cd = cdTable[k] + (lx - k) * (cdTable[k + 1] - cdTable[k]);
      }
      const kDrag = rel > 0 ? dragFactor[i] * cd * rel : 0; // kg/s: D = kDrag (V_air − v)
      // driving force on the drop as it moves now, N
      let fu = m * gu + kDrag * relU + air[2];
      let fv = m * gv + kDrag * relV + air[3];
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
        fu += SURFACE_TENSION * x[2] * wet.result[1];
        fv += SURFACE_TENSION * x[2] * wet.result[2];
        air[2] += SURFACE_TENSION * x[2] * wet.result[1];
        air[3] += SURFACE_TENSION * x[2] * wet.result[2];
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
          // could still depin it (C_D V² grows with V: the drag at V + δ is at most kDrag (V+δ)²/V)
          settled[i] = 2;
          if (gustOn) {
            const still = Math.sqrt((fu - kDrag * relU) * (fu - kDrag * relU) + (fv - kDrag * relV) * (fv - kDrag * relV));
            if (!(rel > 0) || still + (kDrag * (rel + gustReach) * (rel + gustReach)) / rel > fRet) settled[i] = 3;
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
      const nu = (vu + invM * (m * gu + kDrag * air[0] + air[2] - fRet * dirU)) / denom;
      const nv = (vv + invM * (m * gv + kDrag * air[1] + air[3] - fRet * dirV)) / denom;
      if (nu * dirU + nv * dirV <= 0) {
        // retention stopped the drop within the step: it is pinned until the drive beats it again
        velU[i] = 0;
        velV[i] = 0;
        pinned[i] = 1;
        continue;
      }
      if (detach && nu * nu > gCosTilt * Math.cos(posU[i] / rc) * rc) {
        // N = m (g cos φ cos α − u̇²/R_c) < 0: the drop flies off the convex glass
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
    this.scalars[MAX_RADIUS] = maxR;
    this.scalars[MAX_SWEEP] = Math.sqrt(maxSweep2) * dt;
    // drops up to twice the mean radius are "small": the grid cells fit two of them
    this.scalars[SMALL_RADIUS] = Math.max(n > 0 ? (2 * sumR) / n : 0, 2e-4);
  }

  /** Drops the moving blade meets are carried just ahead of it at its speed; at a reversal or stop they are left behind (shed). */
  private wipe(): void {
    const dt = this.dt;
    const w = this.wiper;
    const pool = this.pool;
    const n = pool.count;
    const { posU, posV, velU, velV, radius, pinned, wiped } = pool;
    const ws = w.state; // (not the getters: see Wiper.state)
    const sweep = ws[WIPER_ANGLE] - ws[WIPER_PREVIOUS_ANGLE];
    if (sweep === 0) {
      // parked or at a reversal: the blade sheds what it carried
      if (this.carried > 0) for (let i = 0; i < n; i++) if (wiped[i] === 1) this.release(i);
      this.carried = 0;
      return;
    }
    let carriedNow = 0;
    const dir = sweep > 0 ? 1 : -1;
    const omega = sweep / dt;
    const pu = w.pivotU;
    const pv = w.pivotV;
    const rIn = w.innerRadius;
    const rOut = w.outerRadius;
    for (let i = 0; i < n; i++) {
      const du = posU[i] - pu;
      const dv = posV[i] - pv;
      const r = Math.sqrt(du * du + dv * dv);
      const rad = radius[i];
      const wasCarried = wiped[i] === 1;
      if (r < rIn - rad || r > rOut + rad || r === 0) {
        if (wasCarried) this.release(i);
        continue;
      }
      // angle of the drop relative to where the blade was, wrapped to (−π, π], in the sweep's sense
      let rel = Math.atan2(dv, du) - ws[WIPER_PREVIOUS_ANGLE];
      rel -= 2 * Math.PI * Math.round(rel / (2 * Math.PI));
      rel *= dir;
      const margin = rad / r;
      if (rel < -margin || rel > Math.abs(sweep) + margin) {
        if (wasCarried) this.release(i);
        continue;
      }
      const a = ws[WIPER_ANGLE] + dir * margin * 1.05;
      const ca = Math.cos(a);
      const sa = Math.sin(a);
      posU[i] = pu + r * ca;
      posV[i] = pv + r * sa;
      velU[i] = -omega * r * sa;
      velV[i] = omega * r * ca;
      pinned[i] = 0;
      wiped[i] = 1;
      pool.settled[i] = 0;
      carriedNow++;
    }
    this.carried = carriedNow;
  }

  private release(i: number): void {
    const pool = this.pool;
    pool.wiped[i] = 0;
    pool.settled[i] = 0;
    pool.velU[i] = 0;
    pool.velV[i] = 0;
    pool.pinned[i] = 1;
  }

  /**
   * Sorts drop centres into a grid whose cells are two small-drop diameters wide: few drops search
   * (only active and large ones), so coarse cells that are cheap to rebuild win.
   */
  private hash(): void {
    const g = this.glass;
    const pool = this.pool;
    const f = this.grid.scalars;
    f[GRID_U0] = -0.5 * g.width;
    f[GRID_V0] = 0;
    f[GRID_WIDTH] = g.width;
    f[GRID_HEIGHT] = g.height;
    f[GRID_MIN_CELL] = 4 * this.scalars[SMALL_RADIUS];
    this.grid.rebuild(pool.posU, pool.posV, pool.count);
  }

  /**
   * Coalescence (§3.7): drops whose contact circles overlap — or that a fast drop swept over
   * during the step — merge. Laplace pressure 2γ/R is higher in the smaller drop, so it empties
   * into the larger: volume conserved exactly, momentum conserved, centre at the centre of mass.
   *
   * Settled drops have neither moved nor grown, so two of them cannot have come into contact: only
   * active drops search. An active drop searches for small neighbours (radius ≤ smallRadius) around
   * the segment it covered this step; a large drop, settled or not, searches for every neighbour
   * whose segment may reach it. Every touching pair is thus found in O(active · cells).
   */
  private merge(): void {
    const dt = this.dt;
    const pool = this.pool;
    const n = pool.count;
    const { velU, velV, radius, settled } = pool;
    const dead = this.dead;
    const small = this.scalars[SMALL_RADIUS];
    // the longest distance a drop covered this step: integrated ones, and those the blade carried
    const w = this.wiper;
    const bladeSweep = this.carried > 0 ? Math.abs(w.state[WIPER_ANGLE] - w.state[WIPER_PREVIOUS_ANGLE]) * w.outerRadius : 0;
    const maxSweep = Math.max(this.scalars[MAX_SWEEP], bladeSweep);
    for (let i = 0; i < n; i++) {
      if (dead[i]) continue;
      const r = radius[i];
      const active = settled[i] !== 1 && settled[i] !== 3; // 3: pinned, unmoved, forces rechecked (integrate)
      if (!active && r <= small) continue;
      const sweep = Math.sqrt(velU[i] * velU[i] + velV[i] * velV[i]) * dt;
      // small neighbours are within r + small of the segment; a large drop also waits for any
      // active drop whose segment ends up to maxSweep away
      const reach = r > small ? 2 * r + sweep + maxSweep + small : r + small + sweep;
      this.scalars[SEARCH_REACH] = reach;
      this.searchAround(i);
    }
  }

  /** v_n(D) at 1024 evenly spaced diameters over [Dmin, Dmax], m/s (rebuilt when parameters change). */
  private readonly closingSpeeds = new Float64Array(1025);

  /** Tests drop i against every drop with a centre within `searchReach` of its segment (m). */
  private searchAround(i: number): void {
    const reach = this.scalars[SEARCH_REACH];
    const dt = this.dt;
    const { posU, posV, velU, velV } = this.pool;
    const dead = this.dead;
    const grid = this.grid;
    const { cellStart, sorted, cols, rows } = grid;
    const cellSize = grid.scalars[GRID_CELL];
    const originU = grid.scalars[GRID_U0];
    const originV = grid.scalars[GRID_V0];
    // the bounding box of i's own segment, grown by the reach
    const u1 = posU[i];
    const v1 = posV[i];
    const u0 = u1 - velU[i] * dt;
    const v0 = v1 - velV[i] * dt;
    let cx0 = Math.floor((Math.min(u0, u1) - reach - originU) / cellSize);
    let cx1 = Math.floor((Math.max(u0, u1) + reach - originU) / cellSize);
    let cy0 = Math.floor((Math.min(v0, v1) - reach - originV) / cellSize);
    let cy1 = Math.floor((Math.max(v0, v1) + reach - originV) / cellSize);
    if (cx0 < 0) cx0 = 0;
    if (cy0 < 0) cy0 = 0;
    if (cx1 >= cols) cx1 = cols - 1;
    if (cy1 >= rows) cy1 = rows - 1;
    for (let cy = cy0; cy <= cy1; cy++) {
      for (let cx = cx0; cx <= cx1; cx++) {
        const c = cy * cols + cx;
        const end = cellStart[c + 1];
        for (let s = cellStart[c]; s < end; s++) {
          const j = sorted[s];
          if (j === i || dead[j]) continue;
          if (this.touching(i, j)) {
            const survivor = this.coalesce(i, j);
            if (survivor !== i) return; // i emptied into j
          }
        }
      }
    }
  }

  /** Do drops a and b touch, now or along the segment the faster of them covered this step? */
  private touching(a: number, b: number): boolean {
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
    // the moving drop met the other at t along its path: merge there
    this.scalars[CONTACT_U] = u0 + t * su;
    this.scalars[CONTACT_V] = v0 + t * sv;
    this.contactOf = m;
    return true;
  }

  private contactOf = -1;

  /** Merges a and b (touching() found them) into the larger; returns the survivor's index. */
  private coalesce(a: number, b: number): number {
    const pool = this.pool;
    const { posU, posV, velU, velV, volume, mass } = pool;
    // the smaller drop (higher Laplace pressure) empties into the larger
    const big = volume[a] >= volume[b] ? a : b;
    const small = big === a ? b : a;
    const mb = mass[big];
    const ms = mass[small];
    const mt = mb + ms;
    // a drop met along its swept path merges from the point of contact: put it there first (its
    // position is replaced by the merged centre, or it dies). In the arrays rather than in float
    // variables chosen by a branch, which some of V8's compilers box.
    const met = this.contactOf;
    if (met === big || met === small) {
      posU[met] = this.scalars[CONTACT_U];
      posV[met] = this.scalars[CONTACT_V];
    }
    posU[big] = (mb * posU[big] + ms * posU[small]) / mt;
    posV[big] = (mb * posV[big] + ms * posV[small]) / mt;
    velU[big] = (mb * velU[big] + ms * velU[small]) / mt;
    velV[big] = (mb * velV[big] + ms * velV[small]) / mt;
    volume[big] += volume[small];
    pool.pinned[big] = pool.pinned[big] & pool.pinned[small];
    pool.wiped[big] = pool.wiped[big] | pool.wiped[small];
    pool.settled[big] = 0;
    this.budget.mergedCount++;
    this.budget.mergedVolume += volume[small];
    volume[small] = 0;
    this.dead[small] = 1;
    this.refreshDrop(big);
    if (pool.radius[big] > this.scalars[MAX_RADIUS]) this.scalars[MAX_RADIUS] = pool.radius[big];
    return big;
  }

  /**
   * Rain (§3.8): a Poisson number of impacts on the glass this step; sizes follow N(D) v_n(D).
   * Impacts below the mist diameter feed the micro-droplet layer, larger ones become drops at
   * rest at random points: uniform up the slope, ∝ cos(u/R_c) across a bent glass.
   */
  private spawn(): void {
    const dt = this.dt;
    const p = this.current;
    if (!(p.rainRate > 0) || !(this.impactRatePerArea > 0)) return;
    const g = this.glass;
    const rng = this.rng;
    // Poisson number of impacts this step (Knuth below a mean of 30, rounded normal above), inlined
    const mean = this.impactRatePerArea * g.width * g.height * dt;
    let count = 0;
    if (mean < 30) {
      const limit = Math.exp(-mean);
      let prod = ((rng.nextInt32() >>> 0) + 0.5) * INV_2_32;
      while (prod > limit) {
        count++;
        prod *= ((rng.nextInt32() >>> 0) + 0.5) * INV_2_32;
      }
    } else {
      const gauss = Math.sqrt(-2 * Math.log(((rng.nextInt32() >>> 0) + 0.5) * INV_2_32)) * Math.cos(2 * Math.PI * (rng.nextInt32() >>> 0) * INV_2_32);
      count = Math.max(0, Math.round(mean + Math.sqrt(mean) * gauss));
    }
    const pool = this.pool;
    const b = this.budget;
    // inverse-CDF Marshall–Palmer draws accepted with v_n(D) / v_n(Dmax), inlined (see
    // sampleImpactDiameter in rain.ts) with v_n tabulated over [Dmin, Dmax] when parameters change
    const lambda = this.lambda;
    const eMin = Math.exp(-lambda * p.dropDiameterMin);
    const eSpan = eMin - Math.exp(-lambda * p.dropDiameterMax);
    const vn = this.closingSpeeds;
    const vnLast = vn.length - 1;
    const vnScale = vnLast / (p.dropDiameterMax - p.dropDiameterMin);
    const vMax = vn[vnLast];
    const dMin = p.dropDiameterMin;
    const rc = g.curvatureRadius;
    const sinHalf = this.impactSinHalf;
    const splashOn = p.splash === 'on';
    const splashThreshold = p.splashThreshold;
    for (let k = 0; k < count; k++) {
      let d = NaN;
      for (let tries = 0; tries < 1000 && vMax > 0; tries++) {
        const candidate = -Math.log(eMin - ((rng.nextInt32() >>> 0) + 0.5) * INV_2_32 * eSpan) / lambda;
        let x = (candidate - dMin) * vnScale;
        if (x < 0) x = 0;
        else if (x > vnLast) x = vnLast;
        const j = Math.min(x | 0, vnLast - 1);
        const speed = vn[j] + (x - j) * (vn[j + 1] - vn[j]);
        if ((rng.nextInt32() >>> 0) * INV_2_32 * vMax < speed) {
          d = candidate;
          break;
        }
      }
      if (!(d > 0)) continue;
      const dm = d * 1e-3;
      const vol = (Math.PI / 6) * dm * dm * dm;
      // across the bend the impact density is ∝ cos(u/R_c) (glass.ts impactAcross, inlined)
      const x = (rng.nextInt32() >>> 0) * INV_2_32;
      const u = rc > 0 ? rc * Math.asin((2 * x - 1) * sinHalf) : (x - 0.5) * g.width;
      const v = (rng.nextInt32() >>> 0) * INV_2_32 * g.height;
      if (d < p.mistDiameter) {
        b.mistCount++;
        b.mistVolume += vol;
        continue;
      }
      // the particle's volume in a slot: splashing takes part of it (a branch-reassigned float would box)
      const kept = this.dropScratch;
      kept[0] = vol;
      if (splashOn) {
        // K = We^½ Re^¼ at the normal closing speed, cos φ of it on the bent glass (splash.ts, inlined)
        let xs = (d - dMin) * vnScale;
        if (xs > vnLast) xs = vnLast;
        const js = Math.min(xs | 0, vnLast - 1);
        const vNormal = (vn[js] + (xs - js) * (vn[js + 1] - vn[js])) * (rc > 0 ? Math.cos(u / rc) : 1);
        const kSplash = vNormal > 0 ? Math.sqrt((WATER_DENSITY * dm * vNormal * vNormal) / SURFACE_TENSION) * Math.pow((WATER_DENSITY * dm * vNormal) / WATER_VISCOSITY, 0.25) : 0;
        if (kSplash > splashThreshold) {
          const mistPart = vol * (SPLASH_MIN_FRACTION + SPLASH_FRACTION_SPAN * (this.splashRng.nextInt32() >>> 0) * INV_2_32);
          kept[0] = vol - mistPart;
          b.splashCount++;
          b.splashVolume += mistPart;
          b.mistVolume += mistPart;
          const log = this.impacts;
          const slot = log.claim();
          log.u[slot] = u;
          log.v[slot] = v;
          log.volume[slot] = mistPart;
          log.radius[slot] = SPLASH_SPREAD * dm;
          log.time[slot] = this.scalars[TIME];
        }
      }
      const i = pool.claim();
      if (i < 0) {
        b.overflowCount++;
        b.overflowVolume += kept[0];
        continue;
      }
      pool.posU[i] = u;
      pool.posV[i] = v;
      pool.volume[i] = kept[0];
      this.dead[i] = 0;
      this.refreshDrop(i);
      if (pool.radius[i] > this.scalars[MAX_RADIUS]) this.scalars[MAX_RADIUS] = pool.radius[i];
      b.rainedCount++;
      b.rainedVolume += kept[0];
    }
  }

  /** Removes merged-away and departed drops (swap with the last), updates render fields and the budget. */
  private cull(): void {
    const dt = this.dt;
    const pool = this.pool;
    const g = this.glass;
    const b = this.budget;
    const halfW = 0.5 * g.width;
    const h = g.height;
    const stretchPerSpeed = this.current.stretchPerSpeed;
    const maxStretch = this.current.maxStretch;
    const { posU, posV, velU, velV, volume, speed, stretch, age, wiped, settled } = pool;
    const dead = this.dead;
    let onGlass = 0;
    for (let i = pool.count - 1; i >= 0; i--) {
      if (dead[i] === 1) {
        dead[i] = dead[pool.count - 1];
        pool.swapRemove(i);
        continue;
      }
      age[i] += dt;
      if (settled[i] === 1 || settled[i] === 3) {
        // has not moved since it was last checked: on the glass, at rest, finite
        onGlass += volume[i];
        continue;
      }
      const u = posU[i];
      const v = posV[i];
      const finite = Number.isFinite(u + v + velU[i] + velV[i] + volume[i]);
      if (!finite || u < -halfW || u > halfW || v < 0 || v > h) {
        b.removedCount++;
        b.removedVolume += finite ? volume[i] : 0;
        if (wiped[i]) b.wipedOffCount++;
        if (!finite) this.warn(`drop ${pool.id[i]} had a non-finite state and was removed`);
        dead[i] = dead[pool.count - 1];
        pool.swapRemove(i);
        continue;
      }
      if (settled[i] === 2) settled[i] = 1; // searched once while pinned: nothing new can touch it
      const s = Math.sqrt(velU[i] * velU[i] + velV[i] * velV[i]);
      speed[i] = s;
      // Math.min keeps this in unboxed floats (a ?: with a parameter that may be a small integer would box)
      stretch[i] = Math.min(1 + stretchPerSpeed * s, maxStretch);
      onGlass += volume[i];
    }
    b.onGlassCount = pool.count;
    b.onGlassVolume = onGlass;
  }
}

/** Creates a simulation. Unknown or invalid parameters are reported and their defaults kept. */
export function createSimulation(params: Partial<SimParams> = {}, options: SimulationOptions = {}): Simulation {
  return new Simulation(params, options);
}

