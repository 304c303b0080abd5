// Benchmark page of tests/bench/bench-render.ts: the full frame (physics + renderer) at the
// canvas's size, with `drops` drops kept on the glass.
//   ?drops=N&seconds=S&fov=fit|DEGREES&background=image|picture|road|night&profile=1&capture=1
// fov=fit frames the glass as the product does (src/widget/player.ts fitFov: 10 % of the glass
// beyond each edge of the view, so the glass fills the screen); a number sets it in degrees.
// background: image = tests/bench/render/road.png (the picture both implementations get), picture =
// a generated checkerboard, road = the live procedural road scene, night = the road at night
// with the night preset's look (HDR path, bloom, tone mapping). profile=1 times each pass to
// completion before the run; capture=1 draws the road scene alone (to write road.png).
import {
  DataTexture,
  Mesh,
  MeshBasicMaterial,
  OrthographicCamera,
  PlaneGeometry,
  RGBAFormat,
  SRGBColorSpace,
  UnsignedByteType,
  Vector3,
  WebGLRenderer,
  type PerspectiveCamera,
} from 'three';
import type { BackgroundSource } from '../../../src/background/types';
import { ImageSource } from '../../../src/background/imageSource';
import { RoadSceneSource, type RoadSceneOptions } from '../../../src/background/roadScene';
import { WindshieldRenderer, followCanvasSize } from '../../../src/render';
import { createSimulation, surfacePoint, type Simulation, type Vec3 } from '../../../src/sim';
import { presetLook } from '../../../src/widget/presets';
import roadPictureUrl from './road.png?url';
import { benchLoop, publish, type BenchResult } from './benchLoop';

function checkerPicture(): BackgroundSource {
  const w = 256;
  const h = 144;
  const data = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const k = 4 * (y * w + x);
      const t = y / (h - 1);
      const checker = ((x >> 4) + (y >> 4)) & 1;
      data[k] = 60 + 120 * t + 30 * checker;
      data[k + 1] = 70 + 110 * t + 30 * checker;
      data[k + 2] = 90 + 140 * t;
      data[k + 3] = 255;
    }
  }
  const texture = new DataTexture(data, w, h, RGBAFormat, UnsignedByteType);
  texture.colorSpace = SRGBColorSpace;
  texture.needsUpdate = true;
  return { texture, aspect: w / h, ready: true, update() {}, dispose: () => texture.dispose() };
}

async function whenReady(source: BackgroundSource): Promise<void> {
  const started = performance.now();
  while (!source.ready) {
    if (performance.now() - started > 20_000) throw new Error('background picture did not load');
    await new Promise((resolve) => setTimeout(resolve, 20));
  }
}

const point: Vec3 = { x: 0, y: 0, z: 0 };
const projected = new Vector3();

/** Drops whose centre projects inside the view (the rest of the glass is off screen). */
function visibleDrops(sim: Simulation, camera: PerspectiveCamera): number {
  let visible = 0;
  const { posU, posV, count } = sim.pool;
  for (let i = 0; i < count; i++) {
    surfacePoint(sim.glass, posU[i], posV[i], point);
    projected.set(point.x, point.y, point.z).project(camera);
    if (Math.abs(projected.x) <= 1 && Math.abs(projected.y) <= 1) visible++;
  }
  return visible;
}

/** The product's framing (src/widget/player.ts): 10 % of the glass beyond each edge of the view, eye 0.5 m from the glass. */
function fitFov(sim: Simulation, aspect: number): number {
  const up = (0.9 * 0.5 * sim.glass.height) / 0.5;
  const across = (0.9 * 0.5 * sim.glass.width) / 0.5;
  return (2 * Math.atan(Math.min(up, across / aspect)) * 180) / Math.PI;
}

/** Draws the road scene alone over the canvas, for the shared background picture. */
async function capture(canvas: HTMLCanvasElement): Promise<void> {
  const renderer = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
  const road = new RoadSceneSource({ width: canvas.width, height: canvas.height, samples: 4 });
  road.travel = 400; // some way down the road, with traffic ahead
  road.update(renderer, 1 / 30, 20);
  const plane = new Mesh(new PlaneGeometry(2, 2), new MeshBasicMaterial({ map: road.texture }));
  renderer.setRenderTarget(null);
  renderer.render(plane, new OrthographicCamera(-1, 1, 1, -1, -1, 1));
}

/** ?roadSamples=N&roadMipmaps=0|1&roadSize=WxH: the road scene's render target (defaults: the product's). */
function roadOptions(query: URLSearchParams): RoadSceneOptions {
  const options: RoadSceneOptions = {};
  if (query.has('roadSamples')) options.samples = Number(query.get('roadSamples'));
  if (query.has('roadMipmaps')) options.mipmaps = query.get('roadMipmaps') === '1';
  if (query.has('roadSize')) [options.width, options.height] = query.get('roadSize')!.split('x').map(Number);
  return options;
}

async function run(): Promise<BenchResult | null> {
  const query = new URLSearchParams(location.search);
  const canvas = document.getElementById('view') as HTMLCanvasElement;
  if (query.get('capture')) {
    await capture(canvas);
    return null;
  }
  const target = Number(query.get('drops') ?? 0);
  const seconds = Number(query.get('seconds') ?? 4);
  const backgroundKind = query.get('background') ?? 'image';
  // created as the product creates it (src/widget/player.ts)
  const renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false, powerPreference: 'high-performance' });
  const sim = createSimulation({ carSpeed: 40, rainRate: 0 }, { capacity: Math.max(1024, target * 2) });
  // ?dropPass=normal-map draws the drops through the screen-space normal map (default: lenses)
  const view = new WindshieldRenderer(renderer, sim, { fov: 75, dropPass: query.get('dropPass') === 'normal-map' ? 'normal-map' : 'lenses' });
  // e.g. shutterAngle=0: the drops drawn without motion blur
  if (query.has('shutterAngle')) view.settings.shutterAngle = Number(query.get('shutterAngle'));
  // background=night: the night road with the night preset's look (HDR path, bloom, tone mapping)
  const background =
    backgroundKind === 'road' || backgroundKind === 'night'
      ? new RoadSceneSource({ ...roadOptions(query), lighting: backgroundKind === 'night' ? 'night' : 'day' })
      : backgroundKind === 'picture'
        ? checkerPicture()
        : new ImageSource(roadPictureUrl);
  if (backgroundKind === 'night') Object.assign(view.settings, presetLook('night'));
  view.setBackground(background);
  const stop = followCanvasSize(canvas, renderer, view, { maxPixelRatio: 1 });
  const fov = query.get('fov') ?? 'fit';
  view.fov = fov === 'fit' ? fitFov(sim, view.camera.aspect) : Number(fov);
  if (backgroundKind !== 'road' && backgroundKind !== 'night') await whenReady(background); // the road is ready once drawn, in the first frame
  // the micro-droplet map is part of the look: wait for it (a 2048² PNG) like the product does
  const mistStarted = performance.now();
  while (view.microDroplets.texelsPerTile <= 1 && performance.now() - mistStarted < 20_000) await new Promise((r) => setTimeout(r, 20));

  let seed = 12345;
  const random = (): number => ((seed = (seed * 16807) % 2147483647) / 2147483647);
  const topUp = (): void => {
    // keep `target` drops on the glass (the wind carries some off): diameters 1…5 mm
    for (let n = sim.pool.count; n < target; n++) {
      const r = 0.0005 + 0.002 * random() ** 2;
      sim.addDrop({ u: -0.49 + 0.98 * random(), v: 0.01 + 0.48 * random(), volume: (2 / 3) * Math.PI * r ** 3 });
    }
  };

  let profile: Record<string, number> | undefined;
  if (query.get('profile')) {
    topUp();
    sim.update(1 / 60);
    view.render(1 / 60);
    profile = view.profile(Number(query.get('repeats') ?? 8));
  }

  const result = await benchLoop(seconds, (dt) => {
    topUp();
    sim.update(dt);
    background.update(renderer, dt, sim.params.carSpeed / 3.6); // the road redraws as it moves; a picture costs nothing
    view.render(dt);
    return sim.pool.count;
  });
  const visible = visibleDrops(sim, view.camera);
  const mist = view.microDroplets.texelsPerTile > 1;
  stop();
  // nothing is disposed: the last frame stays on screen for a screenshot; leaving the page frees it
  const size = { width: renderer.domElement.width, height: renderer.domElement.height };
  return {
    impl: 'windshield-rain',
    drops: target,
    dropsVisible: visible,
    ...result,
    ...size,
    background: backgroundKind,
    fov: +view.fov.toFixed(1),
    mistMap: mist,
    ...(profile ? { profile } : {}),
  };
}

publish(run());
