/**
 * Checking a batch of parameters (Simulation.set() and setParams()): each value on its own, then
 * the cross rules on the whole result; a batch that breaks them changes nothing.
 */
import { describeValue } from './describe';
import { errorText } from './options';
import { validateParam, validateParams, type SimParams, type ValidationResult } from './params';

/**
 * Applies the valid values of `values` to `current` (in place) unless the result breaks a cross
 * rule; reports every rejection through `warn` with the value kept. Results by name; `changed` when
 * anything was applied, `reseed` when the seed changed.
 */
export function checkBatch(current: SimParams, values: unknown, warn: (message: string) => void): { results: Record<string, ValidationResult>; changed: boolean; reseed: boolean } {
  const out: Record<string, ValidationResult> = {};
  const none = { results: out, changed: false, reseed: false };
  const known = current as unknown as Record<string, unknown>;
  if (values === null || typeof values !== 'object') {
    warn(`setParams: expected an object of parameters, got ${describeValue(values)}; nothing changed`);
    return none;
  }
  let names: string[];
  try {
    names = Object.keys(values);
  } catch (error) {
    warn(`setParams: the parameters could not be read (${errorText(error)}); nothing changed`);
    return none;
  }
  const candidate = { ...known };
  const accepted: string[] = [];
  for (const name of names) {
    let value: unknown;
    let r: ValidationResult;
    try {
      value = (values as Record<string, unknown>)[name];
      r = validateParam(name, value);
    } catch (error) {
      r = { ok: false, message: `${describeValue(name)} could not be read (${errorText(error)})` };
    }
    Object.defineProperty(out, name, { value: r, enumerable: true, configurable: true, writable: true });
    if (!r.ok) {
      // a known parameter's message names the value kept (an unknown one keeps nothing)
      warn(Object.prototype.hasOwnProperty.call(known, name) ? `${r.message}; keeping ${describeValue(known[name])}` : r.message);
      continue;
    }
    candidate[name] = value;
    accepted.push(name);
  }
  if (accepted.length === 0) return none;
  const cross = validateParams(candidate as unknown as SimParams);
  if (!cross.ok) {
    const was = (n: string): string => describeValue(known[n]);
    // a batch of one (set()) names only the value kept; a larger batch names each
    warn(`${cross.message}; keeping ${accepted.length === 1 ? was(accepted[0]) : accepted.map((n) => `${n} = ${was(n)}`).join(', ')}`);
    for (const name of accepted) out[name] = cross;
    return none;
  }
  const reseed = accepted.includes('seed') && candidate.seed !== known.seed;
  Object.assign(current, candidate);
  return { results: out, changed: true, reseed };
}
