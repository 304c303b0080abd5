/**
 * The lil-gui panel, bound to the simulation through PARAM_SPECS (units, ranges, descriptions).
 * Every change goes through the player's set(); a rejected value (θ_r above θ_a, say) is reported
 * by the player and the control reverts to the value in force, so nothing invalid reaches the sim.
 */
import GUI, { type Controller } from 'lil-gui';
import { GLASS_PRESETS, PARAM_NAMES, PARAM_SPECS, WIPER_MODES, type GlassPresetName, type NumberSpec, type ParamName } from '../sim';
import { LOOK_NAMES, LOOK_SPECS, type LookName, type LookSpec } from '../render/settings';
import { describeValue, parseDecimal } from '../sim/describe';
import { GLASS_LABELS, glassPresetOf } from './glassPresets';
import type { WindshieldPlayer } from './player';

/** Slider ranges narrower than the validation ranges, where the full range would make a slider useless. */
const SLIDER_RANGES: Partial<Record<ParamName, [number, number, number]>> = {
  rainRate: [0, 150, 0.5],
  dropDiameterMin: [0.02, 3, 0.01],
  dropDiameterMax: [0.5, 8, 0.1],
  carSpeed: [0, 250, 1],
  crosswind: [-100, 100, 1],
  advancingAngle: [0, 180, 1],
  recedingAngle: [0, 180, 1],
  wiperInterval: [0.5, 20, 0.5],
  boundaryLayerHeight: [0.1, 20, 0.1],
  boundaryLayerExponent: [0.05, 1, 0.01],
  airflowFactor: [0, 1.5, 0.05],
  timeScale: [0, 4, 0.05],
  tilt: [15, 80, 1],
};

/** Labels with units (the spec's unit is appended). */
const LABELS: Partial<Record<ParamName, string>> = {
  rainRate: 'rain rate',
  dropDiameterMin: 'smallest drop',
  dropDiameterMax: 'largest drop',
  carSpeed: 'car speed',
  crosswind: 'crosswind',
  advancingAngle: 'advancing θa',
  recedingAngle: 'receding θr',
  dropShape: 'drop shape',
  tilt: 'tilt',
  wiperMode: 'mode',
  wiperInterval: 'interval',
  boundaryLayerHeight: 'boundary layer δ',
  boundaryLayerExponent: 'profile exponent n',
  airflowFactor: 'airflow / car speed',
  timeScale: 'time scale',
  seed: 'seed',
};

/** The look settings the compact (widget) panel shows. */
const ESSENTIAL_LOOK: readonly LookName[] = LOOK_NAMES.filter((name) => (LOOK_SPECS[name] as LookSpec).essential === true);

const WIPER_LABELS: Record<string, string> = { off: 'off', intermittent: 'intermittent', low: 'low speed', high: 'high speed' };

export interface GuiBinding {
  readonly gui: GUI;
  /** Folders by name (rain, car, glass, wiper, air, look, simulation). */
  readonly folders: Record<string, GUI>;
  /** Shows the values in force (after a preset, a URL, a keyboard shortcut). */
  refresh(): void;
  destroy(): void;
}

export interface GuiOptions {
  /** Everything (demo) or the essentials (widget). */
  full: boolean;
  /** lil-gui options (container, injectStyles, title, width). */
  gui?: ConstructorParameters<typeof GUI>[0];
}

/** Builds the panel for `player`. */
export function bindGui(player: WindshieldPlayer, options: GuiOptions): GuiBinding {
  const gui = new GUI({ title: 'windshield rain', width: 290, ...options.gui });
  const full = options.full;
  // the model lil-gui edits; set() decides what is kept
  const model: Record<string, unknown> = {};
  const bound: Array<{ name: string; controller: Controller; read: () => unknown }> = [];
  const folders: Record<string, GUI> = {};
  // the compact panel is one flat list: a widget's box has little height to spare
  const folder = (name: string): GUI => (folders[name] ??= full ? gui.addFolder(name) : gui);
  // lil-gui picks a controller by the current value's type: seed the non-parameter entries first
  model.glass = glassPresetOf(player.params) ?? 'custom';
  model.split = player.split;
  model.paused = player.paused;
  for (const name of LOOK_NAMES) model[name] = player.settings[name];

  const track = (name: string, controller: Controller, read: () => unknown, write: (value: unknown) => boolean): Controller => {
    model[name] = read();
    const typing = guardTyping(name, controller, read, write);
    controller.onChange((value: unknown) => {
      // while a number is being typed, lil-gui applies every keystroke: only the final value speaks
      const ok = typing?.editing === true ? player.quietly(() => write(value)) : write(value);
      if (!ok) {
        // rejected: show what is in force
        model[name] = read();
        controller.updateDisplay();
      }
    });
    bound.push({ name, controller, read });
    return controller;
  };

  /**
   * A number field typed into. lil-gui ignores text that is not a number (silently), clamps a
   * number to the slider (whose range may be narrower than the simulation's) and applies each
   * keystroke. So when the edit is committed (Enter or leaving the field): text that is not a
   * number restores the value from before the edit, with a message; a number the slider changed
   * is given to the simulation as typed, which takes it or says why not, keeping the value from
   * before the edit.
   */
  const guardTyping = (
    name: string,
    controller: Controller,
    read: () => unknown,
    write: (value: unknown) => boolean,
  ): { editing: boolean } | null => {
    const input = (controller as unknown as { $input?: unknown }).$input;
    if (!(input instanceof HTMLInputElement) || typeof read() !== 'number') return null;
    const state = { editing: false, before: 0 };
    input.addEventListener('focus', () => {
      state.editing = true;
      state.before = read() as number;
    });
    input.addEventListener('blur', () => {
      state.editing = false;
    });
    // 'change' comes before 'blur', while the field still holds what was typed
    input.addEventListener('change', () => {
      if (!state.editing) return;
      state.editing = false;
      const text = input.value.trim();
      const typed = parseDecimal(text);
      const restore = (): void => {
        if (read() !== state.before) player.quietly(() => write(state.before));
      };
      if (Number.isNaN(typed)) {
        restore();
        const label = (controller as unknown as { _name?: unknown })._name;
        player.report(`${typeof label === 'string' ? label : name}: ${describeValue(text)} is not a number; keeping ${state.before}`);
      } else if (typed !== read()) {
        restore();
        write(typed);
      }
      model[name] = read();
      controller.updateDisplay();
    });
    return state;
  };

  const param = (group: string, name: ParamName, extra?: { label?: string; title?: string }): Controller => {
    const spec = PARAM_SPECS[name];
    model[name] = player.params[name];
    let controller: Controller;
    if (spec.kind === 'choice') {
      const labels = name === 'wiperMode' ? WIPER_LABELS : null;
      const options: Record<string, string> = {};
      for (const option of spec.options) options[labels?.[option] ?? option] = option;
      controller = folder(group).add(model, name, options);
    } else {
      const number = spec as NumberSpec;
      const range = SLIDER_RANGES[name];
      controller = range
        ? folder(group).add(model, name, range[0], range[1], range[2])
        : folder(group).add(model, name, number.min, number.max, number.integer ? 1 : undefined);
    }
    const unit = spec.unit ? ` (${spec.unit})` : '';
    controller.name(extra?.label ?? `${LABELS[name] ?? name.replace(/([A-Z])/g, ' $1').toLowerCase()}${unit}`);
    controller.domElement.title = extra?.title ?? spec.description;
    return track(name, controller, () => player.params[name], (value) => player.set(name, value).ok);
  };

  // rain
  param('rain', 'rainRate');
  if (full) {
    param('rain', 'dropDiameterMin');
    param('rain', 'dropDiameterMax');
  }

  // car
  param('car', 'carSpeed');
  param('car', 'crosswind');

  // glass: a preset, or custom angles
  const glassOptions: Record<string, string> = {};
  for (const name of Object.keys(GLASS_PRESETS) as GlassPresetName[]) {
    glassOptions[`${GLASS_LABELS[name].name} (${GLASS_PRESETS[name].advancingAngle}°/${GLASS_PRESETS[name].recedingAngle}°)`] = name;
  }
  glassOptions['custom angles'] = 'custom';
  const glassPreset = folder('glass').add(model, 'glass', glassOptions).name('coating');
  glassPreset.domElement.title =
    'Contact angles of the glass. Untreated (hydrophilic) glass also switches the drop shape to ' +
    "'cap': its drops spread flat and wide; the paper's hemisphere model is for hydrophobic coatings.";
  track('glass', glassPreset, () => glassPresetOf(player.params) ?? 'custom', (value) => value === 'custom' || player.set('glass', value).ok);
  if (full) {
    param('glass', 'advancingAngle');
    param('glass', 'recedingAngle');
    param('glass', 'dropShape', {
      label: 'drop shape',
      title: "hemisphere: the paper's model, for hydrophobic glass; cap: a spherical cap at (θa+θr)/2, for untreated glass where drops spread flat",
    });
    param('glass', 'tilt');
  }

  // wiper
  param('wiper', 'wiperMode');
  if (full) param('wiper', 'wiperInterval');

  // air
  if (full) {
    param('air', 'boundaryLayerHeight');
    param('air', 'boundaryLayerExponent');
    param('air', 'airflowFactor');
  }

  // look: every setting of LOOK_SPECS in the full panel, the essentials in the compact one
  const s = player.settings;
  for (const name of full ? LOOK_NAMES : ESSENTIAL_LOOK) {
    const spec: LookSpec = LOOK_SPECS[name];
    const controller =
      spec.kind === 'choice'
        ? folder('look').add(model, name, [...spec.options])
        : spec.kind === 'flag'
          ? folder('look').add(model, name)
          : folder('look').add(model, name, spec.min, spec.max, 0.01);
    controller.name(spec.label);
    controller.domElement.title = spec.description;
    track(name, controller, () => s[name], (value) => player.set(name, value).ok);
  }

  // simulation
  const sim = folder('simulation');
  const split = sim.add(model, 'split').name('split: untreated | coated');
  split.domElement.title = 'left half untreated glass, right half the glass in force; same rain, same speed (restarts both)';
  track('split', split, () => player.split, (value) => {
    player.setSplit(value === true);
    return true;
  });
  const paused = sim.add(model, 'paused').name('pause (space)');
  track('paused', paused, () => player.paused, (value) => {
    player.paused = value === true;
    return true;
  });
  if (full) {
    const actions = {
      step: () => {
        player.pause();
        player.step(1);
        binding.refresh();
      },
      reset: () => player.reset(),
    };
    sim.add(actions, 'step').name('single step');
    sim.add(actions, 'reset').name('reset (empty glass)');
    param('simulation', 'seed');
    param('simulation', 'timeScale');
  }

  // every other parameter, in a closed 'advanced' folder of its group (units in the labels)
  if (full) {
    const shown = new Set(bound.map((b) => b.name));
    for (const name of PARAM_NAMES) {
      if (shown.has(name)) continue;
      const group = PARAM_SPECS[name].group;
      const key = `${group} · advanced`;
      folders[key] ??= folder(group).addFolder('advanced').close();
      param(key, name);
    }
  }

  const binding: GuiBinding = {
    gui,
    folders,
    refresh() {
      for (const { name, controller, read } of bound) {
        const value = read();
        if (model[name] !== value) {
          model[name] = value;
          controller.updateDisplay();
        }
      }
    },
    destroy() {
      gui.destroy();
    },
  };
  return binding;
}

export { WIPER_MODES };
