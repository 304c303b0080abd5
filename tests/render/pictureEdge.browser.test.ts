// What a drop shows where it refracts directions beyond an edge of the picture (the lower drops look
// below its bottom edge): the picture's last row stretched (a clamp) reads as a band of one colour
// with a hard line where it meets the picture; the picture continued past its edge does not. One
// small canvas zoomed onto the glass near an edge, a picture whose colour changes from row to row
// (or column to column) away from that edge, and one large drop.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { commands } from 'vitest/browser';
import { DataTexture, LinearFilter, LinearMipmapLinearFilter, RGBAFormat, SRGBColorSpace, UnsignedByteType, Vector3, type WebGLRenderer } from 'three';
import { WindshieldRenderer } from '../../src/render';
import { surfacePoint, type Vec3 } from '../../src/sim';
import { addDrop, createTestRenderer, createTestSim, destroyTestRenderer, readCanvas, TextureBackground } from '../helpers/renderHelpers';

const W = 160;
const H = 120;
const PICTURE_W = 64;
const PICTURE_H = 48;

type Edge = 'bottom' | 'top' | 'left' | 'right';

/** sRGB 8-bit colour `d` texels in from the edge: every row (column) a few levels from the next. */
function rampColour(d: number): [number, number, number] {
  const t = Math.min(d, 40);
  return [30 + 4 * t, 50 + 3 * t, 70 + 3 * t];
}

/** A picture of the canvas's shape: the ramp away from `edge`, or (`flat`) all of it the colour along that edge. */
function picture(edge: Edge, flat: boolean): DataTexture {
  const data = new Uint8Array(PICTURE_W * PICTURE_H * 4);
  for (let y = 0; y < PICTURE_H; y++) {
    for (let x = 0; x < PICTURE_W; x++) {
      // DataTexture rows go up: y = 0 is the bottom row
      const d = edge === 'bottom' ? y : edge === 'top' ? PICTURE_H - 1 - y : edge === 'left' ? x : PICTURE_W - 1 - x;
      const c = rampColour(flat ? 0 : d);
      data.set([c[0], c[1], c[2], 255], 4 * (y * PICTURE_W + x));
    }
  }
  const texture = new DataTexture(data, PICTURE_W, PICTURE_H, RGBAFormat, UnsignedByteType);
  texture.colorSpace = SRGBColorSpace;
  texture.minFilter = LinearMipmapLinearFilter; // as the real sources: mipmapped, linear
  texture.magFilter = LinearFilter;
  texture.generateMipmaps = true;
  texture.needsUpdate = true;
  return texture;
}

const point: Vec3 = { x: 0, y: 0, z: 0 };

/** Canvas pixels (readCanvas: rows bottom up) as a PNG, `scale`× (nearest), into test-results/screenshots/`name`. */
async function savePng(pixels: Uint8Array, name: string, scale = 3): Promise<void> {
  const picture = new OffscreenCanvas(W, H);
  const image = new ImageData(W, H);
  for (let y = 0; y < H; y++) image.data.set(pixels.subarray(4 * W * (H - 1 - y), 4 * W * (H - y)), 4 * W * y);
  picture.getContext('2d')!.putImageData(image, 0, 0);
  const big = new OffscreenCanvas(scale * W, scale * H);
  const context = big.getContext('2d')!;
  context.imageSmoothingEnabled = false;
  context.drawImage(picture, 0, 0, scale * W, scale * H);
  const bytes = new Uint8Array(await (await big.convertToBlob({ type: 'image/png' })).arrayBuffer());
  let binary = '';
  for (const b of bytes) binary += String.fromCharCode(b);
  await commands.writeFile(`test-results/screenshots/${name}`, btoa(binary), 'base64');
}

describe("beyond the picture's edges", () => {
  let renderer: WebGLRenderer;
  beforeEach(() => {
    renderer = createTestRenderer(W, H);
  });
  afterEach(() => destroyTestRenderer(renderer));

  /**
   * A view zoomed onto the glass point that the picture's camera sees at (ndcX, ndcY) (−1 = the
   * left or bottom edge), and that point (u, v).
   */
  function zoomedView(sim: ReturnType<typeof createTestSim>, ndcX: number, ndcY: number, fov: number): { view: WindshieldRenderer; u: number; v: number } {
    const view = new WindshieldRenderer(renderer, sim, { fov: 75, microDroplets: { url: null }, trail: { resolution: 64 }, settings: { specular: false, mist: false } });
    view.render(0); // places and sizes both cameras
    const projected = new Vector3();
    const ndcAt = (u: number, v: number): Vector3 => {
      surfacePoint(sim.glass, u, v, point);
      return projected.set(point.x, point.y, point.z).project(view.backgroundCamera);
    };
    // bisections: ndc x rises with u across the glass, ndc y with v up it
    const solve = (lo: number, hi: number, ndc: (t: number) => number, target: number): number => {
      for (let i = 0; i < 40; i++) {
        const mid = 0.5 * (lo + hi);
        if (ndc(mid) < target) lo = mid;
        else hi = mid;
      }
      return 0.5 * (lo + hi);
    };
    const half = 0.5 * sim.glass.width;
    const v = solve(0, sim.glass.height, (t) => ndcAt(0, t).y, ndcY);
    const u = solve(-half, half, (t) => ndcAt(t, v).x, ndcX);
    surfacePoint(sim.glass, u, v, point);
    view.fov = fov;
    view.camera.lookAt(point.x, point.y, point.z);
    view.camera.updateMatrixWorld();
    return { view, u, v };
  }

  // where on the picture the drop sits: as far in from the edge as a drop's refraction reaches past it
  const AT: Record<Edge, [number, number]> = { bottom: [0, -0.5], top: [0, 0.5], left: [-0.6, 0], right: [0.6, 0] };

  it.each(['bottom', 'top', 'left', 'right'] as const)('continues the picture past its %s edge instead of stretching the last row', async (edge) => {
    const ramp = new TextureBackground(picture(edge, false), W / H);
    const flat = new TextureBackground(picture(edge, true), W / H);
    const sim = createTestSim(4);
    const { view, u, v } = zoomedView(sim, AT[edge][0], AT[edge][1], 5);
    addDrop(sim.pool, u, v, 0.005);
    const frame = (source: TextureBackground | null, debug: boolean): Uint8Array => {
      view.setBackground(source);
      view.settings.debugView = debug ? 'drops' : 'none';
      view.render(0);
      return readCanvas(renderer);
    };
    const mask = frame(ramp, true);
    const wet = frame(ramp, false);
    await savePng(wet, `picture-edge-${edge}.png`, 6);
    const same = frame(flat, false);

    // Inside the drop (3 px in from its rim), the share of pixels, and of the drop's lines along the
    // edge (pixel rows for the bottom and top, columns for the sides), that show the ramp exactly as
    // they show the flat picture of the edge's colour, within 1/255: the pixels that see only the
    // picture's last row (column), the band the clamp drew.
    const covered = (x: number, y: number): boolean => {
      if (x < 0 || y < 0 || x >= W || y >= H) return false;
      const k = 4 * (y * W + x);
      return Math.max(mask[k], mask[k + 1], mask[k + 2]) > 60;
    };
    const inner = (x: number, y: number): boolean => covered(x, y) && covered(x - 3, y) && covered(x + 3, y) && covered(x, y - 3) && covered(x, y + 3);
    const alongRows = edge === 'bottom' || edge === 'top';
    let pixels = 0;
    let edgeColoured = 0;
    let lines = 0;
    let edgeLines = 0;
    for (let a = 0; a < (alongRows ? H : W); a++) {
      let inLine = 0;
      let equalInLine = 0;
      for (let b = 0; b < (alongRows ? W : H); b++) {
        const [x, y] = alongRows ? [b, a] : [a, b];
        if (!inner(x, y)) continue;
        const k = 4 * (y * W + x);
        inLine++;
        if (Math.max(Math.abs(wet[k] - same[k]), Math.abs(wet[k + 1] - same[k + 1]), Math.abs(wet[k + 2] - same[k + 2])) <= 1) equalInLine++;
      }
      if (inLine === 0) continue;
      pixels += inLine;
      edgeColoured += equalInLine;
      lines++;
      if (equalInLine === inLine) edgeLines++;
    }
    const share = edgeColoured / pixels;
    console.log(`${edge} edge: ${edgeColoured} of ${pixels} drop pixels (${(100 * share).toFixed(1)} %) and ${edgeLines} of ${lines} drop ${alongRows ? 'rows' : 'columns'} show only the picture's edge colour`);
    expect(pixels).toBeGreaterThan(200); // a drop tens of pixels wide
    expect(share).toBeLessThan(0.05); // the clamp: 22–27 %
    expect(edgeLines).toBe(0);
    view.dispose();
    ramp.dispose();
    flat.dispose();
  });
});
