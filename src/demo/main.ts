/**
 * The demo page: the windshield full-window over the procedural road, the lil-gui panel, scene
 * presets, the scene in the URL, the split view, drag-and-drop backgrounds, keyboard shortcuts and
 * `window.windshield` for scripting.
 */
import { WIPER_MODES } from '../sim';
import { bindGui, type GuiBinding } from '../widget/gui';
import { WindshieldController, backgroundFromUrl, presetParams } from '../widget/controller';
import { WindshieldPlayer } from '../widget/player';
import { SCENE_PRESETS, presetBackground, presetLook, type ScenePresetName } from '../widget/presets';
import type { BackgroundSpec } from '../background';
import { DEMO_FOV, DEMO_SETTLE } from './camera';
import { StatsReadout } from './stats';
import { Toasts } from './toast';
import { readSceneState, writeSceneState } from '../widget/sceneState';
import { GUI_CSS } from '../widget/styles';
import { addDemoPanel } from '../record/demoPanel';

/** window.windshield: the controller, plus the panel and the link of the scene. */
export class DemoController extends WindshieldController {
  constructor(
    player: WindshieldPlayer,
    private readonly binding: GuiBinding,
  ) {
    super(player);
  }

  /** The lil-gui panel. */
  get gui(): GuiBinding {
    return this.binding;
  }

  /** A link that reopens the scene as it is now. */
  shareUrl(): string {
    return location.origin + location.pathname + query(this.player);
  }

  override preset(name: string): ReturnType<WindshieldController['preset']> {
    const result = super.preset(name);
    this.binding.refresh();
    return result;
  }
}

declare global {
  interface Window {
    windshield: DemoController;
  }
}

const byId = <T extends HTMLElement>(id: string): T => {
  const element = document.getElementById(id);
  if (element === null) throw new Error(`the page lacks #${id}`);
  return element as T;
};

const canvas = byId<HTMLCanvasElement>('view');
const labels = byId<HTMLDivElement>('labels');
const leftLabel = byId<HTMLSpanElement>('label-left');
const rightLabel = byId<HTMLSpanElement>('label-right');
const toasts = new Toasts(byId('toasts'));
const stats = new StatsReadout(byId('stats'));
const fileInput = byId<HTMLInputElement>('file');

const message = (text: string): void => {
  console.warn(`[windshield] ${text}`);
  toasts.show(text);
};

// the scene: the base scene, a preset, then the link's values
const state = readSceneState(location.search, message);
// a link may name a picture or video, but the camera only with the visitor's yes
const linked: BackgroundSpec = state.background ? backgroundFromUrl(state.background) : (presetBackground(state.preset ?? 'default', null) ?? { kind: 'road' });
const player = new WindshieldPlayer({
  params: presetParams(state.preset ?? 'default'),
  settings: { ...presetLook(state.preset ?? 'default'), ...state.look },
  split: state.split ?? (state.preset !== undefined && 'split' in SCENE_PRESETS[state.preset]),
  background: linked.kind === 'webcam' ? { kind: 'road' } : linked,
  roadMaxWidth: 2048,
  fov: DEMO_FOV,
  settle: DEMO_SETTLE,
  onMessage: message,
});
// (the player checks every value, the look settings above included, and reports what it rejects)
player.applyParams(state.params);
if (linked.kind === 'webcam') {
  toasts.ask('This link shows your camera behind the glass. Use the camera?', 'Use the camera', () => player.setBackground({ kind: 'webcam' }));
}

// lil-gui's stylesheet as a constructed sheet: its injected <style> is blocked by the page's CSP
const guiSheet = new CSSStyleSheet();
guiSheet.replaceSync(GUI_CSS);
document.adoptedStyleSheets = [...document.adoptedStyleSheets, guiSheet];
const binding = bindGui(player, { full: true, gui: { injectStyles: false } });
const gui = binding.gui;

// presets
const presetModel = { preset: state.preset ?? 'default' };
const presetOptions: Record<string, string> = {};
for (const [name, preset] of Object.entries(SCENE_PRESETS)) presetOptions[preset.label] = name;
const presetFolder = gui.addFolder('presets');
presetFolder.add(presetModel, 'preset', presetOptions).name('scene').onChange((name: ScenePresetName) => controller.preset(name));
presetFolder.add({ copy: () => copyLink() }, 'copy').name('copy link to this scene');
// the preset folder first: it is what a visitor tries first
gui.$children.prepend(presetFolder.domElement);

// background
const backgroundModel = {
  url: state.background && state.background !== 'webcam' ? state.background : '',
  road: () => player.setBackground({ kind: 'road' }),
  file: () => fileInput.click(),
  show: () => {
    if (backgroundModel.url.trim() === '') message('Type a video or picture address first.');
    else player.setBackground(backgroundFromUrl(backgroundModel.url));
  },
  webcam: () => player.setBackground({ kind: 'webcam' }),
};
const backgroundFolder = gui.addFolder('background');
backgroundFolder.add(backgroundModel, 'road').name('road scene (built in)');
backgroundFolder.add(backgroundModel, 'file').name('video or picture file…');
backgroundFolder.add(backgroundModel, 'url').name('video / picture URL').onFinishChange(() => backgroundModel.show());
backgroundFolder.add(backgroundModel, 'show').name('show the URL');
backgroundFolder.add(backgroundModel, 'webcam').name('webcam');
backgroundFolder.close();

// links at the foot of the panel
const footer = document.createElement('div');
footer.className = 'panel-links';
const validation = document.createElement('a');
validation.href = 'src/pages/validation.html';
validation.textContent = 'Validation';
validation.title = 'the simulation against the paper: fig. 4 zones, water budget';
const embed = document.createElement('a');
embed.href = 'src/pages/embed.html';
embed.textContent = 'Embed example';
const keys = document.createElement('span');
keys.textContent = 'space pause · w wiper · g panel · f fullscreen';
footer.append(validation, embed, keys);
gui.$children.append(footer);

const controller = new DemoController(player, binding);
addDemoPanel(gui, controller, {
  onMessage: message,
  onApplied: () => binding.refresh(),
  background: () => new URLSearchParams(writeSceneState(player.params, player.settings, false, player.backgroundRequest)).get('bg') ?? undefined,
  // a scene file or stored preset naming the camera asks first, as a link does
  askCamera: (question, accept) => toasts.ask(question, 'Use the camera', accept),
});
// like the widget: visitors who ask for reduced motion start paused, and press space to play
if (globalThis.matchMedia?.('(prefers-reduced-motion: reduce)').matches) {
  player.pause();
  binding.refresh();
  message('Paused, as your system asks for reduced motion: press space or untick "pause" to play.');
}
window.windshield = controller;

// split-view labels, the link, the panel: after every change
let urlTimer: ReturnType<typeof setTimeout> | undefined;
player.onChange = () => {
  binding.refresh();
  showLabels();
  clearTimeout(urlTimer);
  urlTimer = setTimeout(() => history.replaceState(null, '', location.pathname + query(player) + location.hash), 300);
};
// the GUI edits `settings` directly for nothing, but a paused frame must still show look changes
gui.onChange(() => player.invalidate());

function query(p: WindshieldPlayer): string {
  return writeSceneState(p.params, p.settings, p.split, p.backgroundRequest);
}

function showLabels(): void {
  labels.hidden = !player.split;
  if (player.split) {
    const { left, right } = player.splitLabels();
    leftLabel.textContent = left;
    rightLabel.textContent = right;
  }
}

function copyLink(): void {
  const url = controller.shareUrl();
  history.replaceState(null, '', url);
  navigator.clipboard?.writeText(url).then(
    () => toasts.show('Link copied.', 'info'),
    () => toasts.show(`Link: ${url}`, 'info'),
  ) ?? toasts.show(`Link: ${url}`, 'info');
}

function showFile(file: File): void {
  const spec: BackgroundSpec = file.type.startsWith('image/') ? { kind: 'image', file } : { kind: 'video', file };
  player.setBackground(spec);
  toasts.show(`Showing ${file.name}.`, 'info');
}

fileInput.addEventListener('change', () => {
  const file = fileInput.files?.[0];
  if (file) showFile(file);
  fileInput.value = '';
});

// drag and drop a video or picture anywhere on the page
const dropHint = byId('drop-hint');
window.addEventListener('dragover', (event) => {
  if (!event.dataTransfer?.types.includes('Files')) return;
  event.preventDefault();
  event.dataTransfer.dropEffect = 'copy';
  dropHint.hidden = false;
});
window.addEventListener('dragleave', (event) => {
  if (event.relatedTarget === null) dropHint.hidden = true;
});
window.addEventListener('drop', (event) => {
  dropHint.hidden = true;
  const file = event.dataTransfer?.files[0];
  if (!file) return;
  event.preventDefault();
  if (!file.type.startsWith('video/') && !file.type.startsWith('image/')) {
    message(`${file.name} is neither a video nor a picture.`);
    return;
  }
  showFile(file);
});

// keyboard: space pause, w wiper, g panel, f fullscreen (not while typing in the panel)
window.addEventListener('keydown', (event) => {
  const target = event.target as HTMLElement | null;
  if (event.ctrlKey || event.metaKey || event.altKey) return;
  if (target && (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA')) return;
  switch (event.key) {
    case ' ':
      event.preventDefault();
      player.paused = !player.paused;
      break;
    case 'w': {
      const next = WIPER_MODES[(WIPER_MODES.indexOf(player.params.wiperMode) + 1) % WIPER_MODES.length];
      player.set('wiperMode', next);
      toasts.show(`Wiper: ${next}`, 'info');
      break;
    }
    case 'g':
      gui.show(gui._hidden);
      break;
    case 'f':
      if (document.fullscreenElement) void document.exitFullscreen().catch(() => {});
      else void document.documentElement.requestFullscreen?.().catch(() => message('Fullscreen is not allowed here.'));
      break;
  }
});

player.onFrame = (p) => stats.update(p);
player.attach(canvas);
player.connect();
showLabels();
