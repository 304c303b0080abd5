/**
 * Values in user-facing messages, and numbers read from text. Every layer reports bad values
 * (the simulation, the backgrounds, the widget, the demo's links), so this lives at the bottom:
 * pure, no DOM. Nothing here throws, whatever it is given: a BigInt, a Symbol, a circular object,
 * a Proxy whose traps throw, a getter that throws. Messages are shown as text, never as HTML.
 */

/** Longest text shown inside a message; longer text is cut with an ellipsis. */
const SHOWN_CHARS = 60;

/** `text`, cut to SHOWN_CHARS characters with an ellipsis. */
export function clip(text: string): string {
  return text.length > SHOWN_CHARS ? `${text.slice(0, SHOWN_CHARS - 3)}…` : text;
}

/**
 * A value as a message shows it: strings quoted (so "12" does not read as the number 12) and
 * clipped, a BigInt or Symbol named, plain objects and arrays as short JSON, other objects by
 * their class ("an HTMLDivElement"), anything that resists as "an object".
 */
export function describeValue(value: unknown): string {
  switch (typeof value) {
    case 'string':
      return JSON.stringify(clip(value));
    case 'bigint':
      return `${value.toString()}n (a BigInt)`;
    case 'symbol':
      return `${safeString(() => value.toString(), 'Symbol()')} (a Symbol)`;
    case 'function':
      return 'a function';
    case 'object':
      if (value === null) return 'null';
      return safeString(() => describeObject(value), 'an object');
    default:
      return String(value); // number, boolean, undefined
  }
}

function describeObject(value: object): string {
  const proto: unknown = Object.getPrototypeOf(value);
  if (proto !== Object.prototype && proto !== Array.prototype && proto !== null) {
    const name = (proto as { constructor?: { name?: unknown } }).constructor?.name;
    if (typeof name === 'string' && /^\w{1,40}$/.test(name)) return `${/^[AEIOU]/.test(name) ? 'an' : 'a'} ${name}`;
    return 'an object';
  }
  const text = JSON.stringify(value);
  return text === undefined ? 'an object' : clip(text);
}

function safeString(make: () => string, fallback: string): string {
  try {
    return make();
  } catch {
    return fallback;
  }
}

/** Why `value` is not a number, for a value whose type is not 'number': `"12" is a string, not a number`. */
export function notANumber(value: unknown): string {
  if (value === null || value === undefined) return `${String(value)} is not a number`;
  const type = typeof value;
  if (type === 'string' || type === 'boolean') return `${describeValue(value)} is a ${type}, not a number`;
  return `${describeValue(value)} is not a number`;
}

/** The text of an error (anything thrown), without a trailing full stop; never throws. */
export function errorText(error: unknown): string {
  const text = safeString(() => (error instanceof Error ? String(error.message) : String(error)), 'unknown error');
  return clipLong(text).replace(/[.\s]+$/, '') || 'unknown error';
}

/** Error messages may be long (a stack, a shader log): keep a few lines' worth. */
function clipLong(text: string): string {
  return text.length > 500 ? `${text.slice(0, 497)}…` : text;
}

/**
 * Longest text parseDecimal reads, characters after trimming: far beyond any number a person
 * types (17 significant digits, a sign, a point and an exponent), short enough that no text can
 * make reading it slow.
 */
export const MAX_DECIMAL_CHARS = 64;

/** Each digit run is matched one way only (the point is required inside the optional group), so matching is linear. */
const DECIMAL = /^[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?$/;

/**
 * A strict decimal number, as HTML reads a floating-point attribute (surrounding spaces allowed):
 * `12`, `-3.5`, `.5`, `1e2`. Hex, `Infinity`, units, empty text and text longer than
 * MAX_DECIMAL_CHARS give NaN.
 */
export function parseDecimal(text: string): number {
  if (typeof text !== 'string') return NaN;
  const trimmed = text.trim();
  if (trimmed.length > MAX_DECIMAL_CHARS) return NaN;
  return DECIMAL.test(trimmed) ? Number(trimmed) : NaN;
}
