// A camera behind the glass (issue 26, item 2): a drop on the glass, centimetres from a lens focused
// on the road, is blurred by the thin lens's circle of confusion (measured: the blur's second
// moment against the formula for the camera's focal length, f-number, focus and glass distance);
// and a straight line of the picture comes out bent by the Brown–Conrady coefficients given
// (measured: the line's row in each column against the model's own projection).
import { afterEach, describe, expect, it } from 'vitest';
import { PerspectiveCamera, Vector3 } from 'three';
import { createSimulation, surfacePoint } from '../../src/sim';
import { resolveScene } from '../../src/record/scene';
import { cameraLook, cameraMount, placeMountedCamera, distort, distortionMap, focalPixels, glassBlurPixels, pinholeFov, resolveCamera, type CameraModel } from '../../src/render';
import { renderOffline } from '../../src/record/offline';
import { screenPixel, flatPicture } from '../helpers/picture';
import { addDrop, createRenderRig, disposeRenderRig, readCanvas, TextureBackground, type RenderRig } from '../helpers/renderHelpers';

const W = 320;
const H = 180;


const warn = (message: string): void => {
  throw new Error(message);
};

describe('a camera model', () => {
  let rig: RenderRig | null = null;
  afterEach(() => {
    if (rig) disposeRenderRig(rig);
    rig = null;
  });

  it('blurs a drop on the glass by the thin-lens circle of confusion of its lens', () => {
    const cases: string[] = [];
    for (const fNumber of [8, 16]) {
      const model: CameraModel = resolveCamera({ preset: 'adas', fNumber, k1: 0, k2: 0 }, warn);
      rig = createRenderRig(W, H, { capacity: 8, picture: flatPicture(200), options: { mount: cameraMount(model), fov: pinholeFov(model, W, H), microDroplets: { url: null } }, mist: false });
      const { view, sim, renderer } = rig;
      rig.background.dispose();
      rig.background = new TextureBackground(flatPicture(200), 16 / 9);
      view.setBackground(rig.background);
      // a drop that only darkens (no refracted picture, no glint): what it takes from the grey is its coverage
      view.settings.brightness = 0;
      view.settings.specular = false;
      const v = model.up * sim.glass.height;
      addDrop(sim.pool, model.across, v, 0.0004);
      const c = screenPixel(view, sim.glass, model.across, v, W, H);
      // the axis meets the glass at the drop: it is at the image's centre
      expect(Math.abs(c.x - W / 2)).toBeLessThan(1);
      expect(Math.abs(c.y - H / 2)).toBeLessThan(1);
      const moment = (pixels: Uint8Array): number => {
        let mass = 0;
        let r2 = 0;
        for (let y = 0; y < H; y++) {
          for (let x = 0; x < W; x++) {
            const d = Math.max(200 - pixels[4 * (y * W + x)], 0);
            mass += d;
            r2 += d * ((x + 0.5 - c.x) ** 2 + (y + 0.5 - c.y) ** 2);
          }
        }
        return r2 / mass;
      };
      view.settings.focus = 'none';
      view.render(0);
      const sharp = moment(readCanvas(renderer));
      Object.assign(view.settings, cameraLook(model));
      view.render(0);
      const soft = moment(readCanvas(renderer));
      // a disc of radius R adds R²/2 to the mean squared radius of what it blurs
      const measured = Math.sqrt(2 * (soft - sharp));
      const expected = glassBlurPixels(model, W) / 2;
      cases.push(`f/${fNumber}: R ${measured.toFixed(2)} px, thin lens ${expected.toFixed(2)} px`);
      expect(expected).toBeGreaterThan(2.5);
      expect(measured).toBeGreaterThan(0.75 * expected);
      expect(measured).toBeLessThan(1.25 * expected);
      disposeRenderRig(rig);
      rig = null;
    }
    console.log(`6 mm lens focused at 7.5 m, glass 2 cm away: ${cases.join('; ')}`);
  });

  it('bends a straight line of the picture by the distortion coefficients given', async () => {
    // a 320 × 180 picture, light, with a dark line 3 px thick whose middle is at row 41.5
    const canvas = new OffscreenCanvas(W, H);
    const context = canvas.getContext('2d')!;
    context.fillStyle = 'rgb(230,230,230)';
    context.fillRect(0, 0, W, H);
    context.fillStyle = 'rgb(20,20,20)';
    context.fillRect(0, 40, W, 3);
    const png = await canvas.convertToBlob({ type: 'image/png' });
    const bent: Record<string, number> = {};
    for (const k1 of [0, -0.3]) {
      let image: Uint8Array | null = null;
      const camera = { preset: 'adas' as const, k1, k2: 0, fNumber: 64 };
      const result = await renderOffline({
        input: { images: [png], fps: 10 },
        scene: { params: { rainRate: 0 }, look: { mist: false } },
        warmup: 0,
        video: false,
        images: true,
        camera,
        microDropletUrl: null,
        onFrame: (frame) => {
          image = frame.image;
        },
      });
      expect(result.frames).toBe(1);
      const model = resolveCamera(camera, warn);
      const f = focalPixels(model, W);
      // the pinhole render the output samples, sized to hold every pixel the distorted image reaches
      const { renderWidth, renderHeight } = k1 === 0 ? { renderWidth: W, renderHeight: H } : distortionMap(model, W, H);
      // the picture covers the render (cropped to its aspect if the even sides change it)
      const cover = Math.max(renderWidth / W, renderHeight / H);
      const lineRow = renderHeight / 2 + (41.5 - H / 2) * cover;
      const yIdeal = (renderHeight / 2 - lineRow) / f;
      const errors: number[] = [];
      const rows: number[] = [];
      for (const xIdeal of [-0.45, -0.3, -0.15, 0, 0.15, 0.3, 0.45].map((s) => (s * W) / f)) {
        const d = distort(model, xIdeal, yIdeal, { x: 0, y: 0 });
        const px = Math.round(W / 2 + d.x * f - 0.5);
        const expectedRow = H / 2 - d.y * f;
        if (px < 2 || px >= W - 2) continue;
        // the line's row in this column: the darkness-weighted mean over a window round the prediction
        let mass = 0;
        let first = 0;
        for (let y = Math.max(0, Math.floor(expectedRow) - 8); y < Math.min(H, Math.floor(expectedRow) + 9); y++) {
          const dark = Math.max(0, 220 - image![4 * (y * W + px)]);
          mass += dark;
          first += dark * (y + 0.5);
        }
        expect(mass, `the line in column ${px}`).toBeGreaterThan(100);
        errors.push(Math.abs(first / mass - expectedRow));
        rows.push(first / mass);
      }
      bent[String(k1)] = Math.max(...rows) - Math.min(...rows);
      console.log(`k1 ${k1}: line rows ${rows.map((r) => r.toFixed(2)).join(', ')}; largest error against Brown–Conrady ${Math.max(...errors).toFixed(2)} px`);
      expect(Math.max(...errors)).toBeLessThan(0.6);
    }
    // undistorted it is straight; k1 −0.3 bends it by pixels
    expect(bent['0']).toBeLessThan(0.5);
    expect(bent['-0.3']).toBeGreaterThan(3);
  });

  it('a stereo rig sees the same drops from two cameras a baseline apart, ground truth for each', async () => {
    const canvas = new OffscreenCanvas(W, H);
    const context = canvas.getContext('2d')!;
    context.fillStyle = 'rgb(150,160,170)';
    context.fillRect(0, 0, W, H);
    const png = await canvas.convertToBlob({ type: 'image/png' });
    const seen: { index: number; camera: number; drops: Map<number, { x: number; y: number; volumeUl: number; glassMm: [number, number] }>; instance: Uint16Array }[] = [];
    const baseline = 0.02;
    const camera = { preset: 'dashcam' as const, k1: 0, k2: 0 };
    const result = await renderOffline({
      input: { images: [png, png], fps: 10 },
      scene: { preset: 'highway-heavy-rain', seed: 4 },
      warmup: 3,
      video: false,
      groundTruth: true,
      camera,
      rig: [{ across: -baseline / 2 }, { across: baseline / 2 }],
      microDropletUrl: null,
      onFrame: (frame) => {
        const truth = frame.groundTruth!;
        expect([frame.width, frame.height, truth.instance.length]).toEqual([W, H, W * H]);
        seen.push({ index: frame.index, camera: frame.camera, drops: new Map(truth.drops.map((d) => [d.id, d])), instance: truth.instance });
      },
    });
    expect(result.frames).toBe(2);
    expect(seen.map((f) => `${f.index}/${f.camera}`)).toEqual(['0/0', '0/1', '1/0', '1/1']);
    const model = resolveCamera(camera, warn);
    const glass = createSimulation(resolveScene({ preset: 'highway-heavy-rain' }).params).glass;
    // the rig's middle: its optical axis and where the lens is
    const middle = new PerspectiveCamera();
    placeMountedCamera(middle, glass, cameraMount(model));
    const forward = middle.getWorldDirection(new Vector3());
    const point = { x: 0, y: 0, z: 0 };
    // a drop at depth Z along the axis shifts by the baseline times f / Z (the right camera sees it further left)
    const f = focalPixels(model, W);
    const ratios: number[] = [];
    for (const frame of [0, 1]) {
      const [left, right] = [seen[2 * frame], seen[2 * frame + 1]];
      for (const [id, a] of left.drops) {
        const b = right.drops.get(id);
        if (!b) continue;
        // the same drop: one pool, one volume
        expect(b.volumeUl).toBe(a.volumeUl);
        surfacePoint(glass, a.glassMm[0] / 1000, a.glassMm[1] / 1000, point);
        const depth = new Vector3(point.x, point.y, point.z).sub(middle.position).dot(forward);
        const expected = (-baseline * f) / depth;
        expect(Math.abs(b.y - a.y)).toBeLessThan(0.1 * Math.abs(expected));
        ratios.push((b.x - a.x) / expected);
      }
      expect(right.instance).not.toEqual(left.instance);
    }
    ratios.sort((a, b) => a - b);
    console.log(`stereo rig, 2 cm baseline: ${ratios.length} drops seen by both cameras; disparity over baseline × f / depth: ${ratios[0].toFixed(3)} … ${ratios[ratios.length - 1].toFixed(3)}`);
    expect(ratios.length).toBeGreaterThan(3);
    // the disparity law, drop by drop, within 5 % (the drop's centre is its contact area's, the glass curved)
    expect(ratios[0]).toBeGreaterThan(0.95);
    expect(ratios[ratios.length - 1]).toBeLessThan(1.05);
  });
});
