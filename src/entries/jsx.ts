/**
 * The attributes of <windshield-rain> as JSX and template type checkers see them. Numbers may be
 * given as numbers or as their decimal text; flags are present or absent.
 */
import type { GlassPresetName, WiperMode } from '../sim/params';
import type { WindshieldRainElement } from '../widget/element';

export interface WindshieldRainOwnAttributes {
  /** Rain rate, mm/h (0–500). */
  rain?: number | `${number}`;
  /** Car speed, km/h (0–400). */
  speed?: number | `${number}`;
  /** Crosswind, km/h (−200–200, + to the right). */
  crosswind?: number | `${number}`;
  wiper?: WiperMode;
  /** Pause between intermittent strokes, s (0–60). */
  'wiper-interval'?: number | `${number}`;
  /** 0–10. */
  'time-scale'?: number | `${number}`;
  /** Integer ≥ 0. */
  seed?: number | `${number}`;
  glass?: GlassPresetName;
  /** An image or video URL, or `webcam`; empty: the road scene. */
  src?: string;
  paused?: boolean;
  gui?: boolean;
  split?: boolean;
  /** `false` hides the micro-droplet layer. */
  mist?: boolean | 'true' | 'false';
  /** The micro-droplet map's address; empty: the map shipped with the package; `none`: no mist layer. */
  'micro-droplet-url'?: string;
  /** Simulated seconds a fresh glass is rained on before it is shown, 0–600 (default 20; 0: a dry glass at once). */
  settle?: number | `${number}`;
}

/** The tag's attributes with the generic ones of any element, for a JSX without its own element props. */
export interface WindshieldRainAttributes extends WindshieldRainOwnAttributes {
  id?: string;
  class?: string;
  className?: string;
  style?: string | Record<string, string | number>;
  slot?: string;
  ref?: unknown;
  children?: unknown;
}

/**
 * The tag's props in a framework whose JSX has element props of its own (React 19's
 * `React.JSX.IntrinsicElements` lives in the 'react' module, not the global namespace): its
 * props for an HTML element (`key`, `ref`, `onClick`, `style`, …) with the tag's attributes in
 * place of any of the same name. In React:
 * `'windshield-rain': WindshieldRainProps<React.DetailedHTMLProps<React.HTMLAttributes<WindshieldRainElement>, WindshieldRainElement>>`.
 */
export type WindshieldRainProps<ElementProps> = Omit<ElementProps, keyof WindshieldRainOwnAttributes> & WindshieldRainOwnAttributes;

declare global {
  // JSX with a global JSX namespace (Preact's and React's classic runtimes, Vue, Solid through
  // their own augmentation); React 19's namespace is the module's: WindshieldRainProps, the README.
  namespace JSX {
    interface IntrinsicElements {
      'windshield-rain': WindshieldRainAttributes;
    }
  }
}

export type { WindshieldRainElement };
