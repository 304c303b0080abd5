// Once the rain stops the micro-droplets evaporate (issue 24, item 6): the trail map's density
// falls as exp(−evaporationRate · t), the rate the simulation gives (stages/evaporate.ts), and
// not at all while it rains.
import { describe, expect, it } from 'vitest';
import { DataUtils } from 'three';
import { FullScreenTriangle } from '../../src/render/fullScreenTriangle';
import { DropBuffer } from '../../src/render/dropBuffer';
import { GlassUniforms } from '../../src/render/glassUniforms';
import { TrailMap } from '../../src/render/trailMap';
import { createSimulation, REAL_GLASS } from '../../src/sim';
import { createTestRenderer, createTestSim, destroyTestRenderer } from '../helpers/renderHelpers';

describe('the mist once the rain stops', () => {
  it('evaporates at the simulation’s rate, and the rain keeps it', () => {
    const dry = createSimulation({ ...REAL_GLASS, rainRate: 0, carSpeed: 0 });
    const rate = dry.mist.evaporationRate;
    expect(createSimulation({ ...REAL_GLASS, rainRate: 8 }).mist.evaporationRate).toBe(0);
    expect(createSimulation({ rainRate: 0 }).mist.evaporationRate).toBe(0); // the paper's saturated air
    // faster in the air over a moving car
    expect(createSimulation({ ...REAL_GLASS, rainRate: 0, carSpeed: 60 }).mist.evaporationRate).toBeGreaterThan(2 * rate);
    console.log(`micro-droplets evaporate at ${rate.toFixed(4)} /s parked (e-folding ${(1 / rate).toFixed(1)} s) at 75 % humidity`);

    const renderer = createTestRenderer(64, 64);
    const sim = createTestSim(8);
    const glass = new GlassUniforms();
    glass.update(sim.glass);
    const quad = new FullScreenTriangle();
    const drops = new DropBuffer(8);
    const trail = new TrailMap(quad, drops, glass, { resolution: 32 });
    drops.update(sim.pool);
    const density = (): number => {
      const pixels = new Uint16Array(trail.width * trail.height * 4); // the half-float state
      renderer.readRenderTargetPixels(trail.target, 0, 0, trail.width, trail.height, pixels);
      let sum = 0;
      for (let k = 0; k < pixels.length; k += 4) sum += DataUtils.fromHalfFloat(pixels[k]);
      return sum / (pixels.length / 4);
    };
    try {
      trail.update(renderer, 0, 0, 1, null, glass);
      expect(density()).toBeCloseTo(1, 3);
      // dry: t seconds at 1/30 s a frame
      trail.evaporationRate = rate;
      const t = 1 / rate;
      for (let elapsed = 0; elapsed < t - 1e-9; elapsed += 1 / 30) trail.update(renderer, 1 / 30, 0, 1, null, glass);
      const after = density();
      console.log(`density after ${t.toFixed(1)} s: ${after.toFixed(4)} (e⁻¹ = ${Math.exp(-1).toFixed(4)})`);
      expect(after).toBeGreaterThan(Math.exp(-1) - 0.01);
      expect(after).toBeLessThan(Math.exp(-1) + 0.01);
      // raining again: evaporation off, the refill brings it back
      trail.evaporationRate = 0;
      for (let k = 0; k < 60; k++) trail.update(renderer, 1 / 30, 0.5, 1, null, glass);
      expect(density()).toBeGreaterThan(after + 0.3);
    } finally {
      trail.dispose();
      drops.dispose();
      quad.dispose();
      destroyTestRenderer(renderer);
    }
  });
});
