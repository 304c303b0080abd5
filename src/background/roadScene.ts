import {
  BackSide,
  BufferGeometry,
  Color,
  FogExp2,
  Frustum,
  HalfFloatType,
  LinearFilter,
  LinearSRGBColorSpace,
  LinearMipmapLinearFilter,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  NearestFilter,
  OrthographicCamera,
  PerspectiveCamera,
  PlaneGeometry,
  Scene,
  ShaderMaterial,
  Sphere,
  SphereGeometry,
  SRGBColorSpace,
  UniformsLib,
  UniformsUtils,
  UnsignedByteType,
  Vector3,
  Vector4,
  WebGLRenderTarget,
  type Material,
  type Texture,
  type WebGLRenderer,
} from 'three';
import { RendererStateGuard } from '../render/renderState';
import type { BackgroundSource } from './types';
import {
  AMBIENT,
  ASPHALT_LEFT,
  ASPHALT_RIGHT,
  CARS,
  DAYLIGHT,
  DEFAULT_FOG_DENSITY,
  DEFAULT_FOV,
  EYE_HEIGHT,
  EYE_X,
  GROUND_HALF_WIDTH,
  HEMISPHERE,
  LAMP_PERIOD,
  NIGHT_AMBIENT,
  NIGHT_HEMISPHERE,
  NIGHT_LAMPLIGHT,
  NIGHT_SKY,
  NIGHT_TAIL_LAMP,
  PITCH_DEGREES,
  STREET_LAMP,
  type RoadLighting,
  SKY_HORIZON,
  SKY_RADIUS,
  SKY_ZENITH,
  TRAVEL_WRAP,
  VISIBLE_DISTANCE,
} from './road/layout';
import { merge, streakStrips } from './road/props';
import { acquireRoadStatics, releaseRoadStatics, type RoadStatics } from './road/statics';
import { NightLights } from './road/nightLights';
import { FallingRain } from './road/rain';
import { Traffic } from './road/traffic';
import flatVertex from './road/flat.vert?raw';
import flatFragment from './road/flat.frag?raw';
import groundVertex from './road/ground.vert?raw';
import groundFragment from './road/ground.frag?raw';
import skyVertex from './road/sky.vert?raw';
import skyFragmentSource from './road/sky.frag?raw';
import { withNoise } from './road/shaders';

const skyFragment = withNoise(skyFragmentSource);

/** Options of {@link RoadSceneSource}. */
export interface RoadSceneOptions {
  /** Render target width, px. Default 1024. */
  width?: number;
  /** Render target height, px. Default 512. */
  height?: number;
  /** MSAA samples of the render target (0 = none). Default 4. */
  samples?: number;
  /** Mipmapped target, so drops that minify the scene do not alias. Default true. */
  mipmaps?: boolean;
  /** Seed of the roadside layout. Default 1. */
  seed?: number;
  /** Exponential-squared fog density, 1/m (rain haze). Default 0.0075. */
  fogDensity?: number;
  /** Vertical field of view, degrees. Default 40. */
  fov?: number;
  /** Cars ahead with their tail lights on. Default true. */
  traffic?: boolean;
  /** Rain rate, mm/h: the rain falling in the scene and the cars' spray (the property `rainRate`). Default 0. */
  rainRate?: number;
  /**
   * 'day' (default): overcast daylight, an 8-bit target. 'night': a dark sky, the median's street
   * lamps lighting the road, the cars' tail lights and oncoming headlights, all far above 1 in a
   * half-float target (the texture's `hdr`): for a windshield that tone-maps (the look's
   * toneMapping) and blooms.
   */
  lighting?: RoadLighting;
}

// Per-frame scratch (no allocation in update()).
const scratchMatrix = new Matrix4();
const scratchSphere = new Sphere();
// slots of RoadSceneSource.cullScratch
const OFFSET = 0;
const NEAREST_X = 1;
const readbackCamera = new OrthographicCamera(-1, 1, 1, -1, -1, 1);

/**
 * A row of identical objects repeating every `period` m, baked into static chunks (one mesh per
 * side of the road and CHUNK_LENGTH m of it) that scroll together: all are moved by the travelled
 * distance modulo the period.
 */
interface RepeatingRow {
  chunks: Mesh[];
  period: number;
  /** Each chunk's bounding sphere in row coordinates: centre (3 floats each) and radius. */
  centres: Float32Array;
  radii: Float32Array;
  /** Each chunk's bounding box in row coordinates: min x, y, z, max x, y, z. */
  boxes: Float32Array;
}

/**
 * The default background: a procedural rainy road seen from the driver's seat, rendered with
 * three.js into its own render target (whose texture is the background texture). The world
 * scrolls at the car's speed: repeated roadside objects are rows of static meshes shifted by the
 * travelled distance modulo their period, and the road surface is shaded in road coordinates.
 * The parts: road/layout (where everything is), road/textures, road/props (pure geometry),
 * road/traffic (the cars ahead), the shaders in road/*.vert|frag.
 *
 * Built for software WebGL (SwiftShader: CI, VMs, machines without a GPU; tests/bench/road): a
 * linear RGBA8 target (no sRGB encoding of every MSAA sample), static merged rows culled against
 * the view, the fog and the hills, lighting per vertex, the ground's noise in one fetch and its
 * streaks only where they reach, the sky drawn once into a cache.
 */
export class RoadSceneSource implements BackgroundSource {
  /** Distance driven, m. */
  travel = 0;
  /** Time the scene has run, s: the falling rain and the spray move with it. */
  time = 0;
  /**
   * Rain rate, mm/h (Marshall–Palmer): the streaks of the rain falling between the eye and the
   * scene, and the spray behind the cars ahead (which also grows with their speed). 0: no rain
   * falls, and a car standing still sees a still picture. The player sets it from the simulation's.
   */
  rainRate = 0;
  /** Wind across the view, m/s (+ to the right): it slants the falling rain. */
  wind = 0;
  /** 'day' or 'night' (see RoadSceneOptions.lighting). */
  readonly lighting: RoadLighting;

  private readonly target: WebGLRenderTarget;
  /** The sky as the camera sees it (it never turns), drawn when stale: the dome copies its pixels. */
  private readonly skyCache: WebGLRenderTarget;
  private readonly skyCacheMesh: Mesh;
  private skyCached = false;
  /** sRGB copy of the picture for reading back (readbackTarget()), made on demand. */
  private readback: { target: WebGLRenderTarget; quad: Mesh; frame: number } | null = null;
  private frame = 0;
  private lastRenderer: WebGLRenderer | null = null;
  private readonly scene = new Scene();
  private readonly camera: PerspectiveCamera;
  private readonly geometries: BufferGeometry[] = [];
  private readonly materials: Material[] = [];
  private readonly textures: Texture[] = [];
  private readonly rows: RepeatingRow[] = [];
  private readonly cullFrustum = new Frustum();
  /** The noise, hills, beam and rows, shared with every road scene of this seed (road/statics.ts). */
  private readonly statics: RoadStatics;
  /** The culling's floats: [row offset along z, m; nearest x of a box from the eye, m]. */
  private readonly cullScratch = new Float64Array(2);
  private readonly state = new RendererStateGuard();
  private readonly groundMaterial: ShaderMaterial;
  /** Per car: x of its left and right tail lamp, their z, 1 / streak length (ground.frag); far behind the eye (no streaks) without traffic. */
  private readonly carLamps: Vector4[] = CARS.map(() => new Vector4(0, 0, 1000, 1));
  private readonly traffic: Traffic | null;
  private readonly nightLights: NightLights | null = null;
  private readonly rain: FallingRain;
  /** The speed of the last update(), m/s. */
  private speed = 0;
  private renderedTime = Number.NaN;
  private readonly fogColour: Color;
  private readonly skyZenith: Color;
  private readonly skyHorizon: Color;
  private rendered = false;
  private renderedTravel = Number.NaN;
  private disposed = false;

  constructor(options: RoadSceneOptions = {}) {
    const width = options.width ?? 1024;
    const height = options.height ?? 512;
    const mipmaps = options.mipmaps ?? true;
    this.statics = acquireRoadStatics(options.seed ?? 1);
    this.lighting = options.lighting === 'night' ? 'night' : 'day';
    const night = this.lighting === 'night';
    this.skyZenith = night ? new Color(...NIGHT_SKY.zenith) : new Color(SKY_ZENITH);
    this.skyHorizon = night ? new Color(...NIGHT_SKY.horizon) : new Color(SKY_HORIZON);
    this.fogColour = this.skyHorizon.clone();

    // Linear RGBA8, not sRGB: SwiftShader (software WebGL) encodes every sample written to an
    // SRGB8_ALPHA8 target and resolves multisampled sRGB slowly, and generates its mipmaps at ~6×
    // the cost of RGBA8's; a linear target needs none of that, and its readers (the windshield's
    // drops, its 8-bit linear dry-glass copy) sample linear colour either way. Only the darkest
    // tones are coarser (the dry-glass copy already is). At night, half floats: the lights are
    // far above 1 and the dark sky would band in 8 bits.
    const type = night ? HalfFloatType : UnsignedByteType;
    this.target = new WebGLRenderTarget(width, height, {
      type,
      samples: options.samples ?? 4,
      depthBuffer: true,
      resolveDepthBuffer: false,
      storeMultisampledDepthBuffer: false,
      generateMipmaps: mipmaps,
      minFilter: mipmaps ? LinearMipmapLinearFilter : LinearFilter,
      magFilter: LinearFilter,
      colorSpace: LinearSRGBColorSpace,
    });
    this.skyCache = new WebGLRenderTarget(width, height, {
      type,
      depthBuffer: false,
      generateMipmaps: false,
      minFilter: NearestFilter,
      magFilter: NearestFilter,
      colorSpace: LinearSRGBColorSpace,
    });

    this.camera = new PerspectiveCamera(options.fov ?? DEFAULT_FOV, width / height, 0.1, SKY_RADIUS * 1.2);
    this.camera.position.set(EYE_X, EYE_HEIGHT, 0);
    this.camera.rotation.set((PITCH_DEGREES * Math.PI) / 180, 0, 0);
    this.camera.updateMatrixWorld();
    this.scene.fog = new FogExp2(this.fogColour.getHex(), options.fogDensity ?? DEFAULT_FOG_DENSITY);
    this.updateCullFrustum();

    const lit = this.own(flatLitMaterial(night));
    this.skyCacheMesh = this.addSky();
    this.groundMaterial = this.addGround(night);
    this.addRoadside(lit, night);
    this.traffic = (options.traffic ?? true) ? this.addTraffic(lit, night) : null;
    this.rainRate = finiteOr(options.rainRate, 0);
    this.rain = new FallingRain(night, this.skyHorizon, options.seed ?? 1);
    for (const mesh of this.rain.meshes) this.scene.add(mesh);
    this.rain.fit(this.camera, width, height);
    if (night) {
      this.nightLights = new NightLights();
      for (const mesh of this.nightLights.meshes) this.scene.add(mesh);
      this.nightLights.place(this.travel, (this.scene.fog as FogExp2).density, this.camera.position.z);
    }
  }

  /** The render target's colour texture (linear RGB: 8 bits by day, half floats at night; mipmapped unless `mipmaps: false`). */
  get texture(): Texture {
    return this.target.texture;
  }

  /** True at night: the texture holds linear values far above 1 (the lights). */
  get hdr(): boolean {
    return this.lighting === 'night';
  }

  get aspect(): number {
    return this.target.width / this.target.height;
  }

  get ready(): boolean {
    return this.rendered;
  }

  /** Whether the cars ahead are in the scene (options.traffic); the widget feeds the nearest to the simulation's spray. */
  get showsTraffic(): boolean {
    return this.traffic !== null;
  }

  /**
   * The last picture as an sRGB RGBA8 render target, to read its pixels back (tests, tools): the
   * scene is drawn into a linear target (`texture`); this copy is encoded from it, with the renderer
   * of the last update(), when first asked for after each redraw. Empty before the first update().
   */
  readbackTarget(): WebGLRenderTarget {
    const { width, height } = this.target;
    if (this.disposed) return this.readback?.target ?? this.target;
    if (this.readback === null) {
      const quad = new Mesh(
        this.own(new PlaneGeometry(2, 2)),
        this.own(new MeshBasicMaterial({ map: this.target.texture, depthTest: false, depthWrite: false, toneMapped: false })),
      );
      quad.frustumCulled = false;
      this.readback = { target: new WebGLRenderTarget(width, height, { depthBuffer: false, colorSpace: SRGBColorSpace }), quad, frame: -1 };
    }
    const readback = this.readback;
    if (readback.target.width !== width || readback.target.height !== height) {
      readback.target.setSize(width, height);
      readback.frame = -1;
    }
    const renderer = this.lastRenderer;
    if (renderer !== null && readback.frame !== this.frame) {
      this.state.save(renderer);
      renderer.xr.enabled = false;
      renderer.setRenderTarget(readback.target);
      renderer.render(readback.quad, readbackCamera);
      this.state.restore(renderer);
      readback.frame = this.frame;
    }
    return readback.target;
  }

  /** Resizes the render target (and the camera aspect). */
  setSize(width: number, height: number): void {
    if (width === this.target.width && height === this.target.height) return;
    this.target.setSize(width, height);
    this.skyCache.setSize(width, height);
    this.skyCached = false;
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.updateCullFrustum();
    this.rain.fit(this.camera, width, height);
    this.rendered = false;
  }

  /**
   * Drives `speed` m/s for `dt` s and renders the scene into the target. A car standing still in
   * dry weather costs nothing: the picture is only redrawn when the travelled distance changed, or,
   * while rain falls (`rainRate`), when time moved.
   */
  update(renderer: WebGLRenderer, dt: number, speed: number): void {
    if (this.disposed) return;
    if (dt > 0 && Number.isFinite(dt) && Number.isFinite(speed)) {
      this.travel += speed * dt;
      this.time += dt;
      this.speed = speed;
    }
    const raining = this.rainRate > 0;
    if (this.rendered && this.travel === this.renderedTravel && (!raining || this.time === this.renderedTime)) return;
    this.scroll();
    this.render(renderer);
    this.renderedTravel = this.travel;
    this.renderedTime = this.time;
  }

  /** Forces a redraw on the next update() (e.g. after the WebGL context was restored). */
  invalidate(): void {
    this.rendered = false;
    this.skyCached = false;
  }

  /** Frees the render target and every geometry, material and texture the scene created. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.target.dispose();
    this.skyCache.dispose();
    this.readback?.target.dispose();
    this.readback = null;
    this.lastRenderer = null;
    for (const geometry of this.geometries) geometry.dispose();
    for (const material of this.materials) material.dispose();
    for (const texture of this.textures) texture.dispose();
    this.traffic?.dispose();
    this.nightLights?.dispose();
    this.rain.dispose();
    releaseRoadStatics(this.statics);
    this.scene.clear();
  }

  // --- the four parts of the scene ----------------------------------------------------------

  /**
   * The sky dome. The full sky shader draws the cache (whenever it is stale; returned, drawn by
   * render()); the dome in the scene copies it.
   */
  private addSky(): Mesh {
    const skyMaterial = this.own(
      new ShaderMaterial({
        uniforms: { uSkyZenith: { value: this.skyZenith }, uSkyHorizon: { value: this.skyHorizon } },
        vertexShader: skyVertex,
        fragmentShader: skyFragment,
        side: BackSide,
        depthWrite: false,
        fog: false,
      }),
    );
    // the upper half only, down to 0.5° below the horizon: below it the ground (to 570 m) and the
    // hills (down to ~1° below, across 140°) hide the dome, which would still be rasterised there
    const skyGeometry = this.own(new SphereGeometry(SKY_RADIUS, 24, 7, 0, Math.PI * 2, 0, (90.5 * Math.PI) / 180));
    const cacheMesh = new Mesh(skyGeometry, skyMaterial);
    cacheMesh.position.copy(this.camera.position);
    const cachedSkyMaterial = this.own(
      new ShaderMaterial({
        uniforms: { uSkyCache: { value: this.skyCache.texture }, uSkyZenith: { value: this.skyZenith }, uSkyHorizon: { value: this.skyHorizon } },
        defines: { SKY_CACHED: '' },
        vertexShader: skyVertex,
        fragmentShader: skyFragment,
        side: BackSide,
        depthWrite: false,
        fog: false,
      }),
    );
    const sky = new Mesh(skyGeometry, cachedSkyMaterial);
    sky.position.copy(this.camera.position);
    // drawn after everything opaque, so that only the sky left visible is shaded (SwiftShader
    // tests depth before shading); the dome is depth-tested but writes no depth
    sky.renderOrder = 2;
    this.scene.add(sky);
    return cacheMesh;
  }

  /**
   * Road, shoulders and grass in one procedural plane (ground.frag); returns the material whose
   * uniforms all the ground's strips share.
   */
  private addGround(night: boolean): ShaderMaterial {
    const noise = this.statics.noise;
    const groundMaterial = this.own(
      new ShaderMaterial({
        uniforms: UniformsUtils.merge([
          UniformsLib.fog,
          {
            uTravel: { value: 0 },
            uSkyZenith: { value: this.skyZenith },
            uSkyHorizon: { value: this.skyHorizon },
            uAmbient: { value: night ? new Color(...NIGHT_AMBIENT) : new Color(AMBIENT) },
            uLightColor: { value: new Color(1.0, 0.05, 0.02).multiplyScalar(night ? NIGHT_TAIL_LAMP.streak : 1) },
            uLampHead: { value: new Vector3(STREET_LAMP.x + STREET_LAMP.headX, STREET_LAMP.headHeight, LAMP_PERIOD) },
            uLampLight: { value: new Color(...NIGHT_LAMPLIGHT.colour).multiplyScalar(STREET_LAMP.groundIlluminance) },
            uLampGlow: { value: new Color(...STREET_LAMP.radiance).multiplyScalar(0.15) },
          },
        ]),
        defines: this.groundDefines(night, {}),
        vertexShader: groundVertex,
        fragmentShader: groundFragment,
        fog: true,
      }),
    );
    // UniformsUtils.merge clones values; textures and the light array are shared on purpose
    groundMaterial.uniforms.uNoise = { value: noise };
    groundMaterial.uniforms.uCarLamps = { value: this.carLamps };
    // the carriageway and, in one mesh, the verges and grass either side: each strip its own
    // variant of ground.frag (same uniforms), one plane 800 m wide and 580 m long in all
    const verges = this.own(
      new ShaderMaterial({
        uniforms: groundMaterial.uniforms,
        defines: this.groundDefines(night, {}),
        vertexShader: groundVertex,
        fragmentShader: groundFragment,
        fog: true,
      }),
    );
    const groundLength = VISIBLE_DISTANCE * 2 + 20;
    const strip = (left: number, right: number): BufferGeometry =>
      new PlaneGeometry(right - left, groundLength).rotateX(-Math.PI / 2).translate((left + right) / 2, 0, 0);
    const grounds = [new Mesh(this.own(merge([strip(-GROUND_HALF_WIDTH, ASPHALT_LEFT), strip(ASPHALT_RIGHT, GROUND_HALF_WIDTH)])), verges)];
    // the carriageway in strips across, each evaluating the streaks of only the cars that can
    // reach it (from the first, groundMaterial; all share its uniforms)
    for (const [index, { left, right, cars }] of streakStrips().entries()) {
      const defines = this.groundDefines(night, { GROUND_ASPHALT: '', STREAK_CARS: cars.map((i) => `STREAK(${i})`).join(' ') });
      const material =
        index === 0
          ? Object.assign(groundMaterial, { defines })
          : this.own(new ShaderMaterial({ uniforms: groundMaterial.uniforms, defines, vertexShader: groundVertex, fragmentShader: groundFragment, fog: true }));
      grounds.push(new Mesh(this.own(strip(left, right)), material));
    }
    for (const ground of grounds) {
      ground.position.set(0, 0, -VISIBLE_DISTANCE + 10);
      ground.renderOrder = 1; // after the objects standing on it
      this.scene.add(ground);
    }
    return groundMaterial;
  }

  /** ground.frag's defines: the car count, NIGHT at night, and the strip's own. */
  private groundDefines(night: boolean, strip: Record<string, string>): Record<string, string | number> {
    return night ? { CAR_COUNT: CARS.length, NIGHT: '', ...strip } : { CAR_COUNT: CARS.length, ...strip };
  }

  /** The hills on the horizon, the median's guard rail and lamp posts, poles, delineators and woods (all from the statics). */
  private addRoadside(lit: ShaderMaterial, night: boolean): void {
    // unlit hills, fogged almost to the sky colour: the strip has no normals, so the colour is
    // the hemisphere light's midpoint, per pixel shaded only for the fog
    const hillColour = new Color('#2f3a30').multiply(
      night
        ? new Color(...NIGHT_HEMISPHERE.sky).add(new Color(...NIGHT_HEMISPHERE.ground)).multiplyScalar(1 / 2 / Math.PI)
        : new Color(HEMISPHERE.sky).add(new Color(HEMISPHERE.ground)).multiplyScalar(HEMISPHERE.intensity / 2 / Math.PI),
    );
    const hillMaterial = this.own(new MeshBasicMaterial({ color: hillColour }));
    this.scene.add(new Mesh(this.statics.hills, hillMaterial));
    const beam = new Mesh(this.statics.beam, lit);
    beam.position.set(-5.25, 0.72, -VISIBLE_DISTANCE / 2 + 5);
    this.scene.add(beam);
    this.addRows(lit);
  }

  /** The cars ahead, tail lights on. */
  private addTraffic(lit: ShaderMaterial, night: boolean): Traffic {
    const traffic = new Traffic(lit, this.carLamps, night);
    for (const mesh of traffic.meshes) this.scene.add(mesh);
    traffic.place(this.travel, (this.scene.fog as FogExp2).density, this.camera.position.z);
    return traffic;
  }

  // --- internals ----------------------------------------------------------------------------

  private own<T extends BufferGeometry | Material | Texture>(resource: T): T {
    if (resource instanceof BufferGeometry) this.geometries.push(resource);
    else if ((resource as Material).isMaterial) this.materials.push(resource as Material);
    else this.textures.push(resource as Texture);
    return resource;
  }

  /** The statics' rows as this scene's meshes (drawn with `material`, culled in scroll()). */
  private addRows(material: Material): void {
    for (const { period, geometries, centres, radii, boxes } of this.statics.rows) {
      const chunks = geometries.map((geometry) => {
        const chunk = new Mesh(geometry, material);
        chunk.frustumCulled = false; // culled in scroll(), with the fog's cut-off
        this.scene.add(chunk);
        return chunk;
      });
      this.rows.push({ chunks, period, centres, radii, boxes });
    }
  }

  /** Moves every row, the road texture and the traffic to the current travelled distance. */
  private scroll(): void {
    const rows = this.rows;
    for (let r = 0; r < rows.length; r++) {
      const row = rows[r];
      this.cullScratch[OFFSET] = this.travel % row.period;
      for (let i = 0; i < row.chunks.length; i++) row.chunks[i].position.z = this.cullScratch[OFFSET];
      this.cull(row);
    }
    this.groundMaterial.uniforms.uTravel.value = this.travel % TRAVEL_WRAP;
    this.traffic?.place(this.travel, (this.scene.fog as FogExp2).density, this.camera.position.z);
    const rate = finiteOr(this.rainRate, 0);
    this.traffic?.setWeather(this.time, this.speed, rate);
    this.rain.update(this.time, rate, this.speed, finiteOr(this.wind, 0));
    this.nightLights?.place(this.travel, (this.scene.fog as FogExp2).density, this.camera.position.z);
  }

  /**
   * Shows only the row's chunks that can be seen at the row's offset (cullScratch[OFFSET]): in the
   * view, nearer than the fog's cut-off, and not behind the hills. Runs for every chunk every frame,
   * so its floats stay in typed arrays (a float passed to a call or a variable that branches assign
   * can be boxed, an allocation each, in some of V8's tiers).
   */
  private cull(row: RepeatingRow): void {
    const { centres, radii, boxes } = row;
    const offset = this.cullScratch[OFFSET];
    for (let i = 0; i < row.chunks.length; i++) {
      scratchSphere.center.set(centres[i * 3], centres[i * 3 + 1], centres[i * 3 + 2] + offset);
      scratchSphere.radius = radii[i];
      row.chunks[i].visible = this.cullFrustum.intersectsSphere(scratchSphere) && !this.behindHills(boxes, i * 6);
    }
  }

  /**
   * Whether everything in box `b` of `boxes` (min x, y, z, max x, y, z in row coordinates, moved by
   * cullScratch[OFFSET] along z) is hidden behind the hills: beyond their ridge in every direction
   * the box spans, and below it as the eye sees it. The ridge is straight between its vertices, so
   * its elevation is least at one of the vertices bounding the box's directions.
   */
  private behindHills(boxes: Float32Array, b: number): boolean {
    const t = this.cullScratch;
    const offset = t[OFFSET];
    const minX = boxes[b];
    const maxX = boxes[b + 3];
    const top = boxes[b + 4];
    const minZ = boxes[b + 2] + offset;
    const maxZ = boxes[b + 5] + offset;
    if (maxZ > -1) return false; // reaches beside or behind the eye
    // nearest horizontal distance and directions (from straight ahead, +x to the right)
    t[NEAREST_X] = 0;
    if (minX > EYE_X) t[NEAREST_X] = minX - EYE_X;
    else if (maxX < EYE_X) t[NEAREST_X] = maxX - EYE_X;
    const nearest = Math.sqrt(t[NEAREST_X] * t[NEAREST_X] + maxZ * maxZ);
    const from = Math.min(Math.atan2(minX - EYE_X, -maxZ), Math.atan2(minX - EYE_X, -minZ));
    const to = Math.max(Math.atan2(maxX - EYE_X, -maxZ), Math.atan2(maxX - EYE_X, -minZ));
    const elevation = (top - EYE_HEIGHT) / nearest; // the box's highest, as a tangent
    const ridge = this.statics.hillRidge;
    const vertices = ridge.length / 3;
    for (let k = 0; k < vertices; k++) {
      // the vertices inside [from, to] and the one either side of it
      if (k + 1 < vertices && ridge[k * 3 + 3] < from) continue;
      if (k > 0 && ridge[k * 3 - 3] > to) continue;
      const distance = ridge[k * 3 + 1];
      if (nearest <= distance || elevation >= (ridge[k * 3 + 2] - EYE_HEIGHT) / distance) return false;
    }
    return vertices > 0 && from >= ridge[0] && to <= ridge[ridge.length - 3];
  }

  /** The view frustum, its far plane where the fog leaves less than 0.3 % of an object's colour. */
  private updateCullFrustum(): void {
    const density = (this.scene.fog as FogExp2).density;
    const far = Math.min(this.camera.far, Math.sqrt(5.8) / Math.max(density, 1e-6));
    const cut = new PerspectiveCamera(this.camera.fov, this.camera.aspect, this.camera.near, far);
    cut.position.copy(this.camera.position);
    cut.rotation.copy(this.camera.rotation);
    cut.updateMatrixWorld();
    this.cullFrustum.setFromProjectionMatrix(scratchMatrix.multiplyMatrices(cut.projectionMatrix, cut.matrixWorldInverse));
  }

  /** Cars ahead keep our speed but drift slowly in their lanes (a function of distance only). */

  /** Renders into the target, saving and restoring the renderer's target and clear state. */
  private render(renderer: WebGLRenderer): void {
    this.state.save(renderer);
    renderer.xr.enabled = false;
    renderer.autoClear = true;
    renderer.setClearColor(this.fogColour, 1);
    if (!this.skyCached) {
      renderer.setRenderTarget(this.skyCache);
      renderer.render(this.skyCacheMesh, this.camera);
      this.skyCached = true;
    }
    renderer.setRenderTarget(this.target);
    renderer.render(this.scene, this.camera);
    this.rendered = true;
    this.frame++;
    this.lastRenderer = renderer;
    this.state.restore(renderer);
  }
}

function finiteOr(value: unknown, fallback: number): number {
  return typeof value === 'number' && Number.isFinite(value) ? value : fallback;
}

/**
 * The roadside's and the cars' per-vertex Lambert (road/flat.vert), lit by HEMISPHERE and
 * DAYLIGHT, or at night by NIGHT_HEMISPHERE and the lamps' light from above (NIGHT_LAMPLIGHT).
 */
function flatLitMaterial(night: boolean): ShaderMaterial {
  // towards the light, from its target at the origin
  const sunDirection = new Vector3(...(night ? NIGHT_LAMPLIGHT.position : DAYLIGHT.position)).normalize();
  return new ShaderMaterial({
    uniforms: UniformsUtils.merge([
      UniformsLib.fog,
      {
        uHemisphereSky: { value: night ? new Color(...NIGHT_HEMISPHERE.sky) : new Color(HEMISPHERE.sky).multiplyScalar(HEMISPHERE.intensity) },
        uHemisphereGround: { value: night ? new Color(...NIGHT_HEMISPHERE.ground) : new Color(HEMISPHERE.ground).multiplyScalar(HEMISPHERE.intensity) },
        uSunColour: {
          value: night ? new Color(...NIGHT_LAMPLIGHT.colour).multiplyScalar(NIGHT_LAMPLIGHT.intensity) : new Color(DAYLIGHT.colour).multiplyScalar(DAYLIGHT.intensity),
        },
        uSunDirection: { value: sunDirection },
      },
    ]),
    vertexShader: flatVertex,
    fragmentShader: flatFragment,
    vertexColors: true,
    fog: true,
  });
}
