import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DIGEST_RUNS, DIGEST_STEPS, runDigests } from './stateDigest';

const fixture = JSON.parse(readFileSync(new URL('../fixtures/real-glass-state.json', import.meta.url), 'utf8')) as { steps: number; digests: Record<string, string> };

describe('REAL_GLASS state digest', () => {
  it('three regimes with every mechanism on reproduce the fixture\'s state bit for bit (the stages split without changing it)', () => {
    expect(fixture.steps).toBe(DIGEST_STEPS);
    expect(Object.keys(fixture.digests)).toEqual(Object.keys(DIGEST_RUNS));
    expect(runDigests()).toEqual(fixture.digests);
  });

  it('the digest sees a change: one step more changes every regime', () => {
    const more = runDigests(DIGEST_STEPS + 1);
    for (const name of Object.keys(DIGEST_RUNS)) expect(more[name]).not.toBe(fixture.digests[name]);
  });
});
