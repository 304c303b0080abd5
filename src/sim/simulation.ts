/**
 * The droplet simulation of Nakata, Kakimoto & Nishita on a hydrophobic windshield. Each drop is a
 * mass point (a hemisphere) on the glass under gravity, air drag with a boundary layer,
 * contact-angle-hysteresis retention, rolling resistance and the normal force (the surface
 * constraint); drops merge on contact, rain arrives with Marshall–Palmer sizes, a wiper sweeps.
 *
 * A fixed step is a list of stages: wiper kinematics → forces + integrate → wiper push → hash →
 * merge → spawn rain → cull. Pure TypeScript: no DOM, no three.js.
 *
 * No allocation per step. A float passed to or returned from a call the compiler does not inline
 * is boxed (a heap allocation) by V8, and so is a 32-bit integer (it is no small integer); at 10⁴
 * drops × 240 steps a second that is the garbage collector's work. So every per-drop quantity
 * lives in the pool's typed arrays; the loops over drops keep their floats in locals and in those
 * arrays; a float crosses a call only into a small leaf function (the forces of forces.ts,
 * Random.next(), DragTable.lookup(), impactAcross()), which the optimising compiler inlines into a
 * hot loop; larger calls take drop indices and read their floats from the arrays or from fields
 * set when the parameters change. Code that runs once a step warms up slowly (it may run in a
 * tier that does not inline) and is kept to few such calls. `npm run bench:sim` reports the bytes
 * allocated per step.
 */
import { AIR_DENSITY, GRAVITY } from './constants';
import { boundaryLayerFactor, capGeometry, dropMass, DragTable, frontalArea, hemisphereRadius, retentionForce, reynolds, rollingResistance, type CapGeometry } from './forces';
import { impactAcross, meanBendCosine, type GlassShape } from './glass';
import { DropGrid } from './grid';
import { defaultParams, describeValue, validateParam, validateParams, type ParamName, type SimParams, type ValidationResult } from './params';
import { DropPool } from './pool';
import { ImpactSampler, impactIntegral, mpLambda } from './rain';
import { Random } from './random';
import { DEG, kmh } from './units';
import { Wiper } from './wiper';

/** Water bookkeeping, volumes in m³. added + rained = on glass + removed, always. */
export interface WaterBudget {
  /** Drops placed through addDrop(). */
  addedCount: number;
  addedVolume: number;
  /** Rain impacts that became drops. */
  rainedCount: number;
  rainedVolume: number;
  /** Rain impacts below the mist diameter, fed to the micro-droplet layer. */
  mistCount: number;
  mistVolume: number;
  /** Particle impacts lost because the pool was full. */
  overflowCount: number;
  overflowVolume: number;
  /** Drops that left the glass (over an edge, or pushed off by the wiper). */
  removedCount: number;
  removedVolume: number;
  /** Of those, drops the wiper pushed off. */
  wipedOffCount: number;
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
    overflowCount: 0, overflowVolume: 0, removedCount: 0, removedVolume: 0, wipedOffCount: 0,
    mergedCount: 0, mergedVolume: 0, onGlassCount: 0, onGlassVolume: 0,
  };
  readonly mist: MistRate = { coverageRate: 0, volumeRate: 0, impactRate: 0 };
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
  private readonly rng!: Random;
  private readonly grid: DropGrid;
  private readonly dragTable = new DragTable();
  private readonly impacts = new ImpactSampler();
  /** A batch of the step's impact diameters, mm. */
  private readonly impactDiameters = new Float64Array(256);
  private readonly dead: Uint8Array;
  private readonly warn: (message: string) => void;
  /** refreshDrop()'s spherical-cap shape. */
  private readonly shape: CapGeometry = { contactRadius: 0.5, footprintRadius: 0.5, height: 0.5, frontalArea: 0.5 };

  private simulatedTime = 0;
  private largestRadius = 0;
  /** Frame time not yet stepped, s. */
  private accumulator = 0;
  /** Longest distance an active drop covered in the last integration, m. */
  private maxSweep = 0;

  // SI constants derived from the parameters when they change.
  private dt = 1 / 240;
  private sinTilt = 0;
  private cosTilt = 1;
  private airU = 0;
  private airV = 0;
  /** Impacts per unit glass area and time, averaged over the bent glass, m⁻² s⁻¹. */
  private impactRatePerArea = 0;
  /** [cos θ_r − cos θ_a]'s angles, rad, and the cap's static angle (θ_a + θ_r)/2. */
  private advancing = 0;
  private receding = 0;
  private staticAngle = 0;

  constructor(params: Partial<SimParams> = {}, options: SimulationOptions = {}) {
    this.warn = options.onWarning ?? ((m) => console.warn(`[windshield sim] ${m}`));
    const capacity = options.capacity ?? 16384;
    this.pool = new DropPool(capacity);
    this.grid = new DropGrid(capacity);
    this.dead = new Uint8Array(capacity);
    this.current = defaultParams();
    this.applyBatch(params);
    this.rng = new Random(this.current.seed);
    this.derive();
    this.wiper.reset();
  }

  /** The parameters in force (read-only; change them with set()). */
  get params(): Readonly<SimParams> {
    return this.current;
  }

  /**
   * Sets one parameter: setParams() with a batch of one. An invalid value (NaN, wrong type, out of
   * range, breaking a cross rule) is rejected with a message, reported through onWarning, and the
   * previous value is kept. Changing `seed` restarts the random stream.
   */
  set<K extends ParamName>(name: K, value: SimParams[K]): SetResult;
  set(name: string, value: unknown): SetResult;
  set(name: string, value: unknown): SetResult {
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
      const was = (n: string): string => describeValue((this.current as unknown as Record<string, unknown>)[n]);
      // a batch of one (set()) names only the value kept; a larger batch names each
      this.warn(`${cross.message}; keeping ${accepted.length === 1 ? was(accepted[0]) : accepted.map((n) => `${n} = ${was(n)}`).join(', ')}`);
      for (const name of accepted) out[name] = cross;
      return out;
    }
    const reseed = accepted.includes('seed') && candidate.seed !== this.current.seed;
    Object.assign(this.current, candidate);
    if (this.rng) {
      if (reseed) this.rng.reseed(this.current.seed);
      this.derive();
    }
    return out;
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
    this.grid.setBounds(-0.5 * g.width, 0, g.width, g.height);
    this.wiper.stepSeconds = p.timeStep;
    this.wiper.configure(p.wiperMode, p.wiperPivotU, p.wiperPivotV, p.wiperInnerRadius, p.wiperLength, p.wiperParkAngle * DEG, p.wiperSweep * DEG, p.wiperInterval);
    for (let i = 0; i < this.pool.count; i++) this.refreshDrop(i);
  }

  /** Caches drop i's radius, mass and force coefficients from its volume (and unsettles it). */
  private refreshDrop(i: number): void {
    const p = this.current;
    const pool = this.pool;
    const vol = pool.volume[i];
    const t = this.shape;
    if (p.dropShape === 'cap') {
      capGeometry(vol, this.staticAngle, t);
    } else {
      // the paper's hemisphere: footprint = contact = height = R
      const r = hemisphereRadius(vol);
      t.footprintRadius = r;
      t.contactRadius = r;
      t.height = r;
      t.frontalArea = frontalArea(r);
    }
    const h = t.height;
    pool.radius[i] = t.footprintRadius;
    pool.height[i] = h;
    pool.mass[i] = dropMass(vol);
    pool.retention[i] = retentionForce(t.contactRadius, this.advancing, this.receding, p.retentionCoefficient);
    const s = boundaryLayerFactor(h, p.boundaryLayerHeight * 1e-3, p.boundaryLayerExponent);
    pool.windFactor[i] = s;
    // D = ½ ρ_a C_D S s² |V| V with S the frontal area: dragForce() with C_D and |V| left out
    pool.dragFactor[i] = 0.5 * AIR_DENSITY * t.frontalArea * s * s;
    pool.rolling[i] = rollingResistance(1, h, p.rollingCoefficient);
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
    this.rng.reseed(this.current.seed);
    this.wiper.reset();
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
    this.accumulator += delta * p.timeScale;
    const threshold = this.dt * (1 - 1e-9); // absorbs round-off so equal totals give equal steps
    let n = 0;
    while (this.accumulator >= threshold && n < p.maxSubsteps) {
      this.step();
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
    try {
      this.wiper.step(); // wiper kinematics
      stage = 1;
      this.integrate(); // forces → semi-implicit integration on the surface
      stage = 2;
      if (this.wiper.pushing) this.wiper.carry(this.pool); // the blade pushes the drops it meets
      stage = 3;
      this.dead.fill(0, 0, this.pool.count); // nothing has merged away yet this step
      if (this.pool.count > 1) {
        this.hash(); // counting-sort grid of drop centres
        stage = 4;
        this.merge(); // coalescence of touching drops
      }
      stage = 5;
      this.spawn(); // rain impacts
      stage = 6;
      this.cull(); // remove dead and departed drops, update render fields and the budget
    } catch (error) {
      this.stepFailed(stage, error);
    }
    this.simulatedTime += this.dt;
    this.steps++;
  }

  private stepFailed(stage: number, error: unknown): void {
    const names = ['wiper', 'integrate', 'wiper push', 'neighbour grid', 'merge', 'rain', 'clean-up'];
    let reason = 'unknown error';
    try {
      reason = error instanceof Error ? error.message : describeValue(error);
    } catch {
      // a hostile error object: keep the generic reason
    }
    const skipped = stage < 6 ? `the stages after ${names[stage]} were skipped this step, the clean-up ran` : 'the pool was left as the clean-up found it';
    this.warn(`step ${this.steps} failed in ${names[stage]} (${reason}); the stages before it applied, ${skipped}`);
    if (stage < 6) {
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
    let maxR = 0;
    let maxSweep2 = 0;
    for (let i = 0; i < n; i++) {
      const r = radius[i];
      if (r > maxR) maxR = r;
      if (settled[i] !== 0 || wiped[i] === 1) continue; // still pinned as last checked / the blade moves it
      const m = mass[i];
      const gu = rc > 0 ? gCosTilt * Math.sin(posU[i] / rc) : 0; // towards the lower sides of the bulge
      let vu = velU[i];
      let vv = velV[i];
      // air velocity relative to the drop; eq. 4 scales it inside the boundary layer
      const relU = airU - vu;
      const relV = airV - vv;
      const rel = Math.sqrt(relU * relU + relV * relV);
      // D = ½ ρ_a C_D(Re) S V'² along the relative wind, V' = s |V|: linear in V with kDrag, kg/s
      const kDrag = rel > 0 ? dragFactor[i] * drag.lookup(reynolds(rel * windFactor[i], height[i])) * rel : 0;
      // driving force on the drop as it moves now, N
      const fu = m * gu + kDrag * relU;
      const fv = m * gv + kDrag * relV;
      const fRet = retention[i];
      let dirU: number;
      let dirV: number;
      const speed = Math.sqrt(vu * vu + vv * vv);
      if (speed === 0 || pinned[i] === 1) {
        // hysteresis pins the drop until gravity + drag exceed the retention force (N)
        const f = Math.sqrt(fu * fu + fv * fv);
        if (f <= fRet) {
          velU[i] = 0;
          velV[i] = 0;
          pinned[i] = 1;
          settled[i] = 2; // held this step; settles at the end of it, after its neighbour search
          continue;
        }
        dirU = fu / f;
        dirV = fv / f;
        vu = 0;
        vv = 0;
        pinned[i] = 0;
      } else {
        dirU = vu / speed;
        dirV = vv / speed;
      }
      // v' = (v + dt/m (m g + kDrag V_air − F_ret dir)) / (1 + dt/m (kDrag + c μ R))
      const invM = dt / m;
      const denom = 1 + invM * (kDrag + rolling[i]);
      const nu = (vu + invM * (m * gu + kDrag * airU - fRet * dirU)) / denom;
      const nv = (vv + invM * (m * gv + kDrag * airV - fRet * dirV)) / denom;
      if (nu * dirU + nv * dirV <= 0) {
        // retention stopped the drop within the step: it is pinned until the drive beats it again
        velU[i] = 0;
        velV[i] = 0;
        pinned[i] = 1;
        continue;
      }
      velU[i] = nu;
      velV[i] = nv;
      posU[i] += nu * dt;
      posV[i] += nv * dt;
      const sweep2 = nu * nu + nv * nv;
      if (sweep2 > maxSweep2) maxSweep2 = sweep2;
    }
    this.largestRadius = maxR;
    this.maxSweep = Math.sqrt(maxSweep2) * dt;
  }

  /**
   * Sorts drop centres into a grid whose cells are two small-drop diameters wide (grid.ts): few
   * drops search (only active and large ones), so coarse cells that are cheap to rebuild win.
   */
  private hash(): void {
    const pool = this.pool;
    this.grid.rebuild(pool.posU, pool.posV, pool.radius, pool.count);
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
    const { posU, posV, velU, velV, radius, settled } = pool;
    const dead = this.dead;
    const small = this.grid.smallRadius;
    // the longest distance a drop covered this step: integrated ones, and those the blade carried
    const maxSweep = Math.max(this.maxSweep, this.wiper.carrySweep);
    const grid = this.grid;
    const { cellStart, sorted, cols, rows } = grid;
    const cellSize = grid.cellSize;
    const originU = grid.originU;
    const originV = grid.originV;
    for (let i = 0; i < n; i++) {
      if (dead[i]) continue;
      const r = radius[i];
      const active = settled[i] !== 1;
      if (!active && r <= small) continue;
      const sweep = Math.sqrt(velU[i] * velU[i] + velV[i] * velV[i]) * dt;
      // small neighbours are within r + small of the segment; a large drop also waits for any
      // active drop whose segment ends up to maxSweep away
      const reach = r > small ? 2 * r + sweep + maxSweep + small : r + small + sweep;
      // every drop with a centre within `reach` of i's segment: the cells of the segment's bounding box grown by it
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
      search: for (let cy = cy0; cy <= cy1; cy++) {
        for (let cx = cx0; cx <= cx1; cx++) {
          const c = cy * cols + cx;
          const end = cellStart[c + 1];
          for (let s = cellStart[c]; s < end; s++) {
            const j = sorted[s];
            if (j === i || dead[j]) continue;
            if (this.meet(i, j) && this.coalesce(i, j) !== i) break search; // i emptied into j
          }
        }
      }
    }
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

  /** Merges a and b (meet() found them and placed them) into the larger; returns the survivor's index. */
  private coalesce(a: number, b: number): number {
    const pool = this.pool;
    const { posU, posV, velU, velV, volume, mass } = pool;
    // the smaller drop (higher Laplace pressure) empties into the larger
    const big = volume[a] >= volume[b] ? a : b;
    const small = big === a ? b : a;
    const mb = mass[big];
    const ms = mass[small];
    const mt = mb + ms;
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
    if (pool.radius[big] > this.largestRadius) this.largestRadius = pool.radius[big];
    return big;
  }

  /**
   * Rain (§3.8): a Poisson number of impacts on the glass this step; sizes follow N(D) v_n(D).
   * Impacts below the mist diameter feed the micro-droplet layer, larger ones become drops at
   * rest at random points: uniform up the slope, ∝ cos(u/R_c) across a bent glass.
   */
  private spawn(): void {
    const p = this.current;
    if (!(p.rainRate > 0) || !(this.impactRatePerArea > 0)) return;
    const g = this.glass;
    const rng = this.rng;
    const count = this.impacts.count(rng);
    const diameters = this.impactDiameters;
    for (let done = 0; done < count; done += diameters.length) {
      const batch = Math.min(diameters.length, count - done);
      this.impacts.fill(rng, diameters, batch);
      this.deposit(batch);
    }
  }

  /** Rain impacts of the diameters in impactDiameters[0 … count−1] land at random points. */
  private deposit(count: number): void {
    const p = this.current;
    const g = this.glass;
    const rng = this.rng;
    const pool = this.pool;
    const b = this.budget;
    const diameters = this.impactDiameters;
    for (let k = 0; k < count; k++) {
      const d = diameters[k];
      if (!(d > 0)) continue;
      const dm = d * 1e-3;
      const vol = (Math.PI / 6) * dm * dm * dm;
      const u = impactAcross(g, rng.next());
      const v = rng.next() * g.height;
      if (d < p.mistDiameter) {
        b.mistCount++;
        b.mistVolume += vol;
        continue;
      }
      const i = pool.claim();
      if (i < 0) {
        b.overflowCount++;
        b.overflowVolume += vol;
        continue;
      }
      pool.posU[i] = u;
      pool.posV[i] = v;
      pool.volume[i] = vol;
      this.dead[i] = 0;
      this.refreshDrop(i);
      if (pool.radius[i] > this.largestRadius) this.largestRadius = pool.radius[i];
      b.rainedCount++;
      b.rainedVolume += vol;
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
      if (settled[i] === 1) {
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

