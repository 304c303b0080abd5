import type { WindshieldPlayer } from '../widget/player';

/** The readout in a corner: FPS, drops on the glass, ms in simulation and in rendering. */
export class StatsReadout {
  private last = 0;

  constructor(
    private readonly element: HTMLElement,
    private readonly intervalMs = 250,
  ) {}

  /** Called every frame; touches the DOM a few times a second only. */
  update(player: WindshieldPlayer): void {
    const now = performance.now();
    if (now - this.last < this.intervalMs) return;
    this.last = now;
    const s = player.stats();
    const drops = player.split ? `${s.twinDrops} | ${s.drops}` : String(s.drops);
    this.element.textContent =
      `${s.fps.toFixed(0)} fps · ${drops} drops · sim ${s.simMs.toFixed(2)} ms · render ${s.renderMs.toFixed(2)} ms` +
      (player.paused ? ' · paused' : '');
  }
}
