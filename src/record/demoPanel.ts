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
import { backgroundFromUrl } from '../background/spec';

export interface DemoPanel {
  readonly record: RecordControl;
  readonly render: RenderPanel;
  readonly presets: UserPresets;
}

/** How applying a scene asks before it turns the camera on. */
export interface ApplySceneOptions {
  /**
   * Asks the visitor whether the scene may show their camera; `accept` (called at most once, on
   * their yes) turns it on. Absent: the camera stays off, and `onMessage` says how to turn it on.
   */
  askCamera?: (question: string, accept: () => void) => void;
  onMessage?: (message: string) => void;
  /** The background in force ('webcam' while the camera shows: the visitor said yes already). */
  background?: string;
}

/** The question a scene file or a stored preset naming the camera asks (a link asks its own). */
export const CAMERA_QUESTION = 'This scene shows your camera behind the glass. Use the camera?';

/**
 * Applies a scene read from a preset or a file: the parameters as one batch, then look, split,
 * background. A scene whose background is the camera never starts it by itself: like a link, it
 * asks first (`options.askCamera`), and the background in force stays until the visitor says yes.
 */
export function applySceneState(controller: WindshieldController, state: SceneState, options: ApplySceneOptions = {}): void {
  controller.setParams(state.params);
  for (const [name, value] of Object.entries(state.look)) controller.set(name, value);
  if (state.split !== undefined && state.split !== controller.split) controller.setSplit(state.split);
  if (state.background === undefined) return;
  if (backgroundFromUrl(state.background).kind !== 'webcam') {
    controller.setBackground(state.background);
    return;
  }
  if (options.background !== undefined && backgroundFromUrl(options.background).kind === 'webcam') return; // showing already
  if (options.askCamera === undefined) {
    options.onMessage?.('This scene shows your camera behind the glass: choose "webcam" under background to use it.');
    return;
  }
  let pending = true;
  options.askCamera(CAMERA_QUESTION, () => {
    if (!pending) return;
    pending = false;
    controller.setBackground({ kind: 'webcam' });
  });
}

export function addDemoPanel(
  gui: GUI,
  controller: WindshieldController,
  options: {
    onMessage: (message: string) => void;
    onApplied?: () => void;
    background?: () => string | undefined;
    /** Asks before a scene file or a stored preset turns the camera on (see ApplySceneOptions). */
    askCamera?: (question: string, accept: () => void) => void;
  },
): DemoPanel {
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
      applySceneState(controller, state, { askCamera: options.askCamera, onMessage: options.onMessage, background: options.background?.() });
      options.onApplied?.();
    },
    onMessage: options.onMessage,
  });
  return { record, render, presets };
}
