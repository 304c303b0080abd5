/** The headless droplet simulation: pure TypeScript, no DOM, no three.js. */
export * from './constants';
export * from './units';
export * from './params';
export * from './glass';
export * from './forces';
export * from './rain';
export * from './contactField';
export * from './airflow';
export * from './turbulence';
export * from './splash';
export * from './wetness';
export * from './pearling';
export * from './spray';
export { Random } from './random';
export { DropPool } from './pool';
export { Wiper, WIPER_CYCLE_SECONDS } from './wiper';
export {
  Simulation,
  createSimulation,
  MAX_DROP_SPEED,
  type WaterBudget,
  type MistRate,
  type DropState,
  type AddDropOptions,
  type SimulationOptions,
  type SetResult,
} from './simulation';
export * from './experiments';
