// The helpers every layer shows a bad value with, and reads a typed number with.
import { describe, expect, it } from 'vitest';
import { MAX_DECIMAL_CHARS, describeValue, errorText, notANumber, parseDecimal } from '../../src/sim/describe';

describe('parseDecimal', () => {
  it('reads plain decimals as HTML does, and nothing else', () => {
    expect(parseDecimal(' 12 ')).toBe(12);
    expect(parseDecimal('-3.5')).toBe(-3.5);
    expect(parseDecimal('.5')).toBe(0.5);
    expect(parseDecimal('5.')).toBe(5);
    expect(parseDecimal('1e2')).toBe(100);
    for (const text of ['', ' ', '0x10', 'Infinity', '12px', '1e', '.', '+', '1..2', '1.2.3', '--1']) expect(parseDecimal(text), text).toBeNaN();
  });

  it('refuses text longer than MAX_DECIMAL_CHARS, and reads up to it', () => {
    expect(parseDecimal('1'.repeat(MAX_DECIMAL_CHARS))).toBe(Number('1'.repeat(MAX_DECIMAL_CHARS)));
    expect(parseDecimal('1'.repeat(MAX_DECIMAL_CHARS + 1))).toBeNaN();
  });

  it('takes linear time on digit runs that a backtracking pattern splits many ways', () => {
    // the old pattern tried every split of the run between \d+ and \d*: quadratic, minutes for a million
    expect(parseDecimal('1'.repeat(1_000_000) + 'x')).toBeNaN();
    expect(parseDecimal('1'.repeat(60) + 'x')).toBeNaN();
  });
});

describe('describeValue', () => {
  it('never throws, whatever it is given', () => {
    const circular: Record<string, unknown> = {};
    circular.self = circular;
    const throwingGetter = { get x(): number { throw new Error('no'); } };
    const trap = new Proxy({}, { ownKeys: () => { throw new Error('trap'); }, getPrototypeOf: () => { throw new Error('trap'); } });
    const revocable = Proxy.revocable({}, {});
    revocable.revoke();
    for (const value of [circular, throwingGetter, trap, revocable.proxy, Symbol('s'), BigInt(5), () => 1, null, undefined, NaN]) {
      expect(() => describeValue(value)).not.toThrow();
      expect(typeof describeValue(value)).toBe('string');
    }
    expect(describeValue(circular)).toBe('an object');
    expect(describeValue(BigInt(5))).toBe('5n (a BigInt)');
    expect(describeValue('x'.repeat(1000)).length).toBeLessThan(70);
    expect(describeValue(new Map())).toBe('a Map');
  });

  it('notANumber and errorText say what the value is', () => {
    expect(notANumber('12')).toBe('"12" is a string, not a number');
    expect(notANumber(null)).toBe('null is not a number');
    expect(errorText(new Error('Broken.'))).toBe('Broken');
    const hostile = { get message(): string { throw new Error('no'); } };
    expect(errorText(Object.setPrototypeOf(hostile, Error.prototype))).toBe('unknown error');
    expect(errorText('x'.repeat(10_000)).length).toBeLessThanOrEqual(500);
  });
});
