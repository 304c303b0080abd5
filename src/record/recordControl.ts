/**
 * The demo's record control: one button (record / stop) with the elapsed time and the file's size
 * while recording, the file offered for download when it stops, and a plain sentence where the
 * browser cannot record. Styled by the project stylesheet (classes only: it runs under a strict
 * Content-Security-Policy).
 */
import { downloadBlob, recordingSupport, type Recording, type RecordingStatus } from '../widget/recorder';

/** What the control drives (the widget controller's record(), stop() and recordingStatus). */
export interface Recordable {
  record(): Promise<void>;
  stop(): Promise<Recording>;
  readonly recordingStatus: RecordingStatus;
}

/** "1:05" */
export function formatElapsed(seconds: number): string {
  const s = Math.floor(Math.max(0, seconds));
  return `${Math.floor(s / 60)}:${String(s % 60).padStart(2, '0')}`;
}

/** "840 kB", "12.3 MB" */
export function formatBytes(bytes: number): string {
  if (bytes < 1e6) return `${Math.round(bytes / 1e3)} kB`;
  return `${(bytes / 1e6).toFixed(1)} MB`;
}

export class RecordControl {
  readonly element: HTMLDivElement;
  private readonly button: HTMLButtonElement;
  private readonly readout: HTMLSpanElement;
  private readonly target: Recordable;
  private readonly onMessage: (message: string) => void;
  private timer: ReturnType<typeof setInterval> | undefined;
  private busy = false;

  constructor(target: Recordable, options: { onMessage?: (message: string) => void; download?: (recording: Recording) => void } = {}) {
    this.target = target;
    this.onMessage = options.onMessage ?? ((m) => console.warn(`windshield-rain: ${m}`));
    const download = options.download ?? ((r: Recording) => downloadBlob(r.blob, r.fileName));
    this.element = document.createElement('div');
    this.element.className = 'wr-record';
    this.button = document.createElement('button');
    this.button.type = 'button';
    this.button.className = 'wr-record-button';
    this.readout = document.createElement('span');
    this.readout.className = 'wr-record-readout';
    this.readout.setAttribute('aria-live', 'polite');
    this.element.append(this.button, this.readout);
    const support = recordingSupport();
    if (support.method === null) {
      this.button.disabled = true;
      this.button.textContent = 'Record';
      this.readout.textContent = `Recording is not available: ${support.reason}.`;
      return;
    }
    this.idle(support.method === 'mediarecorder' ? 'MediaRecorder' : '');
    this.button.addEventListener('click', () => {
      if (this.busy) return;
      this.busy = true;
      const recording = this.target.recordingStatus.state === 'recording';
      (recording ? this.finish(download) : this.begin()).finally(() => {
        this.busy = false;
      });
    });
  }

  private idle(note: string): void {
    this.button.textContent = '● Record';
    this.button.setAttribute('aria-pressed', 'false');
    this.element.classList.remove('wr-recording');
    this.readout.textContent = note;
  }

  private async begin(): Promise<void> {
    try {
      await this.target.record();
    } catch (error) {
      this.onMessage((error as Error).message);
      this.readout.textContent = (error as Error).message;
      return;
    }
    this.button.textContent = '■ Stop';
    this.button.setAttribute('aria-pressed', 'true');
    this.element.classList.add('wr-recording');
    this.show();
    this.timer = setInterval(() => this.show(), 250);
  }

  private show(): void {
    const s = this.target.recordingStatus;
    this.readout.textContent = `${formatElapsed(s.elapsed)} · ${formatBytes(s.bytes)}`;
  }

  private async finish(download: (recording: Recording) => void): Promise<void> {
    clearInterval(this.timer);
    this.readout.textContent = 'finishing…';
    try {
      const recording = await this.target.stop();
      download(recording);
      this.idle(`${recording.fileName} · ${formatElapsed(recording.duration)} · ${formatBytes(recording.blob.size)}`);
    } catch (error) {
      this.onMessage(`recording failed: ${(error as Error).message}`);
      this.idle(`recording failed: ${(error as Error).message}`);
    }
  }

  dispose(): void {
    clearInterval(this.timer);
    this.element.remove();
  }
}
