// A gap in a video's frame times cannot freeze the offline renderer (issue 27, item 1): the rain
// between two frames is simulated for at most maxGap seconds and said so, a long step yields to
// the event loop as it goes, and an abort sent during it (a Cancel click) stops it there. The
// clock renderOffline steps the simulation with, run here on the real simulation in Node.
import { describe, expect, it } from 'vitest';
import { DEFAULT_MAX_GAP, FrameClock, advanceSimulation, type SteppedSimulation } from '../../src/record/offline';
import { createSimulation } from '../../src/sim';

/** A light rain, so that stepping 10 s of it is quick. */
function rain() {
  return createSimulation({ seed: 3, rainRate: 2 }, { onWarning: () => {} });
}

/** A stand-in that counts what it is asked to step (the same clamps as the simulation's defaults). */
function counter(): SteppedSimulation & { calls: number; seconds: number } {
  return {
    params: { maxFrameDelta: 0.1, maxSubsteps: 24, timeStep: 1 / 240 },
    calls: 0,
    seconds: 0,
    update(dt: number): number {
      this.calls++;
      this.seconds += dt;
      return Math.round(dt * 240);
    },
  };
}

describe('the time between two frames', () => {
  it('a frame 100,000 s after the previous one simulates maxGap seconds, with one message', async () => {
    const sim = rain();
    const warnings: string[] = [];
    const clock = new FrameClock(sim, { maxGap: DEFAULT_MAX_GAP, warn: (m) => warnings.push(m) });
    expect(await clock.toFrame(0, 0)).toBe(0);
    const before = sim.time;
    const simulated = await clock.toFrame(1, 100_000);
    expect(simulated).toBeGreaterThan(DEFAULT_MAX_GAP - 0.05);
    expect(simulated).toBeLessThanOrEqual(DEFAULT_MAX_GAP + 1e-6);
    expect(sim.time - before).toBeCloseTo(simulated, 6);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toMatch(/frame 1 at 100000 s comes 100000 s after the previous one/);
    expect(warnings[0]).toMatch(/at most 10 s \(maxGap\)/);
    expect(clock.shortened).toBe(1);
  });

  it('an ordinary gap is stepped whole and says nothing', async () => {
    const sim = counter();
    const warnings: string[] = [];
    const clock = new FrameClock(sim, { maxGap: DEFAULT_MAX_GAP, warn: (m) => warnings.push(m) });
    await clock.toFrame(0, 1);
    await clock.toFrame(1, 1 + 1 / 30);
    await clock.toFrame(2, 3.5); // 2.47 s: a pause, under the bound
    expect(sim.seconds).toBeCloseTo(2.5, 9);
    clock.finish();
    expect(warnings).toEqual([]);
  });

  it('further long gaps are counted once at the end, not one message each', async () => {
    const sim = counter();
    const warnings: string[] = [];
    const clock = new FrameClock(sim, { maxGap: 2, warn: (m) => warnings.push(m) });
    for (let i = 0; i < 6; i++) await clock.toFrame(i, i * 1000);
    expect(sim.seconds).toBeCloseTo(5 * 2, 9);
    expect(warnings).toHaveLength(1);
    clock.finish();
    expect(warnings).toHaveLength(2);
    expect(warnings[1]).toMatch(/^5 gaps between frames were longer than 2 s/);
  });

  it('frame times that go back or are not numbers step nothing and throw nothing', async () => {
    const sim = counter();
    const clock = new FrameClock(sim, { maxGap: DEFAULT_MAX_GAP, warn: () => {} });
    await clock.toFrame(0, 5);
    expect(await clock.toFrame(1, 4)).toBe(0);
    expect(await clock.toFrame(2, Number.NaN)).toBe(0);
    expect(await clock.toFrame(3, Number.POSITIVE_INFINITY)).toBe(0);
    expect(await advanceSimulation(sim, -3)).toBe(0);
    expect(await advanceSimulation(sim, Number.NaN)).toBe(0);
    expect(sim.calls).toBe(0);
  });
});

describe('a long step', () => {
  it('yields to the event loop as it goes, and an abort sent meanwhile stops it there', async () => {
    const sim = counter();
    const controller = new AbortController();
    let yields = 0;
    let callsAtAbort = 0;
    // what a Cancel click does when the event loop gets to run it
    const yieldNow = async (): Promise<void> => {
      yields++;
      if (yields === 2) {
        callsAtAbort = sim.calls;
        controller.abort();
      }
    };
    const clock = new FrameClock(sim, { maxGap: DEFAULT_MAX_GAP, signal: controller.signal, warn: () => {}, yieldNow });
    await clock.toFrame(0, 0);
    const error = await clock.toFrame(1, 100_000).then(
      () => null,
      (e: unknown) => e as Error,
    );
    expect(error?.name).toBe('AbortError');
    expect(sim.calls).toBe(callsAtAbort); // not one slice after the abort
    expect(sim.seconds).toBeLessThan(DEFAULT_MAX_GAP / 2);
  });

  it('the warm-up yields and honours the abort too', async () => {
    const sim = counter();
    const controller = new AbortController();
    let renders = 0;
    const yieldNow = async (): Promise<void> => controller.abort();
    const clock = new FrameClock(sim, { maxGap: DEFAULT_MAX_GAP, signal: controller.signal, warn: () => {}, yieldNow });
    const error = await clock.warmup(600, () => renders++).then(
      () => null,
      (e: unknown) => e as Error,
    );
    expect(error?.name).toBe('AbortError');
    expect(renders).toBeGreaterThan(0);
    expect(sim.seconds).toBeLessThan(10);
  });

  it('a signal aborted before the step steps nothing', async () => {
    const sim = counter();
    await expect(advanceSimulation(sim, 5, AbortSignal.abort())).rejects.toMatchObject({ name: 'AbortError' });
    expect(sim.calls).toBe(0);
  });

  it('the default yield lets a task queued before it run first', async () => {
    const sim = rain();
    const order: string[] = [];
    // a task queued before the step (as a click is): it runs during the step, not after it
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      order.push('task');
      channel.port1.close();
    };
    channel.port2.postMessage(null);
    const step = advanceSimulation(sim, 2).then(() => order.push('step done'));
    await step;
    expect(order).toEqual(['task', 'step done']);
  });
});
