// Merged drops that stay pinned keep the oval of the two footprints they joined (issue 24, item 2;
// src/sim/stages/merge.ts peanutHarmonic): the outline's second harmonic a₂ = (A − 1)/(A + 1) for
// an ellipse as long as the two footprints end to end, of the merged footprint's area; kept while
// pinned, gone once the drop runs.
import { describe, expect, it } from 'vitest';
import { createSimulation } from '../../src/sim';
import { PEANUT_MAX, peanutHarmonic } from '../../src/sim/stages/merge';

const untreated = { advancingAngle: 40, recedingAngle: 8, dropShape: 'cap', tilt: 45, rainRate: 0, carSpeed: 0, wiperMode: 'off', seed: 2 } as const;
const UL = 1e-9;

describe('peanut merges', () => {
  it('the harmonic of an ellipse of the merged area as long as both footprints', () => {
    // span 4 mm over a 1.5 mm footprint: A = (2 / 1.5)² = 16/9, a₂ = 7/25
    expect(peanutHarmonic(4e-3, 1.5e-3)).toBeCloseTo(7 / 25, 12);
    expect(peanutHarmonic(2e-3, 1.5e-3)).toBe(0); // shorter than round: round
    expect(peanutHarmonic(40e-3, 1e-3)).toBe(PEANUT_MAX);
    expect(peanutHarmonic(4e-3, 0)).toBe(0);
  });

  it('two pinned drops that touch merge into a pinned oval along the line between them, and it stays', () => {
    const sim = createSimulation(untreated);
    sim.addDrop({ u: 0, v: 0.25, volume: 2 * UL });
    sim.addDrop({ u: 0.0025, v: 0.2505, volume: 2 * UL });
    const r1 = sim.pool.radius[0];
    const r2 = sim.pool.radius[1];
    const span = Math.hypot(0.0025, 0.0005) + r1 + r2;
    sim.step();
    expect(sim.pool.count).toBe(1);
    expect(sim.pool.pinned[0]).toBe(1);
    const expected = peanutHarmonic(span, sim.pool.radius[0]);
    console.log(`two 2 µL drops 2.5 mm apart: a₂ ${sim.pool.peanut[0].toFixed(4)} (expected ${expected.toFixed(4)}), axis ${((sim.pool.peanutAxis[0] * 180) / Math.PI).toFixed(1)}°`);
    expect(expected).toBeGreaterThan(0.05);
    expect(sim.pool.peanut[0]).toBeCloseTo(expected, 12);
    expect(sim.pool.peanutAxis[0]).toBeCloseTo(Math.atan2(0.0005, 0.0025), 6);
    for (let k = 0; k < 480; k++) sim.step();
    expect(sim.pool.peanut[0]).toBeCloseTo(expected, 12);
  });

  it('a drop that runs is round again', () => {
    const sim = createSimulation(untreated);
    sim.addDrop({ u: 0, v: 0.25, volume: 2 * UL });
    sim.addDrop({ u: 0.0025, v: 0.25, volume: 2 * UL });
    sim.step();
    expect(sim.pool.peanut[0]).toBeGreaterThan(0);
    // a gale across the glass tears it loose
    sim.set('carSpeed', 150);
    for (let k = 0; k < 240 && sim.pool.pinned[0] === 1; k++) sim.step();
    expect(sim.pool.pinned[0]).toBe(0);
    sim.step();
    expect(sim.pool.peanut[0]).toBe(0);
  });
});
