import type { PerspectiveCamera, Scene } from 'three';
import { WebGLRenderer } from 'three';
import { SceneSource, WindshieldRenderer, createSimulation, followCanvasSize } from '../entries';

/** Rain on the windshield in front of your own three.js world, seen from your driver's camera. */
export function rainOverMyWorld(canvas: HTMLCanvasElement, world: Scene, driverCamera: PerspectiveCamera): () => void {
  const renderer = new WebGLRenderer({ canvas, antialias: false });
  const sim = createSimulation({ carSpeed: 80, rainRate: 10, wiperMode: 'low', seed: 7 });
  const windshield = new WindshieldRenderer(renderer, sim);
  const background = new SceneSource(world, driverCamera, {
    onUpdate: (dt, speed) => driverCamera.translateZ(-speed * dt), // drive on at the car's speed
  });
  windshield.setBackground(background);
  const stopResizing = followCanvasSize(canvas, renderer, windshield); // drawing buffer follows the element

  let last = performance.now();
  renderer.setAnimationLoop((now) => {
    const dt = Math.max(0, (now - last) / 1000);
    last = now;
    sim.update(dt); // fixed 1/240 s steps inside: the same rain at any frame rate
    background.update(renderer, dt, sim.params.carSpeed / 3.6); // the source is yours: you advance it
    windshield.render(dt); // your world, refracted through every drop, then the wiper
  });

  sim.set('rainRate', 25); // change anything while it runs; bad values are refused with a message
  return () => {
    renderer.setAnimationLoop(null);
    stopResizing();
    windshield.dispose();
    background.dispose(); // the world and the camera stay yours
    renderer.dispose();
  };
}
