// Drops lit like drops (issue 24, item 4): the image of a checkerboard through one drop, against a
// ray-traced reference computed here. Each pixel's eye ray enters the water at the flat glass
// (Snell, air to water: the glass slab's faces are parallel), meets the spherical cap of the drop's
// contact radius and contact angle where it really leaves it, refracts out (Snell) or is totally
// reflected, and finds the checkerboard, the environment at infinity laid out as the picture's
// camera sees it. The rendered drop must show the same cell, light or dark, on nearly every pixel
// where the reference is clear of a cell's edge: the picture inverted and minified as the cap's
// ball lens forms it.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import { DataTexture, RGBAFormat, SRGBColorSpace, UnsignedByteType, Vector3, Vector4, type WebGLRenderer } from 'three';
import { WindshieldRenderer } from '../../src/render';
import { DropPool } from '../../src/sim/state/pool';
import { surfacePoint, type GlassShape } from '../../src/sim/formulas/glass';
import { createTestRenderer, destroyTestRenderer, readCanvas, TestWiper, TextureBackground } from '../helpers/renderHelpers';

const W = 240;
const H = 240;
const CELLS = 8; // checker cells across the picture
const IOR = 1.333;

/** A light/dark checkerboard of CELLS × CELLS cells over a square picture. */
function checkerboard(size = 512): DataTexture {
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const light = (Math.floor((x * CELLS) / size) + Math.floor((y * CELLS) / size)) % 2 === 0;
      data.set([light ? 220 : 30, light ? 220 : 30, light ? 220 : 30, 255], 4 * (y * size + x));
    }
  }
  const texture = new DataTexture(data, size, size, RGBAFormat, UnsignedByteType);
  texture.colorSpace = SRGBColorSpace;
  texture.generateMipmaps = true;
  texture.needsUpdate = true;
  return texture;
}

/** Snell refraction of unit `d` through a surface of unit normal `n` facing against it, ratio eta = n₁/n₂; null for total internal reflection. */
function refract(d: Vector3, n: Vector3, eta: number): Vector3 | null {
  const cos = -d.dot(n);
  const k = 1 - eta * eta * (1 - cos * cos);
  if (k < 0) return null;
  return d.clone().multiplyScalar(eta).add(n.clone().multiplyScalar(eta * cos - Math.sqrt(k)));
}

describe('a drop as a ball lens', () => {
  let renderer: WebGLRenderer;
  let view: WindshieldRenderer;
  let background: TextureBackground;
  // flat glass (the reference's plane), tilted as the paper's
  const glass: GlassShape = { tilt: Math.PI / 4, width: 1, height: 0.5, curvatureRadius: 0 };
  const pool = new DropPool(4);

  beforeEach(() => {
    renderer = createTestRenderer(W, H);
    view = new WindshieldRenderer(renderer, { pool, glass, wiper: Object.assign(new TestWiper(), { outerRadius: 0, innerRadius: 0 }), mist: { coverageRate: 0 } }, { fov: 1.5, microDroplets: { url: null } });
    view.settings.mist = false;
    view.settings.specular = false;
    // the picture as it is through water: the test compares where the cells are, not their tone
    view.settings.refractionContrast = 1;
    view.settings.brightness = 1;
    background = new TextureBackground(checkerboard(), W / H);
    view.setBackground(background);
  });
  afterEach(() => {
    pool.clear();
    view.dispose();
    background.dispose();
    destroyTestRenderer(renderer);
  });

  const cases = [
    ['a hemisphere (90°, a coated glass), seen square on', 1, 0],
    ['a flatter cap (53°), seen square on', 0.5, 0],
    ['a hemisphere seen 31° off its glass normal', 1, 0.3],
    ['a flatter cap seen 31° off its glass normal', 0.5, 0.3],
  ] as const;
  for (const [name, eta, u0] of cases) {
    it(`${name}: the rendered image matches the ray-traced checkerboard (test-results/screenshots/ball-lens-*.png)`, async () => {
      const R = 0.002;
      const v0 = 0.25;
      const i = pool.push(u0, v0, 0, 0, 1e-9);
      pool.radius[i] = R;
      pool.height[i] = eta * R;
      // not pinned: a pinned flat cap's contact line is drawn irregular, not the reference's circle
      pool.pinned[i] = 0;
      view.render(0);
      if (u0 !== 0) {
        // the eye stays where it is and turns to the drop: its rays meet the glass obliquely
        const p = surfacePoint(glass, u0, v0, { x: 0, y: 0, z: 0 });
        view.camera.lookAt(p.x, p.y, p.z);
        view.camera.updateMatrixWorld();
        view.render(0);
      }
      const pixels = readCanvas(renderer);
      await page.screenshot({ element: renderer.domElement, path: `../../test-results/screenshots/ball-lens-${eta}-${u0}.png` });

      const camera = view.camera;
      const picture = view.backgroundCamera;
      const p0 = surfacePoint(glass, u0, v0, { x: 0, y: 0, z: 0 });
      const centre = new Vector3(p0.x, p0.y, p0.z);
      const N = new Vector3(0, Math.cos(glass.tilt), -Math.sin(glass.tilt)); // outward
      const h = eta * R;
      const rho = (R * R + h * h) / (2 * h);
      const sphere = centre.clone().addScaledVector(N, h - rho);
      // the cell the reference sees along the eye ray through (sx, sy) (GL pixels, y up), or null
      // where the ray misses the drop or is totally reflected; 'clear' when the exit is not grazing
      const trace = (sx: number, sy: number): { light: boolean; r: number; grazing: boolean } | null => {
        const ndc = new Vector3((sx / W) * 2 - 1, (sy / H) * 2 - 1, 0.5).unproject(camera);
        const d = ndc.sub(camera.position).normalize();
        const t = centre.clone().sub(camera.position).dot(N) / d.dot(N);
        const p = camera.position.clone().addScaledVector(d, t);
        const r = p.distanceTo(centre) / R;
        if (r >= 1) return null;
        const inWater = refract(d, N.clone().negate(), 1 / IOR)!;
        // where the ray leaves the cap: the far intersection with its sphere
        const o = p.clone().sub(sphere);
        const b = o.dot(inWater);
        const s = -b + Math.sqrt(b * b - (o.lengthSq() - rho * rho));
        const exit = p.clone().addScaledVector(inWater, s);
        const n = exit.sub(sphere).divideScalar(rho);
        const out = refract(inWater, n.clone().negate(), IOR);
        if (out === null) return null;
        const clip = new Vector4(out.x, out.y, out.z, 0).applyMatrix4(picture.matrixWorldInverse).applyMatrix4(picture.projectionMatrix);
        // the picture folded back beyond its edges, as lens.glsl foldUv does
        const fold = (x: number): number => 1 - Math.abs(1 - Math.abs(Math.min(1.5, Math.max(-0.5, x))));
        const uvx = fold((0.5 * clip.x) / Math.max(clip.w, 1e-3) + 0.5);
        const uvy = fold((0.5 * clip.y) / Math.max(clip.w, 1e-3) + 0.5);
        // DataTexture rows go up: uv y is the row from the bottom
        const light = (Math.floor(uvx * CELLS) + Math.floor(uvy * CELLS)) % 2 === 0;
        return { light, r, grazing: inWater.dot(n) < 0.5 };
      };
      let compared = 0;
      let agree = 0;
      let light = 0;
      let dark = 0;
      const levels: { level: number; light: boolean }[] = [];
      for (let y = 0; y < H; y++) {
        for (let x = 0; x < W; x++) {
          const at = trace(x + 0.5, y + 0.5);
          if (at === null || at.grazing || at.r > 0.85) continue;
          // clear of an edge: the pixel's four corners see the same cell
          const corners = [trace(x, y), trace(x + 1, y), trace(x, y + 1), trace(x + 1, y + 1)];
          if (corners.some((c) => c === null || c.light !== at.light)) continue;
          levels.push({ level: pixels[4 * (y * W + x)], light: at.light });
          if (at.light) light++;
          else dark++;
        }
      }
      // light and dark as the rendered drop shows them: split at the middle of the two groups' means
      const mean = (group: boolean): number => levels.filter((l) => l.light === group).reduce((s, l) => s + l.level, 0) / Math.max(1, levels.filter((l) => l.light === group).length);
      const split = (mean(true) + mean(false)) / 2;
      for (const l of levels) {
        compared++;
        if (l.level > split === l.light) agree++;
      }
      console.log(`${name}: ${compared} pixels clear of a cell edge (${light} light, ${dark} dark in the reference); rendered light ${mean(true).toFixed(0)}, dark ${mean(false).toFixed(0)}; agreement ${((100 * agree) / compared).toFixed(1)} %`);
      expect(light).toBeGreaterThan(40);
      expect(dark).toBeGreaterThan(40);
      expect(mean(true) - mean(false)).toBeGreaterThan(60);
      expect(agree / compared).toBeGreaterThan(0.97);
    });
  }
});
