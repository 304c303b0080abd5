/** createSimulation()'s options: the pool's capacity, the warning handler and the work budgets. */
import { describeValue } from './describe';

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
   * What update() does with a frame whose steps would pass workPerUpdate: 'drop' (default) steps
   * to the budget and drops the rest of the frame's time (slow motion); 'coarsen' first takes
   * longer steps, up to 1/120 s, so time keeps up (the widget's choice), and drops only beyond
   * that. step() always takes the timeStep parameter.
   */
  overBudget?: 'drop' | 'coarsen';
  /**
   * Work budget: most neighbour tests (grid cells visited and drops tested) the merge stage makes
   * per step (default 500 000). Beyond it the stage stops for the step; drops still touching merge
   * in the next one.
   */
  pairTestsPerStep?: number;
}

const DEFAULTS = { capacity: 16384, impactsPerStep: 2048, workPerUpdate: 150_000, pairTestsPerStep: 500_000 } as const;
/** Largest pool the options accept: 2²⁴ drops (21 arrays: about 1.9 GB). */
const MAX_CAPACITY = 1 << 24;
/** An error's message for a warning (a hostile error object gives a generic one). */
export function errorText(error: unknown): string {
  try {
    return error instanceof Error ? error.message : describeValue(error);
  } catch {
    return 'unknown error';
  }
}

export interface Options {
  capacity: number;
  impactsPerStep: number;
  workPerUpdate: number;
  pairTestsPerStep: number;
  overBudget: 'drop' | 'coarsen';
  warn: (message: string) => void;
  problems: string[];
}

/** The options with defaults for what is missing or bad, a warning function that never throws, and the problems found. */
export function readOptions(options: unknown): Options {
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
        overBudget: overBudgetOf(read('overBudget'), problems),
      }
    : { ...DEFAULTS, overBudget: 'drop' as const };
  return { ...out, warn, problems };
}

function overBudgetOf(value: unknown, problems: string[]): 'drop' | 'coarsen' {
  if (value === undefined || value === 'drop' || value === 'coarsen') return value ?? 'drop';
  problems.push(`createSimulation: option overBudget must be 'drop' or 'coarsen', got ${describeValue(value)}; using 'drop'`);
  return 'drop';
}
