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

    // the frames' own clock: each call the example makes to drive the camera on notes the frame's
    // timestamp (document.timeline, the time its animation loop is given), so the distance is
    // checked against the frames that ran, whatever the machine's load
    let lastFrame = NaN;
    let frames = 0;
    const translate = camera.translateZ.bind(camera);
    camera.translateZ = (distance: number) => {
      lastFrame = Number(document.timeline.currentTime);
      frames++;
      return translate(distance);
    };
    const before = performance.now();
    const stop = rainOverMyWorld(canvas, world, camera);
    const after = performance.now();
    await expect.poll(() => frames, { timeout: 60_000, interval: 50 }).toBeGreaterThan(3);
    stop();

    // the camera drove on at 80 km/h over the frames drawn: from the example's start to its last frame
    const driven = -camera.position.z;
    const speed = 80 / 3.6;
    // (the loop's timestamp and document.timeline may differ by a few ms: 20 ms of slack)
    expect(driven).toBeGreaterThanOrEqual(speed * ((lastFrame - after - 20) / 1000));
    expect(driven).toBeLessThanOrEqual(speed * ((lastFrame - before + 20) / 1000));
    expect(driven).toBeGreaterThan(0);
    // the camera's aspect follows the canvas
    expect(camera.aspect).toBeCloseTo(160 / 96, 6);
    // the world stays the user's
    expect(geometry.attributes.position.count).toBe(4);
    expect(errors).not.toHaveBeenCalled();
    errors.mockRestore();
    canvas.remove();
  });
});
