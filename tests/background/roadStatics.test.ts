// The road scene's static parts (ground noise, hills, beam, baked roadside rows: ~6.5 MB of typed
// arrays) are built once per seed and shared by every road scene on the page (issue 27, item 13);
// the last scene disposed frees them.
import { describe, expect, it } from 'vitest';
import type { Mesh } from 'three';
import { RoadSceneSource } from '../../src/background/roadScene';
import { heldRoadStatics } from '../../src/background/road/statics';

/** The scene's mesh geometries and its ground noise texture. */
function parts(road: RoadSceneSource): { geometries: Set<unknown>; noise: unknown } {
  const scene = (road as unknown as { scene: { traverse(visit: (object: Mesh) => void): void } }).scene;
  const geometries = new Set<unknown>();
  let noise: unknown = null;
  scene.traverse((object) => {
    if (!(object as Mesh).isMesh) return;
    geometries.add(object.geometry);
    const uniforms = (object.material as { uniforms?: Record<string, { value: unknown }> }).uniforms;
    if (uniforms?.uNoise) noise = uniforms.uNoise.value;
  });
  return { geometries, noise };
}

describe('road statics', () => {
  it('two scenes of one seed draw the same geometry and noise; another seed its own', () => {
    const a = new RoadSceneSource({ seed: 11 });
    const b = new RoadSceneSource({ seed: 11, lighting: 'night' });
    const c = new RoadSceneSource({ seed: 12 });
    expect(heldRoadStatics()).toBe(2);
    const [pa, pb, pc] = [parts(a), parts(b), parts(c)];
    const shared = [...pa.geometries].filter((g) => pb.geometries.has(g));
    expect(shared.length).toBeGreaterThan(50); // hills, beam and every chunk of six rows
    expect(pb.noise).toBe(pa.noise);
    expect(pc.noise).not.toBe(pa.noise);
    expect([...pa.geometries].filter((g) => pc.geometries.has(g))).toEqual([]);
    for (const road of [a, b, c]) road.dispose();
    expect(heldRoadStatics()).toBe(0);
  });

  it('a second scene of a seed allocates under 1 MB of typed arrays (the first, about 6.5 MB)', () => {
    const first = new RoadSceneSource({ seed: 13 });
    const before = process.memoryUsage().arrayBuffers;
    const second = new RoadSceneSource({ seed: 13 });
    const grown = process.memoryUsage().arrayBuffers - before;
    expect(grown).toBeLessThan(1e6);
    first.dispose();
    second.dispose();
  });

  it('the statics are disposed with the last scene, once, not before', () => {
    const a = new RoadSceneSource({ seed: 14 });
    const b = new RoadSceneSource({ seed: 14 });
    const { geometries, noise } = parts(a);
    const sharedGeometry = [...geometries].find((g) => parts(b).geometries.has(g)) as { addEventListener(type: 'dispose', listener: () => void): void };
    let disposals = 0;
    sharedGeometry.addEventListener('dispose', () => disposals++);
    let noiseDisposals = 0;
    (noise as { addEventListener(type: 'dispose', listener: () => void): void }).addEventListener('dispose', () => noiseDisposals++);
    a.dispose();
    a.dispose(); // a second dispose gives nothing back twice
    expect([disposals, noiseDisposals, heldRoadStatics()]).toEqual([0, 0, 1]);
    b.dispose();
    expect([disposals, noiseDisposals, heldRoadStatics()]).toEqual([1, 1, 0]);
    // a scene made afterwards builds them anew
    const c = new RoadSceneSource({ seed: 14 });
    expect(parts(c).geometries.has(sharedGeometry)).toBe(false);
    c.dispose();
  });
});
