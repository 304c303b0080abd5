/**
 * <windshield-rain>: the windshield as a custom element.
 *
 *   <windshield-rain rain="8" speed="90" wiper="low" glass="fas" src="clip.mp4" gui></windshield-rain>
 *
 * Lifecycle (after google/model-viewer): observers start in connectedCallback and stop in
 * disconnectedCallback; the GPU resources are freed one microtask after removal, so moving the
 * element in the DOM keeps them (and always keeps the simulation); removed for good, it frees
 * them and leaves the page's one WebGL renderer (player.ts). It renders only while on screen and the tab is
 * visible, and survives a WebGL context loss with its simulation intact.
 *
 * prefers-reduced-motion: an element without a `paused` attribute starts paused under
 * `prefers-reduced-motion: reduce`, showing a play button; the user starts it.
 */
import { PARAM_SPECS, GLASS_PRESETS, validateParam, type GlassPresetName, type ParamName, type SetResult, type WiperMode } from '../sim';
import { WindshieldController, backgroundFromUrl } from './controller';
import { LOOK_SPECS, type LookName } from '../render/settings';
import { describeValue, parseDecimal } from '../sim/describe';
import { bindGui, type GuiBinding } from './gui';
import { glassPresetOf } from './glassPresets';
import { WindshieldPlayer, type PlayerStats } from './player';
import { MAX_SETTLE, SCENE_SETTLE, SCENE_SETTLE_BUDGET } from './playerOptions';
import { baseSceneParams } from './presets';
import { ELEMENT_CSS, GUI_CSS } from './styles';

/** The tag name. */
export const WINDSHIELD_TAG = 'windshield-rain';

type AttributeKind =
  | { kind: 'param'; param: ParamName }
  | { kind: 'glass' }
  | { kind: 'src' }
  | { kind: 'map' }
  | { kind: 'settle' }
  | { kind: 'flag'; fallback: boolean }
  | { kind: 'look'; look: LookName };

/** Observed attributes and what each drives. Property names are the camelCase of the attribute. */
const ATTRIBUTES: Readonly<Record<string, AttributeKind>> = {
  'rain': { kind: 'param', param: 'rainRate' },
  'speed': { kind: 'param', param: 'carSpeed' },
  'crosswind': { kind: 'param', param: 'crosswind' },
  'wiper': { kind: 'param', param: 'wiperMode' },
  'wiper-interval': { kind: 'param', param: 'wiperInterval' },
  'time-scale': { kind: 'param', param: 'timeScale' },
  'seed': { kind: 'param', param: 'seed' },
  'glass': { kind: 'glass' },
  'src': { kind: 'src' },
  'micro-droplet-url': { kind: 'map' },
  'settle': { kind: 'settle' },
  'paused': { kind: 'flag', fallback: false },
  'gui': { kind: 'flag', fallback: false },
  'split': { kind: 'flag', fallback: false },
  'mist': { kind: 'look', look: 'mist' },
};

const ELEMENT_DEFAULTS = baseSceneParams();
const DEFAULT_GLASS: GlassPresetName = 'fas';

// a stand-in base class where there is no DOM (importing the library in Node for the simulation)
const ElementBase: typeof HTMLElement = typeof HTMLElement === 'undefined' ? (class {} as typeof HTMLElement) : HTMLElement;

let elementSheet: CSSStyleSheet | null = null;
let guiSheet: CSSStyleSheet | null = null;

/** Constructable stylesheets: no <style> text, so a strict style-src CSP allows them. */
function sheets(): { element: CSSStyleSheet; gui: CSSStyleSheet } {
  if (elementSheet === null) {
    elementSheet = new CSSStyleSheet();
    elementSheet.replaceSync(ELEMENT_CSS);
  }
  if (guiSheet === null) {
    guiSheet = new CSSStyleSheet();
    guiSheet.replaceSync(GUI_CSS);
  }
  return { element: elementSheet, gui: guiSheet };
}

function describeDefault(param: ParamName): string {
  const spec = PARAM_SPECS[param];
  const value = ELEMENT_DEFAULTS[param];
  return spec.unit ? `${String(value)} ${spec.unit}` : JSON.stringify(value);
}

/**
 * The custom element. Register it with {@link defineWindshieldElement} (importing
 * `windshield-rain/element` or the standalone file does). Attributes are live; a bad value is
 * reported once and the default kept.
 *
 * @tagname windshield-rain
 * @summary Rain on a car windshield over a video, a picture or the procedural road, in WebGL2.
 * @attr {number} rain - Rain rate, mm/h (0–500). Default 8.
 * @attr {number} speed - Car speed, km/h (0–400). Default 60.
 * @attr {number} crosswind - Crosswind, km/h, + to the right (−200–200). Default 0.
 * @attr {"off" | "intermittent" | "low" | "high"} wiper - Wiper mode. Default off.
 * @attr {number} wiper-interval - Pause between intermittent strokes, s (0–60). Default 4.
 * @attr {number} time-scale - Simulated seconds per real second (0–10). Default 1.
 * @attr {number} seed - Random seed, integer ≥ 0. Default 1.
 * @attr {"untreated" | "silicone" | "fas" | "ods" | "superhydrophobic"} glass - Glass preset. Default fas.
 * @attr {string} src - Video or picture URL behind the glass, or `webcam`; empty: the road scene.
 * @attr {string} micro-droplet-url - The micro-droplet map's address; empty: the map shipped with the package; `none`: no mist layer.
 * @attr {number} settle - Simulated seconds a fresh glass is rained on before it is first shown (0–600; 0: a dry glass at once), within 3 s of the page's time. Default 20.
 * @attr {boolean} paused - Present: paused.
 * @attr {boolean} gui - Present: the lil-gui panel.
 * @attr {boolean} split - Present: untreated glass left, the chosen glass right.
 * @attr {boolean} mist - `false` hides the micro-droplet layer.
 * @fires {CustomEvent<{ message: string }>} windshield-message - Something the user should know (a bad value, a background or map that did not load).
 * @csspart canvas - The WebGL canvas.
 */
export class WindshieldRainElement extends ElementBase {
  static get observedAttributes(): string[] {
    return Object.keys(ATTRIBUTES);
  }

  /** The controller: set(), pause(), resume(), step(), stats(), setBackground(), setSplit()… */
  readonly controller: WindshieldController;

  private readonly player: WindshieldPlayer;
  private readonly root: ShadowRoot;
  private canvas: HTMLCanvasElement;
  private readonly labels: HTMLDivElement;
  private readonly leftLabel: HTMLSpanElement;
  private readonly rightLabel: HTMLSpanElement;
  private readonly messageBox: HTMLDivElement;
  private readonly playButton: HTMLButtonElement;
  private readonly guiBox: HTMLDivElement;
  private panel: GuiBinding | null = null;
  // bumped by every connect and disconnect: a pending release checks it is still the latest
  private lifecycle = 0;
  private messageTimer: ReturnType<typeof setTimeout> | undefined;
  private reducedMotionChecked = false;

  constructor() {
    super();
    this.root = this.attachShadow({ mode: 'open' });
    const { element, gui } = sheets();
    this.root.adoptedStyleSheets = [element, gui];

    this.canvas = this.createCanvas();
    this.labels = this.make('div', 'labels');
    this.labels.hidden = true;
    this.leftLabel = this.make('span', 'label left');
    this.rightLabel = this.make('span', 'label right');
    this.labels.append(this.leftLabel, this.rightLabel);
    this.messageBox = this.make('div', 'message');
    this.messageBox.setAttribute('role', 'status');
    this.messageBox.hidden = true;
    this.playButton = this.make('button', 'play');
    this.playButton.type = 'button';
    this.playButton.textContent = '▶ play';
    this.playButton.setAttribute('aria-label', 'Play the rain animation');
    this.playButton.hidden = true;
    this.playButton.addEventListener('click', () => this.player.resume());
    this.guiBox = this.make('div', 'gui');
    this.root.append(this.canvas, this.labels, this.messageBox, this.playButton, this.guiBox);

    this.player = new WindshieldPlayer({
      params: ELEMENT_DEFAULTS,
      settle: SCENE_SETTLE,
      settleBudget: SCENE_SETTLE_BUDGET,
      maxPixelRatio: 2,
      roadMaxWidth: 1024,
      onMessage: (text) => this.showMessage(text),
    });
    this.player.onChange = () => this.refresh();
    this.player.onCanvasReplaced = (canvas) => (this.canvas = canvas);
    this.controller = new WindshieldController(this.player, null, false);
  }

  // --- lifecycle ----------------------------------------------------------------------------

  connectedCallback(): void {
    this.lifecycle++;
    this.player.attach(this.canvas);
    if (!this.reducedMotionChecked) {
      this.reducedMotionChecked = true;
      if (!this.hasAttribute('paused') && globalThis.matchMedia?.('(prefers-reduced-motion: reduce)').matches) this.player.pause();
    }
    this.player.connect();
    this.refresh();
  }

  disconnectedCallback(): void {
    this.player.disconnect();
    clearTimeout(this.messageTimer);
    const token = ++this.lifecycle;
    // a move is a disconnect and a connect in the same task: wait a microtask before freeing the GPU
    queueMicrotask(() => {
      if (token !== this.lifecycle || this.isConnected) return;
      this.player.release();
    });
  }

  attributeChangedCallback(name: string, _old: string | null, value: string | null): void {
    const spec = ATTRIBUTES[name];
    if (spec === undefined) return;
    switch (spec.kind) {
      case 'param':
        this.applyParam(name, spec.param, value);
        break;
      case 'glass':
        this.applyGlass(value);
        break;
      case 'src':
        this.player.setBackground(backgroundFromUrl(value ?? ''));
        break;
      case 'map':
        // absent or empty: the map shipped with the package; "none": no mist layer
        this.player.setMicroDropletUrl(value === null || value.trim() === '' ? undefined : value.trim().toLowerCase() === 'none' ? null : value.trim());
        break;
      case 'settle': {
        const seconds = value === null ? SCENE_SETTLE : parseDecimal(value.trim());
        if (Number.isFinite(seconds) && seconds >= 0 && seconds <= MAX_SETTLE) this.player.setSettle(seconds);
        else {
          this.warnAttribute(name, value ?? '', `not simulated seconds in [0, ${MAX_SETTLE}]`, String(SCENE_SETTLE));
          this.player.setSettle(SCENE_SETTLE);
        }
        break;
      }
      case 'flag': {
        const on = this.parseFlag(name, value, spec.fallback);
        if (name === 'paused') this.player.paused = on;
        else if (name === 'split') this.player.setSplit(on);
        else this.showGui(on);
        break;
      }
      case 'look': {
        const look = LOOK_SPECS[spec.look];
        // a flag attribute ('', the name, true, false); other kinds as their text
        this.player.set(spec.look, look.kind === 'flag' ? this.parseFlag(name, value, look.default) : (value ?? look.default));
        break;
      }
    }
  }

  // --- properties (camelCase of the attributes; getters give the values in force) -----------

  /** Rain rate, mm/h (attribute `rain`, 0–500). */
  get rain(): number {
    return this.player.params.rainRate;
  }
  set rain(value: number) {
    this.reflect('rain', value);
  }

  /** Car speed, km/h (attribute `speed`, 0–400). */
  get speed(): number {
    return this.player.params.carSpeed;
  }
  set speed(value: number) {
    this.reflect('speed', value);
  }

  /** Crosswind, km/h, + to the right (attribute `crosswind`, −200–200). */
  get crosswind(): number {
    return this.player.params.crosswind;
  }
  set crosswind(value: number) {
    this.reflect('crosswind', value);
  }

  /** Wiper mode: off, intermittent, low, high (attribute `wiper`). */
  get wiper(): WiperMode {
    return this.player.params.wiperMode;
  }
  set wiper(value: WiperMode) {
    this.reflect('wiper', value);
  }

  /** Pause between intermittent strokes, s (attribute `wiper-interval`, 0–60). */
  get wiperInterval(): number {
    return this.player.params.wiperInterval;
  }
  set wiperInterval(value: number) {
    this.reflect('wiper-interval', value);
  }

  /** Simulated seconds per real second (attribute `time-scale`, 0–10). */
  get timeScale(): number {
    return this.player.params.timeScale;
  }
  set timeScale(value: number) {
    this.reflect('time-scale', value);
  }

  /** Random seed, integer ≥ 0 (attribute `seed`). */
  get seed(): number {
    return this.player.params.seed;
  }
  set seed(value: number) {
    this.reflect('seed', value);
  }

  /** Glass preset: untreated, silicone, fas, ods, superhydrophobic; 'custom' for other angles (attribute `glass`). */
  get glass(): GlassPresetName | 'custom' {
    return glassPresetOf(this.player.params) ?? 'custom';
  }
  set glass(value: GlassPresetName) {
    this.reflect('glass', value);
  }

  /** Video or picture URL behind the glass; empty for the road scene (attribute `src`). */
  get src(): string {
    return this.getAttribute('src') ?? '';
  }
  set src(value: string) {
    this.reflect('src', value);
  }

  /**
   * The micro-droplet map's address (attribute `micro-droplet-url`): empty for the map shipped
   * with the package, `none` for no mist layer. Relative addresses resolve against the page.
   */
  get microDropletUrl(): string {
    return this.getAttribute('micro-droplet-url') ?? '';
  }
  set microDropletUrl(value: string) {
    this.reflect('micro-droplet-url', value);
  }

  /**
   * Simulated seconds a fresh glass is rained on before it is first shown (attribute `settle`,
   * 0–600, default 20): the first frame is the scene's steady state; 0 shows a dry glass at once.
   */
  get settle(): number {
    return this.player.settleSeconds;
  }
  set settle(value: number) {
    this.reflect('settle', value);
  }

  /** Paused (attribute `paused`). */
  get paused(): boolean {
    return this.player.paused;
  }
  set paused(value: boolean) {
    this.toggleAttribute('paused', Boolean(value));
  }

  /** Split view: untreated glass left, the chosen glass right (attribute `split`). */
  get split(): boolean {
    return this.player.split;
  }
  set split(value: boolean) {
    this.toggleAttribute('split', Boolean(value));
  }

  /** The micro-droplet layer, on by default (attribute `mist="false"` turns it off). */
  get mist(): boolean {
    return this.player.settings.mist;
  }
  set mist(value: boolean) {
    if (value === null || value === undefined) this.removeAttribute('mist');
    else this.setAttribute('mist', value ? 'true' : 'false');
  }

  /** The lil-gui panel (attribute `gui`). */
  get gui(): boolean {
    return this.hasAttribute('gui');
  }
  set gui(value: boolean) {
    this.toggleAttribute('gui', Boolean(value));
  }

  // --- methods ------------------------------------------------------------------------------

  /** Sets any simulation parameter or look setting by name (see the controller). */
  set(name: string, value: unknown): SetResult {
    return this.controller.set(name, value);
  }

  pause(): void {
    this.player.pause();
  }

  resume(): void {
    this.player.resume();
  }

  /** FPS, drops on the glass, ms in simulation and rendering, and the water budget. */
  stats(): PlayerStats {
    return this.player.stats();
  }

  // --- internals ----------------------------------------------------------------------------

  private make<K extends keyof HTMLElementTagNameMap>(tag: K, className: string): HTMLElementTagNameMap[K] {
    const element = document.createElement(tag);
    element.className = className;
    return element;
  }

  private createCanvas(): HTMLCanvasElement {
    const canvas = this.make('canvas', 'canvas');
    canvas.setAttribute('part', 'canvas');
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', 'Rain drops on a car windshield');
    return canvas;
  }

  /** A property set: null or undefined removes the attribute (back to the default), anything else is its text. */
  private reflect(name: string, value: unknown): void {
    if (value === null || value === undefined) this.removeAttribute(name);
    else this.setAttribute(name, String(value));
  }

  private warnAttribute(name: string, value: string, problem: string, fallback: string): void {
    console.warn(`<${WINDSHIELD_TAG}> ${name}=${describeValue(value)}: ${problem}; using the default ${fallback}.`);
  }

  private applyParam(name: string, param: ParamName, value: string | null): void {
    const spec = PARAM_SPECS[param];
    let parsed: unknown = ELEMENT_DEFAULTS[param];
    if (value !== null) {
      const text = value.trim();
      // numbers as HTML reads them (no hex, no Infinity); keywords in any case, as HTML's enumerated attributes
      const candidate = spec.kind === 'number' ? parseDecimal(text) : text.toLowerCase();
      const check = validateParam(param, candidate);
      if (check.ok) parsed = candidate;
      else {
        const problem =
          spec.kind === 'choice'
            ? `not one of ${spec.options.join(', ')}`
            : !Number.isFinite(candidate as number)
              ? 'not a number'
              : check.message.replace(/^\w+: /, '');
        this.warnAttribute(name, value, problem, describeDefault(param));
      }
    }
    this.player.set(param, parsed);
  }

  private applyGlass(value: string | null): void {
    let preset: GlassPresetName = DEFAULT_GLASS;
    if (value !== null) {
      const text = value.trim().toLowerCase();
      if (Object.prototype.hasOwnProperty.call(GLASS_PRESETS, text)) preset = text as GlassPresetName;
      else this.warnAttribute('glass', value, `not one of ${Object.keys(GLASS_PRESETS).join(', ')}`, DEFAULT_GLASS);
    }
    this.player.set('glass', preset);
  }

  private parseFlag(name: string, value: string | null, fallback: boolean): boolean {
    if (value === null) return fallback;
    const text = value.trim().toLowerCase();
    if (text === '' || text === 'true' || text === name) return true;
    if (text === 'false') return false;
    this.warnAttribute(name, value, 'not true or false', String(fallback));
    return fallback;
  }

  private showGui(on: boolean): void {
    if (on && this.panel === null) {
      this.panel = bindGui(this.player, {
        full: false,
        gui: { container: this.guiBox, injectStyles: false, title: 'controls', width: 230 },
      });
      this.panel.gui.close();
    } else if (!on && this.panel !== null) {
      this.panel.destroy();
      this.panel = null;
    }
  }

  private showMessage(text: string): void {
    console.warn(`<${WINDSHIELD_TAG}> ${text}`);
    this.messageBox.textContent = text;
    this.messageBox.hidden = false;
    clearTimeout(this.messageTimer);
    this.messageTimer = setTimeout(() => (this.messageBox.hidden = true), 6000);
    this.dispatchEvent(new CustomEvent('windshield-message', { detail: { message: text }, bubbles: true, composed: true }));
  }

  private refresh(): void {
    const split = this.player.split;
    this.labels.hidden = !split;
    if (split) {
      const { left, right } = this.player.splitLabels();
      this.leftLabel.textContent = left;
      this.rightLabel.textContent = right;
    }
    this.playButton.hidden = !this.player.paused;
    this.panel?.refresh();
  }
}

/** Registers <windshield-rain> (once; later calls do nothing). Returns the class. */
export function defineWindshieldElement(tag = WINDSHIELD_TAG): typeof WindshieldRainElement {
  if (typeof customElements !== 'undefined' && customElements.get(tag) === undefined) {
    customElements.define(tag, tag === WINDSHIELD_TAG ? WindshieldRainElement : class extends WindshieldRainElement {});
  }
  return WindshieldRainElement;
}

declare global {
  interface HTMLElementTagNameMap {
    'windshield-rain': WindshieldRainElement;
  }
}
