// A three.js scene of the user's own (SceneSource) and any texture of theirs (TextureSource) seen
// through the glass: the picture is the scene from their camera, redrawn every frame, the
// renderer's state is left as it was, and only the source's own render target is freed.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import {
  Color,
  DataTexture,
  Mesh,
  MeshBasicMaterial,
  NearestFilter,
  PerspectiveCamera,
  PlaneGeometry,
  RGBAFormat,
  SRGBColorSpace,
  Scene,
  UnsignedByteType,
  WebGLRenderTarget,
  type Texture,
  type WebGLRenderer,
} from 'three';
import { SceneSource, TextureSource } from '../../src/background';
import { WindshieldRenderer } from '../../src/render';
import { createTestMicroDroplets, createTestRenderer, createTestSim, destroyTestRenderer, readCanvas } from '../helpers/renderHelpers';

const W = 160;
const H = 96;

/** Red on the left half of the view, blue on the right, seen by a camera 1 m away. */
function twoColourScene(): { scene: Scene; camera: PerspectiveCamera; left: MeshBasicMaterial; right: MeshBasicMaterial; geometry: PlaneGeometry } {
  const scene = new Scene();
  const geometry = new PlaneGeometry(10, 10);
  const left = new MeshBasicMaterial({ color: new Color(1, 0, 0) });
  const right = new MeshBasicMaterial({ color: new Color(0, 0, 1) });
  const a = new Mesh(geometry, left);
  a.position.set(-5, 0, 0);
  const b = new Mesh(geometry, right);
  b.position.set(5, 0, 0);
  scene.add(a, b);
  const camera = new PerspectiveCamera(60, 1, 0.1, 10);
  camera.position.set(0, 0, 1);
  return { scene, camera, left, right, geometry };
}

function size(texture: Texture): [number, number] {
  const image = texture.image as { width: number; height: number };
  return [image.width, image.height];
}

/** Halves of a 64 × 32 sRGB picture: `left` and `right` colours (RGBA8). */
function fillHalves(data: Uint8Array, left: number[], right: number[]): void {
  for (let y = 0; y < 32; y++) for (let x = 0; x < 64; x++) data.set(x < 32 ? left : right, 4 * (y * 64 + x));
}

/** Linear-ish red and blue of the canvas pixel at (fx, fy) of its width and height (fy from the bottom). */
function pixel(pixels: Uint8Array, fx: number, fy: number): { r: number; b: number } {
  const x = Math.round(fx * (W - 1));
  const y = Math.round(fy * (H - 1));
  const k = 4 * (y * W + x);
  return { r: pixels[k], b: pixels[k + 2] };
}

describe('SceneSource and TextureSource', () => {
  let renderer: WebGLRenderer;
  let errors: ReturnType<typeof vi.spyOn>;

  beforeEach(() => {
    renderer = createTestRenderer(W, H);
    errors = vi.spyOn(console, 'error');
  });
  afterEach(() => {
    expect(errors).not.toHaveBeenCalled();
    errors.mockRestore();
    destroyTestRenderer(renderer);
  });

  function windshield(): WindshieldRenderer {
    const view = new WindshieldRenderer(renderer, createTestSim(16), {
      fov: 75,
      microDroplets: { texture: createTestMicroDroplets(64, 50) },
      settings: { mist: false, specular: false },
    });
    view.setSize(W, H);
    return view;
  }

  it('shows the scene from the user camera through the dry glass, redrawn every frame', () => {
    const { scene, camera, left, right } = twoColourScene();
    const source = new SceneSource(scene, camera, { samples: 0 });
    expect(source.ready).toBe(false);
    const view = windshield();
    view.setBackground(source);
    source.update(renderer, 1 / 60, 0); // the source's owner advances it; the renderer only samples it
    view.render(1 / 60);
    expect(source.ready).toBe(true);

    let pixels = readCanvas(renderer);
    const l = pixel(pixels, 0.4, 0.5);
    const r = pixel(pixels, 0.6, 0.5);
    expect(l.r).toBeGreaterThan(l.b + 60);
    expect(r.b).toBeGreaterThan(r.r + 60);

    // the user's world changes: the next frame shows it without anything else being told
    left.color.setRGB(0, 0, 1);
    right.color.setRGB(1, 0, 0);
    source.update(renderer, 1 / 60, 0);
    view.render(1 / 60);
    pixels = readCanvas(renderer);
    const l2 = pixel(pixels, 0.4, 0.5);
    const r2 = pixel(pixels, 0.6, 0.5);
    expect(l2.b).toBeGreaterThan(l2.r + 60);
    expect(r2.r).toBeGreaterThan(r2.b + 60);

    view.dispose();
    source.dispose();
  });

  it('follows the drawing buffer (or a fixed size) and fits the camera aspect', () => {
    const { scene, camera } = twoColourScene();
    const follow = new SceneSource(scene, camera, { samples: 0, mipmaps: false });
    follow.update(renderer, 1 / 60, 0);
    expect(size(follow.texture)).toEqual([W, H]);
    expect(follow.aspect).toBeCloseTo(W / H, 12);
    expect(camera.aspect).toBeCloseTo(W / H, 12);

    const half = new SceneSource(scene, camera, { samples: 0, resolutionScale: 0.5 });
    half.update(renderer, 1 / 60, 0);
    expect(size(half.texture)).toEqual([W / 2, H / 2]);

    const fixed = new SceneSource(scene, camera, { samples: 0, width: 64, height: 32 });
    fixed.update(renderer, 1 / 60, 0);
    expect(size(fixed.texture)).toEqual([64, 32]);
    expect(camera.aspect).toBeCloseTo(2, 12);

    // a broken size: one clear warning, and it follows the canvas instead
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const broken = new SceneSource(scene, camera, { samples: 0, width: Number.NaN, height: 32 });
    broken.update(renderer, 1 / 60, 0);
    broken.update(renderer, 1 / 60, 0);
    expect(warn).toHaveBeenCalledTimes(1);
    expect(String(warn.mock.calls[0][0])).toMatch(/SceneSource size NaN/);
    expect(size(broken.texture)).toEqual([W, H]);
    warn.mockRestore();

    for (const s of [follow, half, fixed, broken]) s.dispose();
  });

  it('leaves the renderer as it found it', () => {
    const { scene, camera } = twoColourScene();
    const source = new SceneSource(scene, camera, { samples: 0, clearColor: '#ff00ff' });
    const own = new WebGLRenderTarget(8, 8);
    renderer.setRenderTarget(own);
    renderer.setClearColor(0x123456, 0.25);
    renderer.autoClear = false;
    source.update(renderer, 1 / 60, 0);
    expect(renderer.getRenderTarget()).toBe(own);
    expect(renderer.getClearColor(new Color()).getHex()).toBe(0x123456);
    expect(renderer.getClearAlpha()).toBeCloseTo(0.25, 6);
    expect(renderer.autoClear).toBe(false);
    renderer.setRenderTarget(null);
    own.dispose();
    source.dispose();
  });

  it('frees only its own render target; the scene stays the user’s', () => {
    const { scene, camera, geometry, left } = twoColourScene();
    renderer.render(scene, camera); // the user's geometry is on the GPU before the source exists
    const before = { geometries: renderer.info.memory.geometries, textures: renderer.info.memory.textures };
    const source = new SceneSource(scene, camera, { samples: 0 });
    source.update(renderer, 1 / 60, 0);
    expect(renderer.info.memory.textures).toBe(before.textures + 1);
    source.dispose();
    source.dispose(); // twice is harmless
    source.update(renderer, 1 / 60, 0); // and so is a late update
    expect(source.ready).toBe(false);
    expect(renderer.info.memory).toMatchObject(before);
    // the scene still renders
    renderer.render(scene, camera);
    expect(renderer.info.memory.geometries).toBe(before.geometries);
    geometry.dispose();
    left.dispose();
  });

  it('reports a throwing onUpdate once and keeps drawing', () => {
    const { scene, camera } = twoColourScene();
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    let calls = 0;
    const source = new SceneSource(scene, camera, {
      samples: 0,
      onUpdate: (dt, speed) => {
        calls++;
        expect(dt).toBeCloseTo(1 / 60, 12);
        expect(speed).toBeCloseTo(25, 12);
        throw new Error('user code broke');
      },
    });
    const view = windshield();
    view.setBackground(source);
    for (let i = 0; i < 3; i++) source.update(renderer, 1 / 60, 25);
    expect(calls).toBe(3);
    expect(warn).toHaveBeenCalledTimes(1);
    expect(source.ready).toBe(true);
    warn.mockRestore();
    view.dispose();
    source.dispose();
  });

  it('TextureSource shows a texture the user keeps up to date, and does not free it', () => {
    const data = new Uint8Array(64 * 32 * 4);
    fillHalves(data, [255, 0, 0, 255], [0, 0, 255, 255]);
    const texture = new DataTexture(data, 64, 32, RGBAFormat, UnsignedByteType);
    texture.colorSpace = SRGBColorSpace;
    texture.minFilter = texture.magFilter = NearestFilter;
    texture.needsUpdate = true;
    const source = new TextureSource(texture);
    expect(source.aspect).toBe(2);
    const view = windshield();
    view.setBackground(source);
    view.render(1 / 60);
    let pixels = readCanvas(renderer);
    expect(pixel(pixels, 0.4, 0.5).r).toBeGreaterThan(pixel(pixels, 0.4, 0.5).b + 60);
    expect(pixel(pixels, 0.6, 0.5).b).toBeGreaterThan(pixel(pixels, 0.6, 0.5).r + 60);

    fillHalves(data, [0, 0, 255, 255], [255, 0, 0, 255]);
    texture.needsUpdate = true;
    view.render(1 / 60);
    pixels = readCanvas(renderer);
    expect(pixel(pixels, 0.4, 0.5).b).toBeGreaterThan(pixel(pixels, 0.4, 0.5).r + 60);
    expect(pixel(pixels, 0.6, 0.5).r).toBeGreaterThan(pixel(pixels, 0.6, 0.5).b + 60);

    const texturesBefore = renderer.info.memory.textures;
    source.dispose();
    expect(renderer.info.memory.textures).toBe(texturesBefore);
    expect(source.ready).toBe(false);

    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    expect(new TextureSource(texture, { aspect: -3 }).aspect).toBe(2);
    expect(warn).toHaveBeenCalledTimes(1);
    expect(new TextureSource(texture, { aspect: 16 / 9 }).aspect).toBeCloseTo(16 / 9, 12);
    warn.mockRestore();
    view.dispose();
    texture.dispose();
  });
});
