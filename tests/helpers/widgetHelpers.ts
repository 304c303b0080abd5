// Shared fixtures of the widget tests: a small <windshield-rain> or createWindshield() in the
// document, and what they leave behind, taken away after each test (`afterEach(cleanup)`).
import { expect } from 'vitest';
import { createWindshield, type WindshieldController, type WindshieldOptions } from '../../src/widget/controller';
import { defineWindshieldElement, type WindshieldRainElement } from '../../src/widget/element';

const cleanups: Array<() => void> = [];

/** Runs `undo` in the next cleanup(), before what was registered earlier. */
export function onCleanup(undo: () => void): void {
  cleanups.push(undo);
}

/** Undoes what the test mounted, the last first, and lets the elements' disconnection settle (a microtask). */
export async function cleanup(): Promise<void> {
  for (const undo of cleanups.splice(0).reverse()) undo();
  await Promise.resolve();
}

export interface MountOptions {
  /** CSS pixels; small, as SwiftShader is slow. */
  width?: number;
  height?: number;
  parent?: HTMLElement;
  /** Collects the element's `windshield-message` texts, from before it is connected. */
  messages?: string[];
}

/**
 * A `<windshield-rain>` of `width` × `height` CSS pixels with `attributes`, appended to `parent`
 * (the body) and removed in cleanup(). `settle="0"` unless the attributes say otherwise: 20
 * simulated seconds each are seconds of software WebGL.
 */
export function mountWindshield(attributes: Record<string, string> = {}, { width = 160, height = 90, parent = document.body, messages }: MountOptions = {}): WindshieldRainElement {
  defineWindshieldElement();
  const element = document.createElement('windshield-rain');
  element.style.width = `${width}px`;
  element.style.height = `${height}px`;
  for (const [name, value] of Object.entries({ settle: '0', ...attributes })) element.setAttribute(name, value);
  if (messages) element.addEventListener('windshield-message', (event) => messages.push((event as CustomEvent<{ message: string }>).detail.message));
  parent.append(element);
  onCleanup(() => element.remove());
  return element;
}

/**
 * createWindshield() in a `width` × `height` box in the body, its messages collected and
 * `settle: 0` unless `options` say otherwise; disposed and its box removed in cleanup().
 */
export function openWindshield(
  options: WindshieldOptions = {},
  { width, height }: { width: number; height: number },
): { windshield: WindshieldController; messages: string[]; box: HTMLDivElement } {
  const box = document.createElement('div');
  box.style.width = `${width}px`;
  box.style.height = `${height}px`;
  document.body.append(box);
  const messages: string[] = [];
  const windshield = createWindshield(box, { onMessage: (m) => messages.push(m), settle: 0, ...options });
  onCleanup(() => {
    windshield.dispose();
    box.remove();
  });
  return { windshield, messages, box };
}

/** Waits (up to a minute) until `target` has drawn more than `count` frames. */
export async function framesAbove(target: { stats(): { frames: number } }, count: number): Promise<void> {
  await expect.poll(() => target.stats().frames, { timeout: 60_000, interval: 50 }).toBeGreaterThan(count);
}

/** Waits until every one of `targets` has drawn more frames than its entry in `counts` (up to `timeout` ms). */
export async function allFramesAbove(targets: { stats(): { frames: number } }[], counts: number[], timeout = 60_000): Promise<void> {
  await expect.poll(() => targets.filter((t, i) => t.stats().frames > counts[i]).length, { timeout, interval: 50 }).toBe(targets.length);
}

export const sleep = (ms: number): Promise<void> => new Promise((done) => setTimeout(done, ms));
