// Every GPU module of src/render can be created, drawn and disposed without leaking geometries or
// textures (renderer.info.memory back at its baseline).
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { Color, DataTexture, PerspectiveCamera, Scene, type WebGLRenderer } from 'three';
import {
  BackgroundBlur,
  DropBuffer,
  DropLenses,
  DropNormalMap,
  FullScreenTriangle,
  GlassComposite,
  GlassUniforms,
  LinearBackground,
  MicroDropletMap,
  TrailMap,
  WindshieldRenderer,
  WiperMesh,
  placeWindshieldCamera,
} from '../../src/render';
import { addDrop, createTestMicroDroplets, createTestPicture, createTestRenderer, createTestSim, destroyTestRenderer, TextureBackground } from '../helpers/renderHelpers';

function memory(renderer: WebGLRenderer): { geometries: number; textures: number } {
  return { geometries: renderer.info.memory.geometries, textures: renderer.info.memory.textures };
}

describe('render modules: create, draw, dispose', () => {
  let renderer: WebGLRenderer;
  let errors: ReturnType<typeof vi.spyOn>;
  const sim = createTestSim(64);
  addDrop(sim.pool, 0, 0.25, 0.002);
  addDrop(sim.pool, 0.05, 0.2, 0.001, 0, 0.3, 1.5);

  beforeEach(() => {
    renderer = createTestRenderer(128, 96);
    errors = vi.spyOn(console, 'error');
  });
  afterEach(() => {
    expect(errors).not.toHaveBeenCalled();
    errors.mockRestore();
    destroyTestRenderer(renderer);
  });

  function camera(): PerspectiveCamera {
    const c = new PerspectiveCamera(75, 128 / 96, 0.01, 20);
    placeWindshieldCamera(c, sim.glass, 0.5);
    return c;
  }

  it('DropBuffer + DropNormalMap', () => {
    const before = memory(renderer);
    const glass = new GlassUniforms();
    glass.update(sim.glass);
    const drops = new DropBuffer(64);
    const map = new DropNormalMap(drops, glass, 128, 96);
    drops.update(sim.pool);
    map.render(renderer, camera());
    expect(memory(renderer).textures).toBeGreaterThan(before.textures);
    map.dispose();
    drops.dispose();
    expect(memory(renderer)).toEqual(before);
  });

  it('TrailMap (with FullScreenTriangle)', () => {
    const before = memory(renderer);
    const glass = new GlassUniforms();
    glass.update(sim.glass);
    const quad = new FullScreenTriangle();
    const drops = new DropBuffer(64);
    const trail = new TrailMap(quad, drops, glass, { resolution: 64 });
    drops.update(sim.pool);
    sim.wiper.moveTo(1);
    trail.update(renderer, 1 / 30, 0.5, 1, sim.wiper, glass);
    expect(memory(renderer).textures).toBeGreaterThanOrEqual(before.textures + 2);
    trail.dispose();
    drops.dispose();
    quad.dispose();
    expect(memory(renderer)).toEqual(before);
  });

  it('BackgroundBlur', () => {
    const before = memory(renderer);
    const quad = new FullScreenTriangle();
    const blur = new BackgroundBlur(quad);
    const picture = createTestPicture(64, 36);
    blur.update(renderer, picture, 16 / 9);
    blur.dispose();
    picture.dispose();
    quad.dispose();
    expect(memory(renderer)).toEqual(before);
  });

  it('LinearBackground copies the picture once, and again when it changes', () => {
    const before = memory(renderer);
    const quad = new FullScreenTriangle();
    const linear = new LinearBackground(quad);
    const picture = createTestPicture(64, 36);
    linear.update(renderer, picture, 64, 36, 1);
    expect([linear.target.width, linear.target.height]).toEqual([64, 36]);
    linear.update(renderer, picture, 64, 36, 0.5); // a texel no smaller than a pixel
    expect([linear.target.width, linear.target.height]).toEqual([32, 18]);
    linear.dispose();
    picture.dispose();
    quad.dispose();
    expect(memory(renderer)).toEqual(before);
  });

  it('GlassComposite, DropLenses and WiperMesh', () => {
    const before = memory(renderer);
    const glass = new GlassUniforms();
    glass.update(sim.glass);
    const composite = new GlassComposite(glass);
    const wiper = new WiperMesh(glass, composite.fritSolid, composite.lensUniforms, { value: 0.002 });
    const drops = new DropBuffer(64);
    drops.update(sim.pool);
    const lenses = new DropLenses(drops, composite.lensUniforms, { value: 0.002 });
    const flat = new DataTexture(new Uint8Array([128, 128, 0, 255]), 1, 1);
    flat.needsUpdate = true;
    composite.setLayers(flat, flat, flat, flat, flat);
    const c = camera();
    composite.setBackground(flat, 1, c.aspect);
    composite.setBackgroundCamera(c);
    wiper.update(sim.wiper, sim.pool);
    const scene = new Scene().add(composite.mesh, lenses.mesh, wiper.mesh);
    renderer.render(scene, c);
    composite.dispose();
    lenses.dispose();
    drops.dispose();
    wiper.dispose();
    flat.dispose();
    expect(memory(renderer)).toEqual(before);
  });

  it('MicroDropletMap (fallback and injected texture)', () => {
    const before = memory(renderer);
    const map = new MicroDropletMap({ url: null });
    const injected = createTestMicroDroplets(32, 20);
    renderer.initTexture(map.texture);
    map.setTexture(injected);
    renderer.initTexture(map.texture);
    map.dispose();
    injected.dispose();
    expect(memory(renderer)).toEqual(before);
  });

  it('WindshieldRenderer with every layer and debug view', () => {
    const before = memory(renderer);
    const mist = createTestMicroDroplets(64, 60);
    const view = new WindshieldRenderer(renderer, sim, { fov: 75, microDroplets: { texture: mist }, trail: { resolution: 64 } });
    const background = new TextureBackground(createTestPicture(), 16 / 9);
    view.setBackground(background);
    for (const debugView of ['none', 'drops', 'trail', 'mist'] as const) {
      view.settings.debugView = debugView;
      view.render(1 / 30);
    }
    expect(background.updates).toBe(0); // the renderer samples the background; its owner advances it
    view.dispose();
    background.dispose();
    mist.dispose();
    expect(memory(renderer)).toEqual(before);
  });

  it('restores the renderer state around its passes', () => {
    const view = new WindshieldRenderer(renderer, sim, { fov: 75, microDroplets: { url: null }, trail: { resolution: 64 } });
    renderer.setClearColor(0x336699, 0.5);
    renderer.autoClear = true;
    view.render(1 / 30);
    expect(renderer.getClearColor(new Color()).getHex()).toBe(0x336699);
    expect(renderer.getClearAlpha()).toBe(0.5);
    expect(renderer.autoClear).toBe(true);
    expect(renderer.getRenderTarget()).toBe(null);
    // the autoClear flags too, and the user's clear colour is never touched (three's scene
    // background clears the glass's surroundings)
    renderer.autoClearDepth = false;
    renderer.autoClearStencil = true;
    const setClear = vi.spyOn(renderer, 'setClearColor');
    view.render(1 / 30);
    expect(setClear).not.toHaveBeenCalled();
    setClear.mockRestore();
    expect(renderer.autoClearDepth).toBe(false);
    expect(renderer.autoClearStencil).toBe(true);
    view.dispose();
  });

  it('draws a non-finite look setting or an unknown debug view as the default, with one warning', () => {
    const view = new WindshieldRenderer(renderer, sim, { fov: 75, microDroplets: { url: null }, trail: { resolution: 64 } });
    for (let i = 0; i < 3; i++) view.render(1 / 30); // the trail under the moving drop settles
    const reference = new Uint8Array(128 * 96 * 4);
    const gl = renderer.getContext();
    gl.readPixels(0, 0, 128, 96, gl.RGBA, gl.UNSIGNED_BYTE, reference);
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    view.settings.brightness = Number.NaN;
    view.settings.refractionContrast = Infinity;
    (view.settings as { debugView: string }).debugView = 'sideways';
    view.render(1 / 30);
    view.render(1 / 30);
    expect(warn).toHaveBeenCalledTimes(3); // one per bad setting, not per frame
    warn.mockRestore();
    const pixels = new Uint8Array(128 * 96 * 4);
    gl.readPixels(0, 0, 128, 96, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    expect(Array.from(pixels)).toEqual(Array.from(reference));
    view.dispose();
  });
});
