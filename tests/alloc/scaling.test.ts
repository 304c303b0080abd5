/**
 * The allocation rule (docs/hot-path.md H6): nothing per drop, per impact or per merge. Tested as
 * scaling: the bytes a step allocates on a glass ten times as large (ten times the drops, the
 * impacts and the merges) stay within 256 B of those on the smaller one, with every mechanism on,
 * in three regimes. A constant few hundred bytes a step is no defect.
 * Each count runs in a Node process of its own (tests/bench/isolate.ts says why).
 */
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { SCALING_REGIMES } from './scaleStep';

const child = fileURLToPath(new URL('./scaleStep.ts', import.meta.url));

function bytesPerStep(regime: string, area: number): { drops: number; bytesPerStep: number } {
  const out = execFileSync(process.execPath, ['--max-semi-space-size=64', '--min-semi-space-size=64', '--import', 'tsx', child], {
    encoding: 'utf8',
    timeout: 120_000,
    env: { ...process.env, SCALE_REGIME: regime, SCALE_AREA: String(area) },
  });
  return JSON.parse(out.trim().split('\n').pop() ?? '{}') as { drops: number; bytesPerStep: number };
}

describe('bytes per step do not grow with the drops', () => {
  it.each(Object.keys(SCALING_REGIMES))('%s: ten times the glass within 256 B a step', { timeout: 240_000 }, (regime) => {
    const few = bytesPerStep(regime, 0.1);
    const many = bytesPerStep(regime, 1);
    console.log(`${regime}: ${few.drops} drops ${few.bytesPerStep.toFixed(1)} B/step, ${many.drops} drops ${many.bytesPerStep.toFixed(1)} B/step`);
    expect(many.drops).toBeGreaterThan(5 * few.drops);
    expect(many.bytesPerStep - few.bytesPerStep).toBeLessThan(256);
  });
});
