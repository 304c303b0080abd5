/**
 * Seeded random stream (sfc32, Chris Doty-Humphrey's Small Fast Counting generator, 128-bit state,
 * seeded through splitmix32 so any integer seed gives a well-mixed state): fast, identical in Node
 * and every browser. No allocation per call: the state is an Int32Array; nextInt32() and nextInto()
 * run the generator themselves, and the others call nextInto(), through which no float and no
 * 32-bit integer passes (docs/hot-path.md H3: a 32-bit result is no small integer, so it is boxed
 * like a float when returned un-inlined).
 */

/** 2^−32: a uniform float from 32 random bits. */
const INV_2_32 = 2.3283064365386963e-10;
/** 2^−33: half a step of them. */
const HALF_INV_2_32 = 1.1641532182693481e-10;

export class Random {
  /** sfc32 state a, b, c, d. */
  private readonly state = new Int32Array(4);
  /** next()'s and nextOpen()'s draw. */
  private readonly scratch = new Float64Array(1);

  constructor(seed: number) {
    this.reseed(seed);
  }

  reseed(seed: number): void {
    let s = seed >>> 0;
    const next = (): number => {
      s = (s + 0x9e3779b9) >>> 0;
      let z = s;
      z = Math.imul(z ^ (z >>> 16), 0x85ebca6b);
      z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35);
      return (z ^ (z >>> 16)) >>> 0;
    };
    for (let i = 0; i < 4; i++) this.state[i] = next();
    for (let i = 0; i < 12; i++) this.nextInt32(); // discard the warm-up outputs
  }

  /** The next 32 random bits as a signed integer. */
  nextInt32(): number {
    const st = this.state;
    const a = st[0];
    const b = st[1];
    const c = st[2];
    const d = st[3];
    const t = (((a + b) | 0) + d) | 0;
    st[0] = b ^ (b >>> 9);
    st[1] = (c + (c << 3)) | 0;
    st[2] = (((c << 21) | (c >>> 11)) + t) | 0;
    st[3] = (d + 1) | 0;
    return t;
  }

  /** The next 32 random bits as an unsigned integer. */
  nextUint32(): number {
    return this.nextInt32() >>> 0;
  }

  /** Uniform in [0, 1): nextUint32() · 2^−32. */
  next(): number {
    const out = this.scratch;
    this.nextInto(out, 0);
    return out[0];
  }

  /** Uniform in (0, 1), safe for logarithms: (nextUint32() + ½) · 2^−32. */
  nextOpen(): number {
    const out = this.scratch;
    this.nextInto(out, 0);
    return out[0] + HALF_INV_2_32;
  }

  /**
   * next() written into out[index], for a caller the optimiser may not inline a float-returning
   * call into (a large once-a-step stage): the generator runs here and no float crosses the call.
   */
  nextInto(out: Float64Array, index: number): void {
    const st = this.state;
    const a = st[0];
    const b = st[1];
    const c = st[2];
    const d = st[3];
    const t = (((a + b) | 0) + d) | 0;
    st[0] = b ^ (b >>> 9);
    st[1] = (c + (c << 3)) | 0;
    st[2] = (((c << 21) | (c >>> 11)) + t) | 0;
    st[3] = (d + 1) | 0;
    out[index] = (t >>> 0) * INV_2_32;
  }

  /**
   * nextOpen() written into out[index] (as nextInto()): u · 2^−32 + 2^−33 is (u + ½) · 2^−32
   * exactly, both terms and their sum being representable.
   */
  nextOpenInto(out: Float64Array, index: number): void {
    this.nextInto(out, index);
    out[index] += HALF_INV_2_32;
  }
}
