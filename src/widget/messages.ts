/**
 * Where a windshield's messages go: the onMessage handler (or the console), with the rules that
 * keep them useful. A handler that throws or is not a function never takes the caller down; the
 * rejections of a panel's intermediate keystrokes can be held back (quietly()); and while time
 * runs, a simulation warning that recurs every step is said once per REPEAT_MS, not 24 times a
 * frame. A user's callback (onFrame, onChange, …) that throws is logged once.
 */
import { describeValue } from '../sim/describe';

/** A warning that recurs while time runs is repeated at most this often, ms. */
const REPEAT_MS = 10_000;
/** Distinct recurring warnings remembered; beyond it the memory starts over. */
const REMEMBERED = 64;

export class Messages {
  private readonly handler: ((message: string) => void) | null;
  private handlerFailed = false;
  private callbackFailed = false;
  private quiet = false;
  private running = 0;
  private readonly repeated = new Map<string, number>();
  /** The kinds of work-budget warning logged so far. */
  private readonly budgetSaid = new Set<string>();

  /** `handler`: the onMessage option as given (anything that is not a function is reported, and the console used). */
  constructor(handler: unknown) {
    this.handler = typeof handler === 'function' ? (handler as (message: string) => void) : null;
    if (handler !== undefined && handler !== null && this.handler === null) {
      this.say(`onMessage: ${describeValue(handler)} is not a function; messages go to the console.`);
    }
  }

  /** Says `text`, whatever else is going on (what the player itself has to say). */
  say(text: string): void {
    if (this.handler === null) {
      console.warn(`[windshield] ${text}`);
      return;
    }
    try {
      this.handler(text);
    } catch (error) {
      if (!this.handlerFailed) {
        this.handlerFailed = true;
        console.error('[windshield] the onMessage handler threw (logged once); its message was:', text, error);
      }
    }
  }

  /** A rejection of something set: held back inside quietly(). */
  reject(text: string): void {
    if (!this.quiet) this.say(text);
  }

  /**
   * A simulation warning: held back inside quietly(), said once per REPEAT_MS while time runs. A
   * work-budget warning (a slow machine: the simulation drops time, lumps rain, defers merging) is
   * for the page's developer, not its visitors: it goes to the console, once per kind, never to
   * onMessage.
   */
  warn(text: string): void {
    if (isWorkBudget(text)) {
      this.budgetNote(text);
      return;
    }
    if (this.quiet) return;
    if (this.running > 0) {
      const key = text.replace(/-?\d+(?:\.\d+)?(?:e[-+]?\d+)?/gi, '#'); // the same text, numbers aside
      const now = performance.now();
      const last = this.repeated.get(key);
      if (last !== undefined && now - last < REPEAT_MS) return;
      if (this.repeated.size >= REMEMBERED) this.repeated.clear();
      this.repeated.set(key, now);
    }
    this.say(text);
  }

  /** Logs a work-budget warning once per kind (what precedes its first colon: update, merge, rain). */
  private budgetNote(text: string): void {
    const kind = text.slice(0, Math.max(0, text.indexOf(':')));
    if (this.budgetSaid.has(kind)) return;
    this.budgetSaid.add(kind);
    console.warn(`[windshield] ${text} (for developers: the widget shows nothing and degrades quietly)`);
  }

  /** The user's callback `name` threw `error`: logged the first time any callback throws; the caller goes on. */
  callbackThrew(name: string, error: unknown): void {
    if (this.callbackFailed) return;
    this.callbackFailed = true;
    console.error(`[windshield] the ${name} callback threw (logged once)`, error);
  }

  /** Runs `fn` with rejections and warnings held back. */
  quietly<T>(fn: () => T): T {
    const was = this.quiet;
    this.quiet = true;
    try {
      return fn();
    } finally {
      this.quiet = was;
    }
  }

  /** Time starts running (the loop, step(), advance()): recurring warnings are thinned out until endRun(). */
  beginRun(): void {
    this.running++;
  }

  endRun(): void {
    this.running--;
  }
}

/**
 * True for the simulation's work-budget warnings (src/sim: update()'s frame budget, the merge
 * stage's neighbour tests, the rain's impacts per step): each says "work budget".
 */
export function isWorkBudget(text: string): boolean {
  return text.includes('work budget');
}
