// Water that is water on every glass (issue 24, item 2): a flat cap on untreated glass is a thin
// lens with no hard outline, a hemisphere on a coating has the dark ring of total internal
// reflection. Measured as the outline's contrast: the mean luminance difference between the ring
// at 0.8–1.0 of the contact radius and the glass just outside it, over a flat daylight grey.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import type { WebGLRenderer } from 'three';
import { WindshieldRenderer } from '../../src/render';
import { DropPool } from '../../src/sim/state/pool';
import type { GlassShape } from '../../src/sim/formulas/glass';
import { screenPixel, flatPicture } from '../helpers/picture';
import { createTestRenderer, destroyTestRenderer, readCanvas, TestWiper, TextureBackground } from '../helpers/renderHelpers';

const W = 200;
const H = 200;


describe('outline contrast', () => {
  let renderer: WebGLRenderer;
  let view: WindshieldRenderer;
  let background: TextureBackground;
  const glass: GlassShape = { tilt: Math.PI / 4, width: 1, height: 0.5, curvatureRadius: 0 };
  const pool = new DropPool(4);

  beforeEach(() => {
    renderer = createTestRenderer(W, H);
    view = new WindshieldRenderer(renderer, { pool, glass, wiper: Object.assign(new TestWiper(), { outerRadius: 0, innerRadius: 0 }), mist: { coverageRate: 0 } }, { fov: 2, microDroplets: { url: null } });
    view.settings.mist = false;
    view.settings.specular = false;
    background = new TextureBackground(flatPicture(150, 64, 64), 1);
    view.setBackground(background);
  });
  afterEach(() => {
    pool.clear();
    view.dispose();
    background.dispose();
    destroyTestRenderer(renderer);
  });

  /** |ring − outside| of a drop of cap height η·R, in 8-bit levels, and the ring's mean. */
  function outline(eta: number): { contrast: number; ring: number; outside: number } {
    pool.clear();
    const R = 0.002;
    const i = pool.push(0, 0.25, 0, 0, 1e-9);
    pool.radius[i] = R;
    pool.height[i] = eta * R;
    pool.pinned[i] = 0; // round: the comparison is of the caps, not of the outlines' shapes
    view.render(0);
    const pixels = readCanvas(renderer);
    const c = screenPixel(view, glass, 0, 0.25, W, H);
    const edge = screenPixel(view, glass, R, 0.25, W, H);
    const radius = Math.hypot(edge.x - c.x, edge.y - c.y);
    let ring = 0;
    let ringCount = 0;
    let outside = 0;
    let outsideCount = 0;
    for (let y = 0; y < H; y++) {
      for (let x = 0; x < W; x++) {
        // the glass is seen square on: the footprint is a circle on screen
        const r = Math.hypot(x + 0.5 - c.x, y + 0.5 - c.y) / radius;
        const level = pixels[4 * (y * W + x)];
        if (r > 0.8 && r < 1) {
          ring += level;
          ringCount++;
        } else if (r > 1.15 && r < 1.5) {
          outside += level;
          outsideCount++;
        }
      }
    }
    ring /= ringCount;
    outside /= outsideCount;
    return { contrast: Math.abs(ring - outside), ring, outside };
  }

  it("an untreated flat cap's outline is fainter than a coated hemisphere's", () => {
    const hemisphere = outline(1);
    const cap = outline(0.3); // contact angle 2·atan(0.3) = 33°, as on untreated glass
    console.log(`outline contrast (ring 0.8–1.0 R against the glass beyond): hemisphere ${hemisphere.contrast.toFixed(1)} levels (ring ${hemisphere.ring.toFixed(0)}, glass ${hemisphere.outside.toFixed(0)}), 33° cap ${cap.contrast.toFixed(1)} (ring ${cap.ring.toFixed(0)})`);
    // the hemisphere's ring is dark: total internal reflection shows the car's interior
    expect(hemisphere.ring).toBeLessThan(0.7 * hemisphere.outside);
    expect(cap.contrast).toBeLessThan(0.4 * hemisphere.contrast);
  });
});
