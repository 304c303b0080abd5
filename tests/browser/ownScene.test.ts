// The README's "your own three.js app" example (src/examples/ownScene.ts, printed verbatim in the
// README; tests/readme checks that) runs: the user's world shows through the glass, the user's
// camera drives on at the car's speed, and the returned function stops and frees everything.
import { describe, expect, it, vi } from 'vitest';
import { Color, Mesh, MeshBasicMaterial, PerspectiveCamera, PlaneGeometry, Scene } from 'three';
import { rainOverMyWorld } from '../../src/examples/ownScene';

describe('README example: rain over your own three.js world', () => {
  it('runs as printed', async () => {
    const errors = vi.spyOn(console, 'error');
    const canvas = document.createElement('canvas');
    canvas.style.width = '160px';
    canvas.style.height = '96px';
    document.body.appendChild(canvas);

    // a world: red to the left of the road, blue to the right, far ahead
    const world = new Scene();
    const geometry = new PlaneGeometry(400, 400);
    const left = new Mesh(geometry, new MeshBasicMaterial({ color: new Color(1, 0, 0) }));
    left.position.set(-200, 0, -100);
    const right = new Mesh(geometry, new MeshBasicMaterial({ color: new Color(0, 0, 1) }));
    right.position.set(200, 0, -100);
    world.add(left, right);
    const camera = new PerspectiveCamera(60, 1, 0.1, 1000);

    const stop = rainOverMyWorld(canvas, world, camera);
    const t0 = performance.now();
    await new Promise((resolve) => setTimeout(resolve, 700));
    const elapsed = (performance.now() - t0) / 1000;
    stop();

    // the camera drove on at 80 km/h (frames start and end within the wait; allow a few of them)
    const driven = -camera.position.z;
    expect(driven).toBeGreaterThan(0);
    expect(driven).toBeLessThan((80 / 3.6) * (elapsed + 0.2));
    expect(driven).toBeGreaterThan((80 / 3.6) * (elapsed - 0.5));
    // the camera's aspect follows the canvas
    expect(camera.aspect).toBeCloseTo(160 / 96, 6);
    // the world stays the user's
    expect(geometry.attributes.position.count).toBe(4);
    expect(errors).not.toHaveBeenCalled();
    errors.mockRestore();
    canvas.remove();
  });
});
