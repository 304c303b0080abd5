/**
 * Safe descriptions of values for user-facing messages: never throws (a BigInt, a symbol or a
 * circular object included), quotes strings so "12" does not read as the number 12, and keeps
 * long text short. Messages are always shown as text, never as HTML.
 */

/** A short, safe rendering of any value: `"text"`, `12`, `NaN`, `null`, `an object`, `an array`. */
export function show(value: unknown): string {
  switch (typeof value) {
    case 'string':
      return JSON.stringify(value.length > 60 ? `${value.slice(0, 57)}…` : value);
    case 'number':
    case 'boolean':
    case 'bigint':
      return String(value);
    case 'undefined':
      return 'undefined';
    case 'symbol':
      return 'a symbol';
    case 'function':
      return 'a function';
    default:
      if (value === null) return 'null';
      return Array.isArray(value) ? 'an array' : 'an object';
  }
}

/** Why `value` is not a number, for a value whose type is not 'number': `"12" is a string, not a number`. */
export function notANumber(value: unknown): string {
  if (value === null || value === undefined) return `${String(value)} is not a number`;
  const type = typeof value;
  if (type === 'string' || type === 'boolean' || type === 'bigint') return `${show(value)} is a ${type === 'bigint' ? 'BigInt' : type}, not a number`;
  return `${show(value)} is not a number`;
}

/** The text of an error, without a trailing full stop. */
export function errorText(error: unknown): string {
  let text: string;
  try {
    text = error instanceof Error ? error.message : String(error);
  } catch {
    text = 'unknown error';
  }
  return text.replace(/[.\s]+$/, '') || 'unknown error';
}

/**
 * A strict decimal number, as HTML reads a floating-point attribute (surrounding spaces allowed):
 * `12`, `-3.5`, `.5`, `1e2`. Hex, `Infinity`, units and empty text give NaN.
 */
export function parseDecimal(text: string): number {
  const trimmed = text.trim();
  return /^[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?$/.test(trimmed) ? Number(trimmed) : NaN;
}
