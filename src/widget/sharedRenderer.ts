/**
 * One WebGL renderer for every windshield on the page, as model-viewer does: browsers allow a
 * page about 16 live WebGL contexts and evict the oldest beyond that, so a page of many widgets
 * cannot give each its own. The renderer draws on a canvas of its own, outside the page; each
 * widget draws its frame there at its own size, then copies it onto its own canvas (2D
 * drawImage), in the same task. Programs, and so shader compiles, are shared by all; every
 * widget's targets, textures and background stay its own. The context lives while a widget uses
 * it: the last release() disposes the renderer and gives the context back. A lost context is not
 * waited for (Chromium does not give a canvas off the page its context back): every widget moves
 * to a fresh renderer at once.
 */
import { WebGLRenderer } from 'three';

/** Called with the fresh renderer after the page's context was lost. */
export type RendererReplaced = (renderer: WebGLRenderer) => void;

let shared: WebGLRenderer | null = null;
const users = new Map<object, RendererReplaced>();
/** Tries at making a fresh renderer after a loss, one a second (the GPU may be restarting). */
const REPLACE_TRIES = 10;

function create(): WebGLRenderer {
  const canvas = document.createElement('canvas');
  const renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false, powerPreference: 'high-performance' });
  // after the users' own handlers (they stop their loops first)
  canvas.addEventListener('webglcontextlost', () => setTimeout(() => replace(renderer, REPLACE_TRIES)), { once: true });
  return renderer;
}

function replace(dead: WebGLRenderer, tries: number): void {
  if (shared !== dead || users.size === 0) return;
  let fresh: WebGLRenderer;
  try {
    fresh = create();
  } catch {
    if (tries > 1) setTimeout(() => replace(dead, tries - 1), 1000);
    return;
  }
  shared = fresh;
  dead.dispose();
  for (const onReplaced of [...users.values()]) onReplaced(fresh);
}

/** The page's renderer, created on first use (throws where WebGL2 is unavailable). */
export function acquireRenderer(user: object, onReplaced: RendererReplaced): WebGLRenderer {
  shared ??= create();
  users.set(user, onReplaced);
  return shared;
}

/** `user` no longer draws; the last one out frees the renderer and its context. */
export function releaseRenderer(user: object): void {
  if (!users.delete(user) || users.size > 0 || shared === null) return;
  const renderer = shared;
  shared = null;
  renderer.dispose();
  renderer.forceContextLoss();
}

/** Widgets drawing with the page's renderer now. */
export function rendererUsers(): number {
  return users.size;
}

/**
 * Sizes the renderer's drawing buffer for one widget's frame: `width` × `height` CSS pixels at
 * `ratio`. Only a change resizes it (a resize reallocates the buffer), so widgets of one size
 * drawing in turn cost nothing here.
 */
export function fitRenderer(renderer: WebGLRenderer, width: number, height: number, ratio: number): void {
  if (renderer.getPixelRatio() !== ratio) renderer.setPixelRatio(ratio);
  const canvas = renderer.domElement;
  if (canvas.width !== Math.floor(width * ratio) || canvas.height !== Math.floor(height * ratio)) renderer.setSize(width, height, false);
}
