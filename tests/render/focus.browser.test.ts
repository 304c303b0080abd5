// The look's focus (issue 24, item 3): a thin lens focused on the glass blurs the road behind it,
// one focused on the road blurs the drops, each by the circle of confusion A·|1/glass − 1/scene|.
// Measured in the rendered picture: the blur's second moment against a uniform disc's.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { DataTexture, RGBAFormat, SRGBColorSpace, UnsignedByteType, type WebGLRenderer } from 'three';
import { circleOfConfusion, EYE_DISTANCE, type WindshieldRenderer } from '../../src/render';
import { screenPixel, flatPicture } from '../helpers/picture';
import { addDrop, createRenderRig, disposeRenderRig, readCanvas, TextureBackground, type TestSim } from '../helpers/renderHelpers';

const W = 320;
const H = 180;

/** sRGB level 0…255 → linear 0…1. */
const linear = (level: number): number => {
  const c = level / 255;
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
};

/** Dark (sRGB 30) on the left, light (220) on the right, the edge one texel sharp. */
function edgePicture(width = 1024, height = 576): DataTexture {
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const k = 4 * (y * width + x);
      data[k] = data[k + 1] = data[k + 2] = x < width / 2 ? 30 : 220;
      data[k + 3] = 255;
    }
  }
  const texture = new DataTexture(data, width, height, RGBAFormat, UnsignedByteType);
  texture.colorSpace = SRGBColorSpace;
  texture.needsUpdate = true;
  return texture;
}


/** Circle of confusion radius in drawing-buffer pixels at the view's centre, as the renderer works it out. */
function cocPixels(view: WindshieldRenderer, apertureMm: number, sceneDistance: number): number {
  const pixelAngle = (2 * Math.tan((view.camera.fov * Math.PI) / 360)) / (view.camera.zoom * H);
  return (0.5 * circleOfConfusion(apertureMm / 1000, EYE_DISTANCE, sceneDistance)) / pixelAngle;
}

/**
 * The edge's line spread across rows y0…y1 (linear light): the variance, px², of the derivative
 * of the mean row profile over columns x0…x1.
 */
function edgeVariance(pixels: Uint8Array, x0: number, x1: number, y0: number, y1: number): number {
  const profile = new Float64Array(x1 - x0);
  for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) profile[x - x0] += linear(pixels[4 * (y * W + x)]) / (y1 - y0);
  let sum = 0;
  let first = 0;
  let second = 0;
  for (let i = 1; i < profile.length; i++) {
    const d = Math.max(profile[i] - profile[i - 1], 0);
    const x = i - 0.5;
    sum += d;
    first += d * x;
    second += d * x * x;
  }
  const mean = first / sum;
  return second / sum - mean * mean;
}

describe('focus', () => {
  let renderer: WebGLRenderer;
  let sim: TestSim;
  let view: WindshieldRenderer;
  let background: TextureBackground;

  beforeEach(() => {
    ({ renderer, sim, view, background } = createRenderRig(W, H, { capacity: 64, picture: edgePicture(), options: { fov: 30, microDroplets: { url: null } }, mist: false }));
  });
  afterEach(() => disposeRenderRig({ renderer, sim, view, background }));

  it("'glass': the road behind dry glass is blurred by the thin lens's circle of confusion", () => {
    view.fov = 10;
    view.render(0);
    const sharp = edgeVariance(readCanvas(renderer), 100, 220, 60, 120);
    const cases: string[] = [];
    for (const aperture of [2, 4, 8]) {
      view.settings.focus = 'glass';
      view.settings.aperture = aperture;
      view.settings.sceneDistance = 20;
      view.render(0);
      const blurred = edgeVariance(readCanvas(renderer), 100, 220, 60, 120);
      // a uniform disc of radius R spreads a line over a half-ellipse profile of variance R²/4
      const measured = 2 * Math.sqrt(Math.max(blurred - sharp, 0));
      const expected = cocPixels(view, aperture, 20);
      cases.push(`A ${aperture} mm: R ${measured.toFixed(2)} px, thin lens ${expected.toFixed(2)} px`);
      // within 25 %: the blur is gathered at half resolution from mip levels (each sample a few pixels wide)
      expect(measured).toBeGreaterThan(0.75 * expected);
      expect(measured).toBeLessThan(1.25 * expected);
    }
    console.log(`edge line spread sharp ${sharp.toFixed(2)} px²; ${cases.join('; ')}`);
    // focus 'none' is sharp, as before
    view.settings.focus = 'none';
    view.render(0);
    expect(edgeVariance(readCanvas(renderer), 100, 220, 60, 120)).toBeCloseTo(sharp, 6);
  });

  it("'road': a drop is a soft disc, blurred by the circle of confusion; the road stays sharp", () => {
    background.dispose();
    background = new TextureBackground(flatPicture(200), 16 / 9);
    view.setBackground(background);
    view.fov = 5;
    // a drop that only darkens (its refracted picture black, no glint): what it takes from the
    // flat grey is linear in its coverage, in the 8-bit levels the layer is blended in
    view.settings.brightness = 0;
    view.settings.specular = false;
    const radius = 0.0025;
    addDrop(sim.pool, 0, 0.25, radius);
    const c = screenPixel(view, sim.glass, 0, 0.25, W, H);
    const moment = (pixels: Uint8Array): { mass: number; r2: number } => {
      let mass = 0;
      let r2 = 0;
      for (let y = 0; y < H; y++) {
        for (let x = 0; x < W; x++) {
          const d = Math.max(200 - pixels[4 * (y * W + x)], 0);
          mass += d;
          r2 += d * ((x + 0.5 - c.x) ** 2 + (y + 0.5 - c.y) ** 2);
        }
      }
      return { mass, r2: r2 / mass };
    };
    view.render(0);
    const sharp = moment(readCanvas(renderer));
    view.settings.focus = 'road';
    view.settings.aperture = 3;
    view.settings.sceneDistance = 20;
    view.render(0);
    const soft = moment(readCanvas(renderer));
    // a disc of radius R adds R²/2 to the mean squared radius of whatever it blurs, and keeps its mass
    const measured = Math.sqrt(2 * (soft.r2 - sharp.r2));
    const expected = cocPixels(view, 3, 20);
    console.log(`drop: mean squared radius sharp ${sharp.r2.toFixed(1)} px², soft ${soft.r2.toFixed(1)} px²; blur R ${measured.toFixed(2)} px, thin lens ${expected.toFixed(2)} px; darkening kept ${(soft.mass / sharp.mass).toFixed(3)}`);
    expect(expected).toBeGreaterThan(4);
    expect(measured).toBeGreaterThan(0.75 * expected);
    expect(measured).toBeLessThan(1.25 * expected);
    expect(soft.mass / sharp.mass).toBeGreaterThan(0.85);
    expect(soft.mass / sharp.mass).toBeLessThan(1.15);
    // far from the drop the road is untouched
    const far = readCanvas(renderer);
    expect(far[4 * (20 * W + 20)]).toBe(200);
  });

  it("'road': the wiper blade on the glass is defocused with the drops", () => {
    background.dispose();
    background = new TextureBackground(flatPicture(200), 16 / 9);
    view.setBackground(background);
    view.settings.specular = false;
    view.fov = 75; // the whole glass, the parked blade along its bottom
    view.render(0);
    const sharp = readCanvas(renderer);
    view.settings.focus = 'road';
    view.settings.aperture = 20;
    view.render(0);
    const soft = readCanvas(renderer);
    // with no drop on the glass, what changes is the blade's edges: softened by the disc (the frit
    // and the car round the glass stay sharp: they are not in the layer)
    let changed = 0;
    for (let k = 0; k < sharp.length; k += 4) if (Math.abs(sharp[k] - soft[k]) > 8) changed++;
    const expected = cocPixels(view, 20, 20);
    console.log(`blade under road focus (thin-lens R ${expected.toFixed(2)} px): ${changed} pixels changed by more than 8 levels`);
    expect(expected).toBeGreaterThan(2);
    expect(changed).toBeGreaterThan(100);
    view.settings.focus = 'none';
    view.render(0);
    const back = readCanvas(renderer);
    expect(back.every((v, k) => v === sharp[k])).toBe(true);
  });
});
