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
    // at most four at once: the oldest go first
    while (this.container.childElementCount > 4) this.container.firstElementChild?.remove();
    setTimeout(() => toast.remove(), this.seconds * 1000);
  }
}
