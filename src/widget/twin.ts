/**
 * The split view's two glasses: the glass in force, and its twin of untreated glass under the same
 * rain, speed and wiper. Everything set is applied to both, except what makes a glass a glass
 * (GLASS_ONLY); the twin is stepped only while the split view is on.
 */
import { PARAM_NAMES, createSimulation, type SetResult, type SimParams, type Simulation } from '../sim';
import { glassLabel, glassParams } from './glassPresets';

/** Parameters that differ between the two halves of the split view; everything else is mirrored. */
const GLASS_ONLY = new Set<string>(['advancingAngle', 'recedingAngle', 'dropShape']);

export class SplitTwin {
  /** The glass in force (the right half of the split view). */
  readonly sim: Simulation;
  private made: Simulation | null = null;
  private isSplit: boolean;

  constructor(
    private readonly capacity: number,
    onWarning: (message: string) => void,
    split: boolean,
  ) {
    this.sim = createSimulation({}, { capacity, onWarning, overBudget: 'coarsen' });
    this.isSplit = split;
  }

  /**
   * The same rain on untreated glass: the left half (stepped only while split). Made when first
   * asked for, with every shared parameter of the glass in force: a pool of `capacity` drops (about
   * 4 MB by default) that a windshield never split does not pay for.
   */
  get twin(): Simulation {
    if (this.made === null) {
      // the twin's warnings would repeat the main glass's
      const twin = createSimulation({}, { capacity: this.capacity, onWarning: () => {}, overBudget: 'coarsen' });
      twin.setParams({ ...this.shared(), ...glassParams('untreated') });
      this.made = twin;
    }
    return this.made;
  }

  /** The twin if it has been made (nothing is allocated to ask). */
  get twinIfMade(): Simulation | null {
    return this.made;
  }

  /** The glass in force's parameters that the twin mirrors. */
  private shared(): Record<string, unknown> {
    const mirrored: Record<string, unknown> = {};
    for (const name of PARAM_NAMES) if (!GLASS_ONLY.has(name)) mirrored[name] = this.sim.params[name];
    return mirrored;
  }

  get split(): boolean {
    return this.isSplit;
  }

  /** Turns the split view on or off; on, the twin takes every shared parameter and both glasses restart alike. */
  setSplit(split: boolean): void {
    if (split === this.isSplit) return;
    this.isSplit = split;
    if (!split) return;
    this.twin.setParams(this.shared());
    this.reset();
  }

  /** One parameter, on the glass in force and (unless it is a glass property) on the twin. */
  set(name: string, value: unknown): SetResult {
    const result = this.sim.set(name, value);
    if (result.ok && !GLASS_ONLY.has(name)) this.made?.set(name, value);
    return result;
  }

  /** Several parameters as one batch (the cross rules judge the batch as a whole); the twin takes what the glass took. */
  setParams(values: Record<string, unknown>): Record<string, SetResult> {
    const results = this.sim.setParams(values);
    const mirrored: Record<string, unknown> = {};
    for (const name of Object.keys(results)) {
      if (results[name].ok && !GLASS_ONLY.has(name)) mirrored[name] = this.sim.params[name as keyof SimParams];
    }
    this.made?.setParams(mirrored);
    return results;
  }

  /** `count` fixed steps of both glasses (the twin only while split). */
  step(count: number): void {
    for (let i = 0; i < count; i++) {
      this.sim.step();
      if (this.isSplit) this.twin.step();
    }
  }

  /** Advances both by a frame of `dt` real seconds; returns the fixed steps the glass in force took. */
  update(dt: number): number {
    const steps = this.sim.update(dt);
    if (this.isSplit) this.twin.update(dt);
    return steps;
  }

  /** Empties both glasses and restarts the rain's random stream. */
  reset(): void {
    this.sim.reset();
    this.made?.reset();
  }

  /** Labels of the two halves. */
  labels(): { left: string; right: string } {
    return { left: glassLabel(this.twin.params), right: glassLabel(this.sim.params) };
  }
}
