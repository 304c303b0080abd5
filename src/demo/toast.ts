/** Short messages in a corner of the page: text only (textContent), a few seconds each. */
export class Toasts {
  constructor(
    private readonly container: HTMLElement,
    private readonly seconds = 6,
  ) {}

  show(text: string, kind: 'info' | 'warning' = 'warning'): void {
    const toast = document.createElement('div');
    toast.className = `toast ${kind}`;
    toast.textContent = text;
    this.container.append(toast);
    // at most four messages at once: the oldest go first (a question waits for its answer)
    const shown = this.container.querySelectorAll('.toast:not(.ask)');
    for (let i = 0; i < shown.length - 4; i++) shown[i].remove();
    setTimeout(() => toast.remove(), this.seconds * 1000);
  }

  /** A question that stays until answered: `text`, a button `label` that runs `accept` once, and "No". */
  ask(text: string, label: string, accept: () => void): HTMLElement {
    const toast = document.createElement('div');
    toast.className = 'toast info ask';
    toast.setAttribute('role', 'alertdialog');
    toast.textContent = text;
    const yes = document.createElement('button');
    yes.type = 'button';
    yes.textContent = label;
    yes.addEventListener('click', () => {
      toast.remove();
      accept();
    }, { once: true });
    const no = document.createElement('button');
    no.type = 'button';
    no.textContent = 'No';
    no.addEventListener('click', () => toast.remove(), { once: true });
    toast.append(' ', yes, ' ', no);
    this.container.append(toast);
    return toast;
  }
}
