/**
 * V8-tier check (npm run test:alloc): the step boxes no float per drop even when V8 runs its loops
 * through on-stack-replacement code, which takes the locals set before a loop as untyped values
 * (docs/hot-path.md H4). `--always-osr` puts every loop in that state; under 16 kB a step at
 * 4.8k drops is under 3.4 B a drop, where one boxed float a drop would be 16.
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
});
