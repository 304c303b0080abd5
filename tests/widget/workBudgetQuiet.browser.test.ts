// The simulation's work-budget warnings are for developers (issue 27, item 12): a slow machine
// reaching the budget is told once in the console, and the widget shows nothing of it.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { Messages } from '../../src/widget/messages';
import { cleanup, openWindshield } from '../helpers/widgetHelpers';

afterEach(async () => {
  await cleanup();
  vi.restoreAllMocks();
});

const budgetLines = (spy: ReturnType<typeof vi.spyOn>): string[] =>
  spy.mock.calls.map((args: unknown[]) => String(args[0])).filter((text: string) => text.includes('work budget'));

describe('work-budget warnings', () => {
  it('a frame over the work budget: once in the console, never through onMessage', () => {
    const warn = vi.spyOn(console, 'warn');
    const { windshield, messages } = openWindshield({ paused: true }, { width: 64, height: 32 });
    const sim = windshield.simulation;
    // 14 400 resting drops: even 12 coarse steps of them pass the 150 000 drop updates of one frame
    const fill = (): void => {
      for (let i = 0; i < 14_400; i++) sim.addDrop({ u: -0.45 + 0.9 * ((i % 120) / 119), v: 0.05 + 0.4 * (Math.floor(i / 120) / 119), volume: 1e-10 });
    };
    fill();
    expect(sim.pool.count).toBeGreaterThan(14_000);
    sim.update(0.1);
    expect(sim.droppedSeconds).toBeGreaterThan(0); // the budget was reached
    windshield.reset();
    fill();
    sim.update(0.1);
    expect(messages.filter((m) => m.includes('work budget'))).toEqual([]);
    expect(budgetLines(warn)).toHaveLength(1);
    expect(() => windshield.player.renderNow()).not.toThrow();
  });

  it('a slow machine: the widget takes longer steps (up to 1/120 s) and keeps real time, saying nothing', () => {
    const warn = vi.spyOn(console, 'warn');
    const { windshield, messages } = openWindshield({ paused: true }, { width: 64, height: 32 });
    const sim = windshield.simulation;
    for (let i = 0; i < 12_000; i++) sim.addDrop({ u: -0.45 + 0.9 * ((i % 120) / 119), v: 0.05 + 0.4 * (Math.floor(i / 120) / 99), volume: 1e-10 });
    // 15 FPS: 16 steps of 1/240 s would be 192 000 drop updates; 8 of 1/120 s are 96 000
    for (let f = 0; f < 15; f++) sim.update(1 / 15);
    expect(sim.updateStep).toBeCloseTo(1 / 120, 12);
    expect(sim.droppedSeconds).toBe(0);
    expect(Math.abs(sim.time - 1)).toBeLessThan(1 / 120);
    expect(sim.params.timeStep).toBe(1 / 240); // the parameter is left as it was
    expect(messages).toEqual([]);
    expect(budgetLines(warn)).toEqual([]);
  });

  it('each kind (update, merge, rain) once in the console; other warnings still reach onMessage', () => {
    const warn = vi.spyOn(console, 'warn');
    const said: string[] = [];
    const messages = new Messages((text: string) => said.push(text));
    const texts = [
      'update: a frame reached the work budget of 150000 drop updates after 12 steps; the rest was dropped',
      'merge: 600000 neighbour tests in one step reached the work budget of 500000; the rest waits',
      'rain: 5000 impacts in one step exceed the work budget of 2048; they land as 2048 deposits',
    ];
    messages.beginRun();
    for (let i = 0; i < 3; i++) for (const text of texts) messages.warn(text.replace('12', String(12 + i)));
    messages.endRun();
    messages.warn('drop 7 had a non-finite state and was removed');
    expect(said).toEqual(['drop 7 had a non-finite state and was removed']);
    expect(budgetLines(warn)).toHaveLength(3);
  });
});
