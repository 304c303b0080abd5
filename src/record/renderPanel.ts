/**
 * The demo's "render a video" panel: pick a video, an output size and a seed; every frame goes
 * through the windshield with the scene on screen (renderOffline), with a progress bar (frames,
 * frames per second, time left), cancel, and the file offered for download; what the render warns
 * about (a gap between frames shortened, a bad scene entry) shows under the bar. Ground truth for
 * datasets is the batch command's job (`npm run render -- --ground-truth`): it writes files.
 */
import { downloadBlob, recordingFileName } from '../widget/recorder';
import { formatElapsed } from './recordControl';
import type { OfflineScene } from './scene';

const SIZES: readonly string[] = ['input', '640x360', '1280x720', '1920x1080'];

export class RenderPanel {
  readonly element: HTMLDivElement;
  private readonly file: HTMLInputElement;
  private readonly size: HTMLSelectElement;
  private readonly seed: HTMLInputElement;
  private readonly start: HTMLButtonElement;
  private readonly cancel: HTMLButtonElement;
  private readonly bar: HTMLProgressElement;
  private readonly readout: HTMLSpanElement;
  private controller: AbortController | null = null;

  /** `scene()` gives the scene on screen (preset, parameters, seed, look) when a render starts. */
  constructor(private readonly scene: () => OfflineScene) {
    this.element = document.createElement('div');
    this.element.className = 'wr-render';
    this.file = document.createElement('input');
    this.file.type = 'file';
    this.file.accept = 'video/*';
    this.file.setAttribute('aria-label', 'video to render');
    this.size = document.createElement('select');
    this.size.setAttribute('aria-label', 'output size');
    for (const s of SIZES) {
      const option = document.createElement('option');
      option.value = s;
      option.textContent = s === 'input' ? "input's size" : s.replace('x', ' × ');
      this.size.append(option);
    }
    this.size.value = '1280x720';
    this.seed = document.createElement('input');
    this.seed.type = 'number';
    this.seed.min = '0';
    this.seed.step = '1';
    this.seed.setAttribute('aria-label', 'seed');
    this.seed.placeholder = 'seed';
    this.start = document.createElement('button');
    this.start.type = 'button';
    this.start.textContent = 'Render video';
    this.cancel = document.createElement('button');
    this.cancel.type = 'button';
    this.cancel.textContent = 'Cancel';
    this.cancel.disabled = true;
    this.bar = document.createElement('progress');
    this.bar.max = 1;
    this.bar.value = 0;
    this.readout = document.createElement('span');
    this.readout.className = 'wr-render-readout';
    this.readout.setAttribute('aria-live', 'polite');
    const row = (...nodes: HTMLElement[]): HTMLDivElement => {
      const div = document.createElement('div');
      div.className = 'wr-render-row';
      div.append(...nodes);
      return div;
    };
    this.element.append(row(this.file), row(this.size, this.seed), row(this.start, this.cancel), row(this.bar), row(this.readout));
    this.start.addEventListener('click', () => void this.run());
    this.cancel.addEventListener('click', () => this.controller?.abort());
  }

  private async run(): Promise<void> {
    const video = this.file.files?.[0];
    if (!video) {
      this.readout.textContent = 'Choose a video first.';
      return;
    }
    const scene = this.scene();
    if (this.seed.value !== '') {
      const seed = Number(this.seed.value);
      if (Number.isInteger(seed) && seed >= 0) scene.seed = seed;
      else {
        this.readout.textContent = `Seed ${this.seed.value} is not a whole number ≥ 0.`;
        return;
      }
    }
    const match = /^(\d+)x(\d+)$/.exec(this.size.value);
    this.controller = new AbortController();
    this.start.disabled = true;
    this.cancel.disabled = false;
    this.bar.value = 0;
    this.readout.textContent = 'starting…';
    // warnings of this render: the first few, each clipped, shown after the progress
    const notes: string[] = [];
    let more = 0;
    const withNotes = (text: string): string => (notes.length ? `${text} — ${notes.join(' · ')}${more ? ` (and ${more} more, in the console)` : ''}` : text);
    try {
      const { renderOffline } = await import('./offline');
      const result = await renderOffline({
        input: video,
        scene,
        width: match ? Number(match[1]) : undefined,
        height: match ? Number(match[2]) : undefined,
        signal: this.controller.signal,
        onWarning: (message) => {
          console.warn(`windshield-rain: ${message}`);
          if (notes.length < 3) notes.push(message.length > 200 ? `${message.slice(0, 199)}…` : message);
          else more++;
        },
        onProgress: (p) => {
          if (p.total) this.bar.value = p.done / p.total;
          this.readout.textContent = withNotes(`frame ${p.done}${p.total ? ` of ${p.total}` : ''} · ${p.fps.toFixed(1)} fps · ${Number.isFinite(p.remaining) ? `${formatElapsed(p.remaining)} left` : ''}`);
        },
      });
      const extension = result.mimeType.includes('mp4') ? 'mp4' : 'webm';
      if (result.video) downloadBlob(result.video, recordingFileName(extension, 'windshield-rain-render'));
      this.readout.textContent = withNotes(`${result.frames} frames at ${result.width} × ${result.height} in ${formatElapsed(result.seconds)} (${result.fps.toFixed(1)} fps)`);
      this.bar.value = 1;
    } catch (error) {
      this.readout.textContent = (error as Error).name === 'AbortError' ? 'Cancelled.' : `Render failed: ${(error as Error).message}`;
    } finally {
      this.controller = null;
      this.start.disabled = false;
      this.cancel.disabled = true;
    }
  }

  dispose(): void {
    this.controller?.abort();
    this.element.remove();
  }
}
