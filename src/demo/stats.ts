import type { WindshieldPlayer } from '../widget/player';

/** The readout in a corner: FPS, drops on the glass, ms in simulation and in rendering. */
export class StatsReadout {
  private last = -Infinity;
  /** The player of the frames skipped since the last write, shown when the interval is over (a burst of advance() frames ends on its last one). */
  private pending: WindshieldPlayer | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private readonly flush = (): void => {
    this.timer = null;
    const player = this.pending;
    this.pending = null;
    if (player !== null) this.write(player);
  };

  constructor(
    private readonly element: HTMLElement,
    private readonly intervalMs = 250,
  ) {}

  /** Called every frame; touches the DOM a few times a second only, and always shows the last frame in the end. */
  update(player: WindshieldPlayer): void {
    const now = performance.now();
    if (now - this.last < this.intervalMs) {
      this.pending = player;
      if (this.timer === null) this.timer = setTimeout(this.flush, this.intervalMs - (now - this.last));
      return;
    }
    this.write(player);
  }

  private write(player: WindshieldPlayer): void {
    this.last = performance.now();
    this.pending = null;
    const s = player.stats();
    const drops = player.split ? `${s.twinDrops} | ${s.drops}` : String(s.drops);
    this.element.textContent =
      `${s.fps.toFixed(0)} fps · ${drops} drops · sim ${s.simMs.toFixed(2)} ms · render ${s.renderMs.toFixed(2)} ms` +
      (player.paused ? ' · paused' : '');
  }
}
