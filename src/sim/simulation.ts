/**
 * The droplet simulation of Nakata, Kakimoto & Nishita on a hydrophobic windshield: the facade over
 * the stages of a step. Each drop is a mass point on the glass under gravity, air drag with a
 * boundary layer, contact-angle-hysteresis retention, rolling resistance and the normal force (the
 * surface constraint); drops merge on contact, rain arrives with Marshall–Palmer sizes, a wiper
 * sweeps. The physics and its sources: docs/physics.md; where each stage lives and the rules that
 * keep the step free of allocation: docs/architecture.md, docs/hot-path.md.
 *
 * This file holds the parameter API (set, setParams), the drops' API (addDrop, getDrop, reset),
 * the clock (update) and step(), which runs the stages in order. Pure TypeScript: no DOM, no three.js.
 */
import { emptyBudget, emptyMistRate, type MistRate, type WaterBudget } from './budget';
import { describeValue } from './describe';
import { Fields } from './fields/fields';
import { errorText, readOptions, type SimulationOptions } from './options';
import { StepPacer } from './pacer';
import { checkBatch } from './paramBatch';
import { defaultParams, PARAM_SPECS, type ParamName, type SimParams, type ValidationResult } from './params';
import { primeShapes } from './prime';
import { Random } from './random';
import { CullStage } from './stages/cull';
import { EvaporateStage } from './stages/evaporate';
import { IntegrateStage } from './stages/integrate';
import { MergeStage } from './stages/merge';
import { PearlStage } from './stages/pearls';
import { RainStage } from './stages/rain';
import { Wiper } from './stages/wiper';
import { StepFrame } from './state/frame';
import { DropPool } from './state/pool';
import { contactAngles, DropShape } from './state/shape';
import { readDrop, readImpact, type AddDropOptions, type DropState, type ImpactOptions } from './drops';
import { GRAVITY } from './constants';
import { adhesionForce, normalForce, type GlassShape } from './formulas/glass';
import { contactRatio } from './stages/integrate';
import { DEG } from './units';

export { MAX_DROP_SPEED, MAX_DROP_VOLUME, type AddDropOptions, type DropState, type ImpactOptions } from './drops';

/** Simulation.contactForces(): the forces at the glass on one drop, N. */
export interface ContactForces {
  retention: number;
  normal: number;
  adhesion: number;
}

export type { MistRate, WaterBudget } from './budget';
export type { SimulationOptions } from './options';

export type SetResult = ValidationResult;
const SET_OK: SetResult = Object.freeze({ ok: true });

/** Neighbour tests per drop update in update()'s work count (a test costs about an eighth of a moving drop's update). */
const PAIR_TESTS_PER_UNIT = 8;

/** The stages in step order; the names are what a failure report says. */
const WIPER = 0, INTEGRATE = 1, PUSH = 2, MERGE = 3, PEARLS = 4, RAIN = 5, EVAPORATE = 6, CULL = 7;
const STAGE_NAMES = ['wiper', 'integrate', 'wiper push', 'merge', 'pearls', 'rain', 'evaporation', 'clean-up'] as const;

export class Simulation {
  readonly pool: DropPool;
  readonly wiper = new Wiper();
  /** Geometry in SI (tilt in radians); read-only for callers. */
  readonly glass: GlassShape = { tilt: 0, width: 1, height: 0.5, curvatureRadius: 0 };
  readonly budget: WaterBudget = emptyBudget();
  readonly mist: MistRate = emptyMistRate();
  /** Heterogeneous glass: the contact-angle field (read while `contactAngleSpread` > 0). */
  readonly contactField: Fields['contact'];
  /** The air over the glass (`airflowModel`). */
  readonly airflow: Fields['airflow'];
  /** Gusts (`turbulenceIntensity` > 0). */
  readonly gusts: Fields['gusts'];
  /** Wet trails (`wetTrails`): the renderer draws `wetness.wetnessAt()`; only the simulation writes it. */
  readonly wetness: Fields['wetness'];
  /** Recent splashes and where their mist landed (`splash: 'on'`), for the renderer's mist layer. */
  readonly splashes: RainStage['splashes'];
  /**
   * Every rain impact drawn (mist-sized ones included), newest last, as a ring of 8192: where (m),
   * its water (m³; a lumped draw's, over the work budget, stands for several impacts), the
   * raindrop's radius (m) and the simulated time. Read it; only the simulation writes it.
   */
  readonly impacts: RainStage['impactLog'];
  /** Fixed steps taken. */
  steps = 0;

  /** Simulated time, s. */
  get time(): number {
    return this.simulatedTime;
  }
  /** Largest drop radius after the last step, m. */
  get maxRadius(): number {
    return this.frame.largestRadius;
  }

  private readonly current: SimParams;
  /** What `params` returns: a frozen object of getters over `current`. */
  private readonly view: Readonly<SimParams>;
  private readonly workBudget: number;
  private readonly warn: (message: string) => void;
  private readonly rng: Random;
  private readonly splashRng: Random;
  private readonly frame: StepFrame;
  private readonly shape = new DropShape();
  private readonly fields = new Fields();
  private readonly stages: { integrate: IntegrateStage; merge: MergeStage; pearls: PearlStage; rain: RainStage; evaporate: EvaporateStage; cull: CullStage };
  /** update()'s warning given once: the work budget. */
  private warnedWork = false;
  /** Simulated time update() dropped over its work budget, s. */
  private droppedTime = 0;
  private simulatedTime = 0;
  /** Frame time not yet stepped, s. */
  private accumulator = 0;
  /** update()'s step length over the work budget (overBudget 'coarsen'). */
  private readonly pacer: StepPacer;
  /** Work per step of update()'s last frame, drop updates (the pacer's estimate for the next). */
  private workPerStep = 0;

  constructor(params: Partial<SimParams> | null = {}, options: SimulationOptions | null = {}) {
    primeShapes((p, o) => new Simulation(p, o));
    const opts = readOptions(options);
    this.warn = opts.warn;
    this.workBudget = opts.workPerUpdate;
    this.pacer = new StepPacer(opts.overBudget === 'coarsen');
    for (const message of opts.problems) this.warn(message);
    this.pool = new DropPool(opts.capacity);
    this.frame = new StepFrame(opts.capacity);
    this.current = defaultParams();
    const view = {} as Record<string, unknown>;
    const current = this.current as unknown as Record<string, unknown>;
    for (const name of Object.keys(current)) Object.defineProperty(view, name, { get: () => current[name], enumerable: true });
    this.view = Object.freeze(view) as unknown as Readonly<SimParams>;
    if (params !== undefined && params !== null && typeof params !== 'object') {
      this.warn(`createSimulation: the parameters must be an object, got ${describeValue(params)}; using the defaults`);
    } else if (params) {
      checkBatch(this.current, params, this.warn); // derived below, with the stages
    }
    this.rng = new Random(this.current.seed);
    this.splashRng = new Random(splashSeed(this.current.seed));
    const { pool, frame, shape, fields, budget } = this;
    this.stages = {
      integrate: new IntegrateStage(pool, frame, fields, budget),
      merge: new MergeStage(pool, frame, shape, this.wiper, budget, opts.pairTestsPerStep, this.warn),
      pearls: new PearlStage(pool, frame, shape, budget),
      rain: new RainStage(pool, frame, shape, this.glass, budget, this.mist, this.rng, this.splashRng, opts.impactsPerStep, this.warn),
      evaporate: new EvaporateStage(pool, frame, budget, shape, this.mist),
      cull: new CullStage(pool, frame, this.glass, budget, this.warn),
    };
    this.contactField = fields.contact;
    this.airflow = fields.airflow;
    this.gusts = fields.gusts;
    this.wetness = fields.wetness;
    this.splashes = this.stages.rain.splashes;
    this.impacts = this.stages.rain.impactLog;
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

  /** The step update() takes, s: the timeStep parameter, or a multiple of it while coarsened over the work budget (SimulationOptions.overBudget). */
  get updateStep(): number {
    return this.current.timeStep * this.pacer.multiple;
  }

  /**
   * Sets one parameter: setParams() with a batch of one. An invalid value (NaN, wrong type, out of
   * range, breaking a cross rule) is rejected with a message, reported through onWarning, and the
   * previous value is kept. Changing `seed` restarts the random stream.
   */
  set<K extends ParamName>(name: K, value: SimParams[K]): SetResult;
  /**
   * A name known only at run time (a GUI, a query string), checked when called. A literal name
   * must be a parameter's, with a value of its type: `set('rainRat', 20)` does not compile, and
   * its error lists the names (`& {}` keeps the union spelt out).
   */
  set<N extends string>(name: string extends N ? N : N extends ParamName ? N : ParamName & {}, value: string extends N ? unknown : N extends ParamName ? SimParams[N] : unknown): SetResult;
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

  /**
   * Sets several parameters at once. Each value is checked on its own, then the cross rules
   * (θ_r ≤ θ_a, Dmin < Dmax, curvature) on the whole result, so `{ advancingAngle: 40,
   * recedingAngle: 8 }` works in any key order. If the cross rules fail, none of the batch is
   * applied. Results by name. A batch built at run time (`Record<string, unknown>`) is checked
   * when called; an object literal must use parameter names.
   */
  setParams<T extends Record<string, unknown>>(values: T & (string extends keyof T ? unknown : never)): Record<string, SetResult>;
  /** The typed batch, declared last: a misspelt name's error is this one's, naming the property. */
  setParams(values: Partial<SimParams>): Record<string, SetResult>;
  setParams(values: Partial<SimParams> | Record<string, unknown>): Record<string, SetResult> {
    return this.applyBatch(values);
  }

  private applyBatch(values: Partial<SimParams> | Record<string, unknown>): Record<string, SetResult> {
    const { results, changed, reseed } = checkBatch(this.current, values, this.warn);
    if (changed) {
      if (reseed) this.reseedStreams();
      this.derive();
    }
    return results;
  }

  private reseedStreams(): void {
    this.rng.reseed(this.current.seed);
    this.splashRng.reseed(splashSeed(this.current.seed));
  }

  /** New parameters: every stage takes its constants from them once, never in a loop (H2), and every drop is reshaped. */
  private derive(): void {
    const p = this.current;
    const g = this.glass;
    g.tilt = p.tilt * DEG;
    g.width = p.glassWidth;
    g.height = p.glassHeight;
    g.curvatureRadius = p.curvatureRadius;
    this.frame.dt = p.timeStep;
    this.pacer.reset();
    const angles = contactAngles(p);
    const s = this.stages;
    s.rain.configure(p);
    s.merge.configure(-0.5 * g.width, 0, g.width, g.height);
    this.wiper.stepSeconds = p.timeStep;
    this.wiper.configure(p.wiperMode, p.wiperPivotU, p.wiperPivotV, p.wiperInnerRadius, p.wiperLength, p.wiperParkAngle * DEG, p.wiperSweep * DEG, p.wiperInterval);
    this.fields.configure(p, g, angles);
    s.integrate.configure(p, g, angles);
    s.pearls.configure(p, angles);
    s.cull.configure(p, s.pearls.cornerSpeed);
    s.evaporate.configure(p, angles);
    this.shape.configure(p, angles);
    for (let i = 0; i < this.pool.count; i++) this.shape.refresh(this.pool, i);
  }

  /**
   * The vehicle ahead that the scene behind the glass knows (the widget's road scene sets its
   * nearest car each frame): distance m (0: none) and frontal area m². It sprays while
   * `trafficDistance` is 0; a trafficDistance you set (> 0) wins, with your trafficVehicleArea. The
   * parameters stay what you set. Allocates nothing and recomputes only the spray; a bad value is
   * reported and the previous one kept.
   */
  setSceneTraffic(distance: number, area: number): SetResult {
    const scene = this.stages.rain.scene;
    const d = PARAM_SPECS.trafficDistance;
    const a = PARAM_SPECS.trafficVehicleArea;
    const none = distance === 0;
    if (!(typeof distance === 'number' && distance >= d.min && distance <= d.max) || !(none || (typeof area === 'number' && area >= a.min && area <= a.max))) {
      const message = `setSceneTraffic: the distance must be in [${d.min}, ${d.max}] m and the area in [${a.min}, ${a.max}] m², got ${describeValue(distance)} m, ${describeValue(area)} m²; keeping ${scene[0]} m, ${scene[1]} m²`;
      this.warn(message);
      return { ok: false, message };
    }
    if (distance !== scene[0] || (!none && area !== scene[1])) this.stages.rain.setTraffic(distance, none ? null : area);
    return SET_OK;
  }

  /** The vehicle the spray comes from: [distance m (0: none), frontal area m²], the parameters' when trafficDistance > 0, else the scene's (setSceneTraffic()). */
  get traffic(): readonly [number, number] {
    const p = this.current;
    const scene = this.stages.rain.scene;
    return p.trafficDistance > 0 ? [p.trafficDistance, p.trafficVehicleArea] : [scene[0], scene[1]];
  }

  /**
   * Adds a drop; returns its id, or −1 (with a warning) when the input is invalid or the pool is
   * full. Volumes in m³, positions in m, velocities in m/s; a velocity faster than MAX_DROP_SPEED
   * is scaled down to it (with a warning).
   */
  addDrop(options: AddDropOptions): number {
    const drop = readDrop(options, this.glass, this.warn);
    if (drop === null) return -1;
    const { u, v, volume, velocityU: vu, velocityV: vv } = drop;
    this.pool.clock[0] = this.simulatedTime;
    const i = this.pool.push(u, v, vu, vv, volume);
    if (i < 0) {
      this.warn(`addDrop: the pool is full (${this.pool.capacity} drops)`);
      return -1;
    }
    this.shape.refresh(this.pool, i);
    this.budget.addedCount++;
    this.budget.addedVolume += volume;
    this.budget.onGlassCount = this.pool.count;
    this.budget.onGlassVolume += volume;
    this.frame.largestRadius = Math.max(this.frame.largestRadius, this.pool.radius[i]);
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

  /**
   * Takes the drop with this id off the glass, as if it had left (budget.removedCount and
   * removedVolume count it). Returns false, with a warning, when no such drop is on the glass.
   * Between steps only (O(n)); the last drop moves into its slot, so follow drops by id.
   */
  removeDrop(id: number): boolean {
    const i = typeof id === 'number' && Number.isInteger(id) ? this.indexOf(id) : -1;
    if (i < 0) {
      this.warn(`removeDrop: no drop ${describeValue(id)} on the glass`);
      return false;
    }
    const pool = this.pool;
    const b = this.budget;
    b.removedCount++;
    b.removedVolume += pool.volume[i];
    b.onGlassVolume -= pool.volume[i];
    const dead = this.frame.dead;
    dead[i] = dead[pool.count - 1];
    pool.swapRemove(i);
    b.onGlassCount = pool.count;
    return true;
  }

  /**
   * The mean air velocity over the glass at (u, v) (m), m/s: [across, up the slope] relative to
   * the glass, from the airflow model (`airflowModel`) without the gusts' fluctuation. A point off
   * the glass is read at the nearest edge; a non-finite one gives [NaN, NaN] and a warning.
   */
  airAt(u: number, v: number): [number, number] {
    if (!(typeof u === 'number' && Number.isFinite(u) && typeof v === 'number' && Number.isFinite(v))) {
      this.warn(`airAt: (${describeValue(u)}, ${describeValue(v)}) is not a point of finite numbers`);
      return [NaN, NaN];
    }
    const g = this.glass;
    this.airflow.airAt(Math.min(Math.max(u, -0.5 * g.width), 0.5 * g.width), Math.min(Math.max(v, 0), g.height));
    return [this.airflow.result[0], this.airflow.result[1]];
  }

  /**
   * The forces at the glass on drop `id`, N: the retention force its last step held or slowed it
   * with (eq. 2, scaled by the contact-angle field and the wet film where they act), the normal
   * force m (g cos φ cos α − u̇²/R_c) (negative: the glass pulls), and the adhesion that holds it on
   * up to 2π R_c γ sin θ_r (detachment). Null, with a warning, for no such drop.
   */
  contactForces(id: number): ContactForces | null {
    const i = typeof id === 'number' && Number.isInteger(id) ? this.indexOf(id) : -1;
    if (i < 0) {
      this.warn(`contactForces: no drop ${describeValue(id)} on the glass`);
      return null;
    }
    const p = this.pool;
    const angles = contactAngles(this.current);
    return {
      retention: p.holding[i] >= 0 ? p.holding[i] : p.retention[i],
      normal: normalForce(this.glass, GRAVITY, p.mass[i], p.posU[i], p.velU[i]),
      adhesion: adhesionForce(p.radius[i] * contactRatio(this.current, angles), angles.receding),
    };
  }

  /**
   * One raindrop landing now, as the rain's impacts do: a diameter (mm) at (u, v) closing at
   * `speed` m/s normal to the glass. It is logged in `impacts`, splashes by the glass's criterion
   * (`splash: 'on'`) and becomes mist or a drop, counted as rain in the budget. Returns the id of
   * the drop it leaves, or −1 (mist-sized, the pool full, or bad input: with a warning).
   */
  addImpact(options: ImpactOptions): number {
    const impact = readImpact(options, this.glass, this.warn);
    if (impact === null) return -1;
    this.frame.time = this.simulatedTime;
    this.pool.clock[0] = this.simulatedTime;
    const before = this.budget.rainedVolume;
    const i = this.stages.rain.place(impact.u, impact.v, impact.diameter, impact.speed);
    if (i < 0) return -1;
    this.budget.onGlassCount = this.pool.count;
    this.budget.onGlassVolume += this.budget.rainedVolume - before;
    return this.pool.id[i];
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
    this.frame.largestRadius = 0;
    this.frame.maxSweep = 0;
    this.droppedTime = 0;
    this.pacer.reset();
    this.reseedStreams();
    this.wiper.reset();
    this.wetness.clear();
    this.splashes.clear();
    this.impacts.clear();
  }

  /**
   * Advances by a frame's duration (s): fixed steps from an accumulator, at most maxSubsteps per
   * call; a delta above maxFrameDelta is clamped and a bad one (NaN, negative) counts as 0. A
   * frame past the work budget drops the rest of its time, or (overBudget 'coarsen') first takes
   * longer steps (updateStep). Returns the number of steps taken.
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
    const multiple = this.pacer.choose(this.accumulator, p.timeStep, Math.max(this.workPerStep, this.pool.count), this.workBudget);
    if (multiple > 1) this.setStepLength(p.timeStep * multiple);
    const threshold = this.frame.dt * (1 - 1e-9); // absorbs round-off so equal totals give equal steps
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
      const impactsBefore = this.frame.impactsDrawn;
      const pairsBefore = this.frame.pairTests;
      this.step();
      work += this.pool.count + (this.frame.impactsDrawn - impactsBefore) + Math.floor((this.frame.pairTests - pairsBefore) / PAIR_TESTS_PER_UNIT);
      this.accumulator -= this.frame.dt;
      n++;
    }
    if (n > 0) this.workPerStep = work / n;
    if (multiple > 1) this.setStepLength(p.timeStep); // step() outside update() takes the parameter's step
    if (this.accumulator >= threshold) this.accumulator = 0; // over the substep cap: drop the rest
    if (this.accumulator < 0) this.accumulator = 0;
    return n;
  }

  /** The step the stages take (frame.dt), with what is counted per step: the wiper's advance, the rain's mean impacts and spray. */
  private setStepLength(seconds: number): void {
    this.frame.dt = seconds;
    this.wiper.stepSeconds = seconds;
    this.stages.rain.stepLengthChanged();
  }

  /**
   * One fixed step of `timeStep` seconds. Never throws. The stages run in order and each leaves
   * the pool consistent; if one throws (a bug: inputs are checked when they arrive), the stages
   * before it have applied, the ones after it are skipped, and the clean-up still runs (merged-away
   * and non-finite drops removed, the budget recounted), so time advances with a step that is part
   * done, never with a broken pool. The failure is reported with the stage's name.
   */
  step(): void {
    const s = this.stages;
    let stage = WIPER;
    this.pool.clock[0] = this.simulatedTime; // the birth time of the drops this step adds
    try {
      this.wiper.step(); //                               blade kinematics
      this.frame.begin(this.simulatedTime, this.pool.count);
      stage = INTEGRATE;
      s.integrate.run(); //                               forces → semi-implicit integration on the surface
      stage = PUSH;
      if (this.wiper.pushing) this.wiper.carry(this.pool); // the moving blade carries the drops it meets
      stage = MERGE;
      s.merge.run(); //                                   counting-sort grid, then coalescence of touching drops
      stage = PEARLS;
      s.pearls.run(); //                                  running drops' cusps leave pearls behind
      stage = RAIN;
      s.rain.run(); //                                    impacts and traffic spray: new drops and mist
      stage = EVAPORATE;
      s.evaporate.run(); //                               once the rain stops: drops shrink, small ones vanish
      stage = CULL;
      s.cull.run(); //                                    departed drops out, render fields, water budget
    } catch (error) {
      this.stepFailed(stage, error);
    }
    this.simulatedTime += this.frame.dt;
    this.steps++;
  }

  private stepFailed(stage: number, error: unknown): void {
    const skipped = stage < CULL ? `the stages after ${STAGE_NAMES[stage]} were skipped this step, the clean-up ran` : 'the pool was left as the clean-up found it';
    this.warn(`step ${this.steps} failed in ${STAGE_NAMES[stage]} (${errorText(error)}); the stages before it applied, ${skipped}`);
    if (stage < CULL) {
      try {
        this.stages.cull.run();
      } catch {
        // nothing more can be done this step; the next step's clean-up tries again
      }
    }
  }
}

/** The splash stream's seed: the rain's seed, decorrelated. */
function splashSeed(seed: number): number {
  return (seed ^ 0x68e31da4) >>> 0;
}

/** Creates a simulation. Unknown or invalid parameters and options are reported and their defaults kept. Never throws. */
export function createSimulation(params: Partial<SimParams> | null = {}, options: SimulationOptions | null = {}): Simulation {
  return new Simulation(params, options);
}


