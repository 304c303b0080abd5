/**
 * Whether a player's requestAnimationFrame loop may run: any one blocker stops it (no canvas, not
 * connected, off-screen, the tab hidden, the WebGL context lost). The gate owns the observers
 * that block and unblock it (IntersectionObserver on the canvas, the page's visibility) and the
 * animation frame request itself.
 */
export type Blocker = 'detached' | 'disconnected' | 'offscreen' | 'hidden' | 'context';

export class LoopGate {
  private readonly blockers = new Set<Blocker>(['detached', 'disconnected']);
  private raf = 0;
  private intersection: IntersectionObserver | null = null;

  /** `frame` runs every animation frame while nothing blocks; `onStart` each time the loop (re)starts. */
  constructor(
    private readonly frame: (time: number) => void,
    private readonly onStart: () => void,
  ) {}

  /** True while nothing blocks the loop. */
  get open(): boolean {
    return this.blockers.size === 0;
  }

  has(reason: Blocker): boolean {
    return this.blockers.has(reason);
  }

  block(reason: Blocker): void {
    this.blockers.add(reason);
    if (this.raf !== 0) {
      cancelAnimationFrame(this.raf);
      this.raf = 0;
    }
  }

  unblock(reason: Blocker): void {
    this.blockers.delete(reason);
    if (this.blockers.size === 0 && this.raf === 0) {
      this.onStart();
      this.raf = requestAnimationFrame(this.tick);
    }
  }

  /** Forgets `reason` without starting the loop (a blocker that no longer applies once detached). */
  clear(reason: Blocker): void {
    this.blockers.delete(reason);
  }

  /** Blocks while `canvas` is off-screen or the tab hidden, until unobserve(). */
  observe(canvas: HTMLCanvasElement): void {
    this.intersection = new IntersectionObserver((entries) => {
      if (entries[entries.length - 1].isIntersecting) this.unblock('offscreen');
      else this.block('offscreen');
    });
    this.intersection.observe(canvas);
    document.addEventListener('visibilitychange', this.onVisibility);
    this.onVisibility();
  }

  unobserve(): void {
    this.intersection?.disconnect();
    this.intersection = null;
    document.removeEventListener('visibilitychange', this.onVisibility);
    this.blockers.delete('offscreen');
    this.blockers.delete('hidden');
  }

  private readonly tick = (time: number): void => {
    this.raf = requestAnimationFrame(this.tick);
    this.frame(time);
  };

  private readonly onVisibility = (): void => {
    if (document.visibilityState === 'hidden') this.block('hidden');
    else this.unblock('hidden');
  };
}
