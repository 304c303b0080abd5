/**
 * Everything a user sets by name on a windshield, and where each goes: a simulation parameter
 * (PARAM_SPECS) to both glasses of the split view, a look setting (LOOK_SPECS) to the look, and
 * `glass` (a preset name) to the glass in force. Each value is judged by its owner; this module
 * only routes, and says what the owners cannot: that a name is not a setting at all.
 */
import type { Look } from '../render';
import { isLookName } from '../render';
import { GLASS_PRESETS, PARAM_SPECS, type GlassPresetName, type ParamName, type SetResult } from '../sim';
import { describeValue } from '../sim/describe';
import type { Messages } from './messages';
import { glassParams, glassPresetOf, unknownSetting } from './glassPresets';
import { readEntries } from './playerOptions';
import type { SplitTwin } from './twin';

const hasOwn = (object: object, key: string): boolean => Object.prototype.hasOwnProperty.call(object, key);

export class SceneValues {
  constructor(
    private readonly glasses: SplitTwin,
    private readonly look: Look,
    private readonly messages: Messages,
  ) {}

  /** Sets one value by name; a refusal is reported (held back inside Messages.quietly()). */
  set(name: unknown, value: unknown): SetResult {
    let result: SetResult;
    if (typeof name !== 'string') result = { ok: false, message: `set: the name must be a string, not ${describeValue(name)}` };
    else if (name === 'glass') result = this.setGlass(value);
    else if (isLookName(name)) result = this.look.set(name, value);
    else if (!hasOwn(PARAM_SPECS, name)) result = { ok: false, message: unknownSetting(name) };
    else return this.glasses.set(name, value); // the simulation reports its own refusals
    if (!result.ok) this.messages.reject(result.message);
    return result;
  }

  /** Several simulation parameters as one batch (the cross rules judge it as a whole); each result by name. */
  setParams(values: unknown): Record<string, SetResult> {
    const entries = readEntries(values, 'setParams', 'an object of parameter values such as { rainRate: 20 }', (text) => this.messages.say(text));
    if (entries === null) return {};
    const results: Record<string, SetResult> = {};
    const known: Record<string, unknown> = {};
    for (const [name, value] of entries) {
      if (hasOwn(PARAM_SPECS, name)) known[name] = value;
      else {
        results[name] = { ok: false, message: unknownSetting(name) };
        this.messages.say(results[name].message);
      }
    }
    return Object.assign(results, this.glasses.setParams(known));
  }

  /** A parameter, look setting or `glass` by name (undefined for an unknown name). */
  get(name: unknown): unknown {
    if (typeof name !== 'string') return undefined;
    if (isLookName(name)) return this.look.settings[name];
    if (name === 'glass') return glassPresetOf(this.glasses.sim.params) ?? 'custom';
    return hasOwn(PARAM_SPECS, name) ? this.glasses.sim.params[name as ParamName] : undefined;
  }

  /** A glass preset by name, in any case and with spaces around it ("FAS", " ods "). */
  private setGlass(value: unknown): SetResult {
    const key = typeof value === 'string' ? value.trim().toLowerCase() : '';
    if (!hasOwn(GLASS_PRESETS, key)) {
      const current = glassPresetOf(this.glasses.sim.params) ?? 'the custom angles';
      return { ok: false, message: `glass: ${describeValue(value)} is not one of ${Object.keys(GLASS_PRESETS).join(', ')}; keeping ${current}` };
    }
    const results = this.glasses.setParams(glassParams(key as GlassPresetName));
    return Object.values(results).find((r) => !r.ok) ?? { ok: true };
  }
}
