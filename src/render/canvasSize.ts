/** Anything sized in CSS pixels (WindshieldRenderer). */
export interface Resizable {
  setSize(width: number, height: number): void;
}

export interface CanvasSizeOptions {
  /** Cap on devicePixelRatio (drawing-buffer pixels per CSS pixel). Default 2. */
  maxPixelRatio?: number;
}

/**
 * Keeps a canvas's drawing buffer the size of its element: a ResizeObserver on the canvas sets the
 * renderer's pixel ratio (devicePixelRatio capped at maxPixelRatio) and resizes `target` in CSS
 * pixels, and a `(resolution: Ndppx)` media query notices devicePixelRatio changes that leave the
 * CSS size alone (browser zoom, a window moved to another monitor). Returns a function that stops
 * observing.
 */
export function followCanvasSize(
  canvas: HTMLCanvasElement,
  renderer: { setPixelRatio(ratio: number): void },
  target: Resizable,
  options: CanvasSizeOptions = {},
): () => void {
  const maxPixelRatio = options.maxPixelRatio ?? 2;
  let width = 0;
  let height = 0;
  let ratio = 0;
  let cssWidth = 0;
  let cssHeight = 0;
  const apply = (w: number, h: number): void => {
    cssWidth = w;
    cssHeight = h;
    const r = Math.min(globalThis.devicePixelRatio || 1, maxPixelRatio);
    w = Math.max(1, Math.round(w));
    h = Math.max(1, Math.round(h));
    if (w === width && h === height && r === ratio) return;
    width = w;
    height = h;
    ratio = r;
    renderer.setPixelRatio(r);
    target.setSize(w, h);
  };
  const observer = new ResizeObserver((entries) => {
    const box = entries[entries.length - 1].contentRect;
    apply(box.width, box.height);
  });
  observer.observe(canvas);
  apply(canvas.clientWidth || canvas.width, canvas.clientHeight || canvas.height);

  // matches until devicePixelRatio leaves its current value; then re-arm at the new one
  let query: MediaQueryList | null = null;
  const onResolution = (): void => {
    watchResolution();
    apply(cssWidth, cssHeight);
  };
  const watchResolution = (): void => {
    query?.removeEventListener('change', onResolution);
    query = typeof matchMedia === 'function' ? matchMedia(`(resolution: ${globalThis.devicePixelRatio || 1}dppx)`) : null;
    query?.addEventListener('change', onResolution);
  };
  watchResolution();

  return () => {
    observer.disconnect();
    query?.removeEventListener('change', onResolution);
    query = null;
  };
}
