/**
 * A pool that fills up long after the step was optimised. The rain's deposit() and the pearls'
 * shedPearls() each had a branch for a full pool that ran for the first time then; V8 threw the
 * optimised code away there, and deposit(), called once a step, stayed in the baseline tier for
 * about 1,500 steps, boxing every float of every impact: 301–1,385 B per step on this glass (1.3 kB
 * parked in drizzle at 12k drops, where the pool filled near step 7,300). Both count a full pool
 * without a branch of their own now. In a process of its own (fullPoolStep.ts): in a Vitest worker
 * the code before the change did not show it (0.3 B per step).
 */
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const child = fileURLToPath(new URL('./fullPoolStep.ts', import.meta.url));

describe('a pool that fills up late', () => {
  // three processes, each under 256 B: the code before read 301–1,385 B per step in 5 of 6 (18 B
  // in one), so it passes about one run in 200; the code now reads 0–1 B, and 129 B in one
  // process of a CI run under load (a state not traced down)
  it('overflows without allocating (highway, every mechanism on)', { timeout: 180_000 }, () => {
    for (let run = 0; run < 3; run++) {
      const out = execFileSync(process.execPath, ['--max-semi-space-size=64', '--min-semi-space-size=64', '--import', 'tsx', child], { encoding: 'utf8', timeout: 90_000 });
      const { overflowedBefore, overflowed, pearls, bytesPerStep } = JSON.parse(out.trim().split('\n').pop() ?? '{}') as Record<string, number>;
      expect(overflowedBefore).toBe(0); // it filled only when the specks were added
      expect(overflowed).toBeGreaterThan(50); // impacts found it full
      expect(pearls).toBeGreaterThan(0); // pearls were shed, into the room merges made
      expect(bytesPerStep).toBeLessThan(256);
    }
  });
});
