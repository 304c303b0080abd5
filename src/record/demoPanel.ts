/**
 * What recording adds to the demo's panel: a 'record & render' folder (the record control and the
 * offline render of a video with the scene on screen) and 'my presets' (user presets in
 * localStorage, the scene exported to and imported from a JSON file).
 */
import type GUI from 'lil-gui';
import type { WindshieldController } from '../widget/controller';
import { RecordControl } from './recordControl';
import { RenderPanel } from './renderPanel';
import { sceneFileText } from './sceneFile';
import { addUserPresets, type UserPresets } from './userPresets';
import type { SceneState } from '../widget/sceneState';

export interface DemoPanel {
  readonly record: RecordControl;
  readonly render: RenderPanel;
  readonly presets: UserPresets;
}

/** Applies a scene read from a preset or a file: the parameters as one batch, then look, split, background. */
export function applySceneState(controller: WindshieldController, state: SceneState): void {
  controller.setParams(state.params);
  for (const [name, value] of Object.entries(state.look)) controller.set(name, value);
  if (state.split !== undefined && state.split !== controller.split) controller.setSplit(state.split);
  if (state.background !== undefined) controller.setBackground(state.background);
}

export function addDemoPanel(gui: GUI, controller: WindshieldController, options: { onMessage: (message: string) => void; onApplied?: () => void; background?: () => string | undefined }): DemoPanel {
  const folder = gui.addFolder('record & render');
  folder.close();
  const record = new RecordControl(controller, { onMessage: options.onMessage });
  const render = new RenderPanel(() => ({ params: { ...controller.params }, look: { ...controller.settings } }));
  const children = (folder as unknown as { $children: HTMLElement }).$children;
  const heading = (text: string): HTMLElement => {
    const p = document.createElement('p');
    p.className = 'wr-panel-note';
    p.textContent = text;
    return p;
  };
  children.append(heading('Record the view (WebM):'), record.element, heading('Render a video through this scene, every frame:'), render.element);
  const presets = addUserPresets(gui, {
    current: () => sceneFileText(controller.params, controller.settings, controller.split, options.background?.()),
    apply: (state) => {
      applySceneState(controller, state);
      options.onApplied?.();
    },
    onMessage: options.onMessage,
  });
  return { record, render, presets };
}
