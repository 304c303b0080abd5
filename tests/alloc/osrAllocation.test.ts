/**
 * The step allocates next to nothing even when V8 runs its loops through on-stack-replacement code.
 * In Node 20 (V8 11.3) a loop can stay in that state for good once its function's optimised code
 * has been thrown away: every call then enters the loop's code at its back-edge, and that code
 * takes the locals set before the loop as untyped values, so a running sum, or a float merged with
 * one of those locals, was boxed at every drop (simulation.ts's header). A city glass of 12k drops
 * with every mechanism on fell into that state in 3 of 8 benchmark processes (a collection ran
 * during every allocation run) and in 2 of 8 scratch runs under load (257 kB per step).
 * `--always-osr` puts every loop in that state in most processes: the step of the code before the
 * fix read 80–183 kB per step at 4.8k drops in 10 of 15 processes (1.8–3.9 kB in the others), the
 * fixed one 1.4–4.4 kB (what is left runs before the loops, in the baseline tier). Three
 * processes, each under 16 kB, 3.4 B a drop: the code before fails about 26 runs in 27.
 */
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const child = fileURLToPath(new URL('./osrStep.ts', import.meta.url));

function stepChild(flags: string[], env: Record<string, string> = {}): { drops: number; bytesPerStep: number } {
  const out = execFileSync(process.execPath, [...flags, '--max-semi-space-size=64', '--min-semi-space-size=64', '--import', 'tsx', child], { encoding: 'utf8', timeout: 60_000, env: { ...process.env, ...env } });
  return JSON.parse(out.trim().split('\n').pop() ?? '{}') as { drops: number; bytesPerStep: number };
}

describe('loops run through on-stack replacement', () => {
  it('box no float per drop', { timeout: 120_000 }, () => {
    for (let run = 0; run < 3; run++) {
      const { drops, bytesPerStep } = stepChild(['--always-osr']);
      expect(drops).toBeGreaterThan(4000);
      expect(bytesPerStep).toBeLessThan(16_384);
    }
  });

  // merge()'s own code thrown away, as a deoptimisation racing an OSR compile left it in 2 of 6
  // bench:mechanisms processes (highway, untreated glass, paper's model): every call runs what
  // precedes the loop's entry unoptimised, which read 144 B a step while it set the search's floats
  it('leave nothing to box before the merge loop\'s entry', { timeout: 120_000 }, () => {
    for (let run = 0; run < 2; run++) {
      const { drops, bytesPerStep } = stepChild(['--allow-natives-syntax'], { OSR_SCENE: 'highway', OSR_DEOPT: 'merge' });
      expect(drops).toBeGreaterThan(500);
      expect(bytesPerStep).toBeLessThan(16);
    }
  });
});
