import {
  Color,
  DataTexture,
  PerspectiveCamera,
  ShaderMaterial,
  RGBAFormat,
  SRGBColorSpace,
  Scene,
  UnsignedByteType,
  Vector2,
  Vector3,
  type Texture,
  type WebGLRenderer,
} from 'three';
import { BackgroundBlur } from './backgroundBlur';
import { GlassComposite } from './composite';
import { DropBuffer } from './dropBuffer';
import { DropLenses } from './dropLenses';
import { DropNormalMap } from './dropNormalMap';
import { FullScreenTriangle } from './fullScreenTriangle';
import { GlassUniforms } from './glassUniforms';
import { HdrOutput } from './hdrOutput';
import { LinearBackground } from './linearBackground';
import { MicroDropletMap, type MicroDropletOptions } from './microDroplets';
import { RendererStateGuard } from './renderState';
import { COVER_PER_VOLUME, type SplatSource } from './impactSplats';
import { TrailMap, type RainRefill, type TrailMapOptions } from './trailMap';
import { SPRAY_DIAMETER } from '../sim/formulas/spray';
import { DROP_PASSES, EYE_DISTANCE, Look, usesHdr, type DropPass, type WindshieldSettings } from './settings';
import { circleOfConfusion, Focus, MIN_BLUR_PIXELS } from './focus';
import type { BackgroundSource, WindshieldSim } from './types';
import { describeValue } from '../sim/describe';
import { fitFieldOfView, placeMountedCamera, placeWindshieldCamera, type CameraMount } from './view';
import { WetnessMap } from './wetnessMap';
import { WiperMesh } from './wiperMesh';
import { BladeFilm } from './bladeFilm';

export interface WindshieldRendererOptions {
  /** The look to start from (see LOOK_SPECS); a bad value is reported and its default used. */
  settings?: Partial<WindshieldSettings>;
  /** A look shared with other renderers (the split view's halves); `settings` is then ignored. */
  look?: Look;
  /**
   * Vertical field of view, degrees in [1, 179], or 'fit' (default): the widest view the glass
   * still fills ({@link fitFieldOfView}), refitted when the canvas or the glass changes shape.
   */
  fov?: number | 'fit';
  /** Eye distance from the glass centre along its inward normal, m. Default EYE_DISTANCE (0.5). */
  cameraDistance?: number;
  /**
   * A camera behind the glass instead of the eye (a dashcam, a car's front camera): where it sits
   * and looks. The background picture is then that camera's own image (it fills the view at any
   * `fov`), and `cameraDistance` is the mount's distance.
   */
  mount?: CameraMount;
  /** The micro-droplet map (URL, injected texture, tile size). */
  microDroplets?: MicroDropletOptions;
  /** Resolution and thresholds of the Lotus trail map. */
  trail?: TrailMapOptions;
  /** Drops drawn at most; default the pool's capacity. */
  capacity?: number;
  /** How drops are drawn (see {@link DropPass}). Default 'lenses'. */
  dropPass?: DropPass;
}

/**
 * How long a sub-millimetre droplet stays on the glass as itself, s, before it merges into the
 * mist or a running drop takes it (composite.frag subDroplets): with the rain's rate of such
 * impacts it sets how many show at once.
 */
const SUB_DROP_LIFETIME = 20;
/** The sub-millimetre droplets' grid, m (composite.frag SUB_CELL). */
const SUB_CELL = 0.002;

/** Linear colour of what surrounds the glass (roof lining, dashboard). */
const INTERIOR = new Color(0.012, 0.011, 0.01);

/**
 * Draws the simulation as seen from the driver's seat: the paper's camera (75°, 50 cm from a 45°
 * windshield), the background refracted through the drops and the micro-droplet layer, the Lotus
 * trails, and the wiper. A frame is a handful of passes:
 *   background blur (3 tiny) → linear copy of the picture (when it changed) → trail map (refill,
 *   drops, wiper) → into the current target: the glass, the drops (1 draw, each shading its own
 *   water surface), the wiper.
 * A look with tone mapping, exposure or bloom (usesHdr) draws the glass, drops and wiper into a
 * half-float target instead, in linear light with the lights above 1 kept (an HDR background's
 * copies in half floats too), then blooms and tone-maps it into the current target (HdrOutput).
 * It reads the simulation and never writes it, except `sim.wiper.consumeSweep()` once the swept
 * sector has been cleared from the trail map. No frame allocates.
 */
export class WindshieldRenderer {
  /** The view camera; its aspect follows setSize(). */
  readonly camera: PerspectiveCamera;
  /**
   * Lays the background picture out over directions: the view camera at the default field of
   * view, so narrowing `fov` zooms into the picture and the drops alike, like a real lens.
   */
  readonly backgroundCamera: PerspectiveCamera;
  /** The look; change the fields directly (a bad value goes back to the last good one, said once per change). */
  readonly settings: WindshieldSettings;
  readonly dropNormals: DropNormalMap;
  readonly trail: TrailMap;
  readonly microDroplets: MicroDropletMap;
  readonly composite: GlassComposite;
  readonly wiper: WiperMesh;
  /** The drops over the glass. */
  readonly dropLenses: DropLenses;
  /** Sun direction for the glint, world (unit, towards the sun). */
  readonly sunDirection: Vector3;
  /** How drops are drawn; may be changed between frames (an unknown value draws 'lenses', said once). */
  dropPass: DropPass;

  private readonly renderer: WebGLRenderer;
  private readonly sim: WindshieldSim;
  private readonly quad = new FullScreenTriangle();
  private readonly glass = new GlassUniforms();
  private readonly drops: DropBuffer;
  private readonly blur: BackgroundBlur;
  private readonly dryBackground: LinearBackground;
  private readonly wetness = new WetnessMap();
  private readonly hdr: HdrOutput;
  private readonly focus: Focus;
  private readonly bladeFilm = new BladeFilm();
  /**
   * A camera's exposure time, s, for the drops' motion blur (a camera model's); null (default):
   * the look's shutterAngle share of each frame's time.
   */
  exposureTime: number | null = null;
  /** Seconds rendered (render(dt) and updateTrail(dt) advance it): the clock of the blade's film and the sub-millimetre droplets. */
  private time = 0;
  /** The HDR path is in force (the materials compiled with HDR_OUTPUT). */
  private hdrOn = false;
  /** The background's copies (dry glass, haze) are half floats. */
  private hdrCopies = false;
  private readonly scene = new Scene();
  private readonly state = new RendererStateGuard();
  private readonly fallbackBackground: DataTexture;
  private readonly drawingBuffer = new Vector2();
  private readonly cameraDistance: number;
  private readonly mount: CameraMount | null;
  private readonly look: Look;
  private dropPassWarned = false;
  /** The glass a drawing-buffer pixel covers at the glass centre this frame, m. */
  private metresPerPixel = 0;
  /** Picture texels per drawing-buffer pixel where dry glass shows the picture, this frame. */
  private texelsPerPixel = 1;
  private background: BackgroundSource | null = null;
  private fitView = true;
  private lastTilt = NaN;
  private lastWidth = NaN;
  private lastHeight = NaN;
  private lastCurvature = NaN;

  constructor(renderer: WebGLRenderer, sim: WindshieldSim, options: WindshieldRendererOptions = {}) {
    this.renderer = renderer;
    this.sim = sim;
    this.look = options.look ?? new Look(options.settings, (message) => console.warn(`windshield-rain: ${message}`));
    this.settings = this.look.settings;
    this.dropPass = options.dropPass ?? 'lenses';
    this.mount = options.mount ? { ...options.mount } : null;
    this.cameraDistance = this.mount?.distance ?? options.cameraDistance ?? EYE_DISTANCE;
    this.glass.update(sim.glass);

    const size = renderer.getDrawingBufferSize(this.drawingBuffer);
    this.camera = new PerspectiveCamera(75, size.x / Math.max(size.y, 1), 0.01, 20);
    this.backgroundCamera = this.camera.clone();
    this.drops = new DropBuffer(options.capacity ?? sim.pool.capacity);
    this.dropNormals = new DropNormalMap(this.drops, this.glass, size.x, size.y);
    this.trail = new TrailMap(this.quad, this.drops, this.glass, options.trail);
    this.microDroplets = new MicroDropletMap(options.microDroplets);
    this.blur = new BackgroundBlur(this.quad);
    this.dryBackground = new LinearBackground(this.quad);
    this.hdr = new HdrOutput(this.quad);
    this.focus = new Focus(this.quad);
    this.composite = new GlassComposite(this.glass);
    this.dropLenses = new DropLenses(this.drops, this.composite.lensUniforms, this.dropNormals.uPixelAngle);
    this.wiper = new WiperMesh(this.glass, this.composite.fritSolid, this.composite.lensUniforms, this.dropNormals.uPixelAngle);
    // up and ahead of the view direction: the drops show it near their lower edge (inverted)
    this.sunDirection = new Vector3(0, 0.94, -0.34).normalize();
    this.scene.add(this.composite.mesh, this.dropLenses.mesh, this.wiper.mesh);
    this.scene.matrixWorldAutoUpdate = false;
    this.scene.background = INTERIOR; // what surrounds the glass; it also clears the depth the drops test against

    // a dull overcast grey until a background is set
    this.fallbackBackground = new DataTexture(new Uint8Array([118, 124, 132, 255]), 1, 1, RGBAFormat, UnsignedByteType);
    this.fallbackBackground.colorSpace = SRGBColorSpace;
    this.fallbackBackground.needsUpdate = true;
    this.placeCamera();
    this.fov = options.fov ?? 'fit';
  }

  /**
   * The picture seen through the glass; null for plain grey. Not owned: the caller advances it
   * (update(), once per frame) and disposes it.
   */
  setBackground(source: BackgroundSource | null): void {
    this.background = source;
  }

  /** Sizes the canvas (CSS pixels, at the renderer's pixel ratio), the screen-space targets and the camera. */
  setSize(width: number, height: number): void {
    this.renderer.setSize(width, height, false);
    this.fitToDrawingBuffer();
  }

  private fitToDrawingBuffer(): void {
    const size = this.renderer.getDrawingBufferSize(this.drawingBuffer);
    if (size.x !== this.dropNormals.target.width || size.y !== this.dropNormals.target.height) {
      this.dropNormals.setSize(size.x, size.y);
    }
    if (this.hdrOn) this.hdr.setSize(size.x, size.y);
    const aspect = size.x / Math.max(size.y, 1);
    if (aspect !== this.camera.aspect) {
      this.camera.aspect = aspect;
      this.camera.updateProjectionMatrix();
      this.backgroundCamera.aspect = aspect;
      this.backgroundCamera.updateProjectionMatrix();
      this.refit();
    }
  }

  /** Vertical field of view in force, degrees (the fitted one in 'fit' mode). */
  get fov(): number {
    return this.camera.fov;
  }

  /** Degrees in [1, 179], or 'fit'; anything else is reported and the view in force kept. */
  set fov(value: number | 'fit') {
    if (value === 'fit') {
      this.fitView = true;
      this.refit();
      return;
    }
    if (typeof value !== 'number' || !(value >= 1 && value <= 179)) {
      console.warn(`windshield-rain: fov ${describeValue(value)} is not 'fit' or degrees in [1, 179]; keeping ${this.fitView ? "'fit'" : this.camera.fov}`);
      return;
    }
    this.fitView = false;
    this.setCameraFov(value);
  }

  /** Whether the field of view follows the canvas and the glass ('fit'). */
  get fitsView(): boolean {
    return this.fitView;
  }

  private refit(): void {
    if (this.fitView) this.setCameraFov(fitFieldOfView(this.sim.glass, this.camera.aspect, this.cameraDistance));
  }

  private setCameraFov(degrees: number): void {
    if (degrees === this.camera.fov) return;
    this.camera.fov = degrees;
    this.camera.updateProjectionMatrix();
    if (this.mount) {
      // a mounted camera's picture is its own image: the picture's camera zooms with it
      this.backgroundCamera.fov = degrees;
      this.backgroundCamera.updateProjectionMatrix();
    }
  }

  private placeCamera(): void {
    const g = this.sim.glass;
    if (g.tilt === this.lastTilt && g.width === this.lastWidth && g.height === this.lastHeight && g.curvatureRadius === this.lastCurvature) return;
    this.lastTilt = g.tilt;
    this.lastWidth = g.width;
    this.lastHeight = g.height;
    this.lastCurvature = g.curvatureRadius;
    this.glass.update(g);
    if (this.mount) {
      placeMountedCamera(this.camera, g, this.mount);
      placeMountedCamera(this.backgroundCamera, g, this.mount);
    } else {
      placeWindshieldCamera(this.camera, g, this.cameraDistance);
      placeWindshieldCamera(this.backgroundCamera, g, this.cameraDistance);
    }
    this.refit();
  }

  /**
   * Switches between the 8-bit path and the HDR path (`on`), and the background's copies between
   * 8 bits and half floats (`copies`: an HDR path over an HDR picture). A change recompiles the
   * glass, drop and wiper materials once (three keeps both programs) and frees what the path left.
   */
  private setHdr(on: boolean, copies: boolean): void {
    if (copies !== this.hdrCopies) {
      this.hdrCopies = copies;
      this.dryBackground.setHdr(copies);
      this.blur.setHdr(copies);
    }
    if (on === this.hdrOn) return;
    this.hdrOn = on;
    this.scene.traverse((object) => {
      const material = (object as { material?: unknown }).material;
      for (const m of Array.isArray(material) ? material : [material]) {
        if (!(m instanceof ShaderMaterial)) continue;
        if (on) m.defines.HDR_OUTPUT = '';
        else delete m.defines.HDR_OUTPUT;
        m.needsUpdate = true;
      }
    });
    if (on) this.fitToDrawingBuffer();
    else this.hdr.release();
  }

  /** 'lenses' for a dropPass that is not a DropPass, with one warning. */
  private badDropPass(): DropPass {
    if (!this.dropPassWarned) {
      this.dropPassWarned = true;
      console.warn(`windshield-rain: dropPass = ${JSON.stringify(String(this.dropPass))} is not one of ${DROP_PASSES.join(', ')}; drawing 'lenses'`);
    }
    return 'lenses';
  }

  /**
   * This frame's scales: the glass a drawing-buffer pixel covers at the glass centre (the eye looks
   * at it square on), and the picture texels per drawing-buffer pixel where dry glass shows the
   * picture (its cover-fitted height over the screen's, times the zoom of the view camera against
   * the picture's camera).
   */
  private measure(picture: Texture, pictureAspect: number): void {
    const c = this.camera;
    const screenHeight = Math.max(this.drawingBuffer.y, 1);
    this.metresPerPixel = (this.cameraDistance * 2 * Math.tan((c.fov * Math.PI) / 360)) / (c.zoom * screenHeight);
    const image = picture.image as { height?: number; videoHeight?: number } | null;
    const pictureHeight = image?.videoHeight || image?.height || 1;
    const ratio = c.aspect / Math.max(pictureAspect, 1e-6);
    const coverScale = Math.min(1, 1 / ratio); // the share of the picture's height on screen
    const zoom = Math.tan((c.fov * Math.PI) / 360) / Math.tan((this.backgroundCamera.fov * Math.PI) / 360);
    this.texelsPerPixel = (pictureHeight * coverScale * zoom) / screenHeight;
  }

  /**
   * Draws one frame into the renderer's current target (normally the canvas) after `dt` seconds:
   * accumulates the trail map and composites over the background's current picture. Renderer state (target,
   * clear colour, autoClear) is as before afterwards.
   */
  render(dt: number): void {
    const renderer = this.renderer;
    const sim = this.sim;
    const s = this.settings;
    this.look.check();
    this.state.save(renderer);
    const output = renderer.getRenderTarget();
    renderer.autoClear = false;

    this.placeCamera();
    this.fitToDrawingBuffer();
    this.drops.update(sim.pool, renderer);
    // the exposure: a share of the frame's time (at most a 24 fps frame's), as a film camera's shutter
    const exposure = this.exposureTime ?? (Math.min(Math.max(dt, 0), 1 / 24) * s.shutterAngle) / 360;
    this.drops.setShutter(exposure);
    // the blade's motion blur: its angular speed × the exposure
    const omega = sim.wiper.angularVelocity ?? 0;
    const smear = Number.isFinite(omega) ? omega * exposure : 0;
    // a blade whose tip moves less than a pixel in the exposure is drawn sharp
    this.wiper.update(sim.wiper, sim.pool, Math.abs(smear) * sim.wiper.outerRadius >= this.metresPerPixel ? smear : 0);
    const debugView = s.debugView;
    if (debugView !== 'none') this.wiper.mesh.visible = false;
    const dropPass = DROP_PASSES.includes(this.dropPass) ? this.dropPass : this.badDropPass();
    const viaNormalMap = dropPass === 'normal-map' && debugView === 'none' && this.drops.count > 0;
    this.dropLenses.mesh.visible = debugView === 'none' && !viaNormalMap && this.drops.count > 0;

    const source = this.background;
    const ready = source !== null && source.ready;
    const picture: Texture = ready ? source.texture : this.fallbackBackground;
    const pictureAspect = ready ? source.aspect : 1;
    const hdr = usesHdr(s);
    this.setHdr(hdr, hdr && ready && source.hdr === true);
    // the haze also stands in for what the drops reflect, so it is kept up with the mist off too
    this.blur.update(renderer, picture, pictureAspect);
    this.measure(picture, pictureAspect);
    const image = picture.image as { width?: number; height?: number; videoWidth?: number; videoHeight?: number } | null;
    this.dryBackground.update(renderer, picture, image?.videoWidth || image?.width || 1, image?.videoHeight || image?.height || 1, 1 / this.texelsPerPixel);
    const blurRadius = this.blurRadius();
    const dry = this.dryBackground.target;
    const dryPicture = s.focus === 'glass' ? this.focus.blurPicture(renderer, dry.texture, dry.width, dry.height, blurRadius, Math.min(this.texelsPerPixel, 1)) : dry.texture;

    // the normal map feeds the 'normal-map' drop pass and the 'drops' debug view (the lenses work
    // out their surface in place)
    this.dropNormals.updatePixelAngle(this.camera);
    if (debugView === 'drops' || viaNormalMap) this.dropNormals.render(renderer, this.camera);
    // the sector the blade swept, before the trail map takes it
    if (Number.isFinite(dt) && dt > 0) this.time += dt;
    this.bladeFilm.update(this.time, sim.wiper, this.trail.bladeHalfWidth);
    this.trail.evaporationRate = sim.mist.evaporationRate ?? 0;
    this.trail.update(renderer, dt, sim.mist.coverageRate, s.mistRefillGain, sim.wiper, this.glass, this.microDroplets, undefined, this.rainRefill());

    const c = this.composite;
    c.setLayers(this.dropNormals.texture, this.trail.softTexture, this.microDroplets.texture, this.blur.haze.texture, this.blur.mean.texture, dryPicture);
    c.setBackground(picture, pictureAspect, this.camera.aspect);
    c.setBackgroundCamera(this.backgroundCamera);
    c.setRefraction(s.refractionContrast, s.brightness);
    c.setMist(s.mist ? 1 : 0, this.microDroplets.tileSize, this.microDroplets.texelsPerTile, this.metresPerPixel);
    c.setSpecular(s.specular ? 1 : 0, this.sunDirection);
    // the sub-millimetre droplets: the rain's rate of them (impacts below the smallest drop the
    // simulation keeps) × their lifetime × a cell's area (composite.frag SUB_CELL)
    const impacts = s.mist ? (sim.mist.impactRate ?? 0) : 0;
    c.setSubDrops(Math.min(0.9, impacts * SUB_DROP_LIFETIME * SUB_CELL * SUB_CELL), SUB_DROP_LIFETIME, this.time, s.focus === 'road' ? blurRadius : 0);
    c.setDebugView(debugView);
    c.setDropMap(viaNormalMap);
    this.wetness.update(s.wetFilm > 0 ? sim.wetness : undefined, sim.glass.width, sim.glass.height, renderer);
    c.setWetness(this.wetness.active ? this.wetness.texture : null, this.wetness.scale.x, this.wetness.scale.y, s.wetFilm);
    const w = sim.wiper;
    c.setBladeFilm(
      this.bladeFilm.active && debugView === 'none' ? this.bladeFilm.texture : null,
      this.time,
      w.pivotU,
      w.pivotV,
      w.innerRadius,
      w.outerRadius,
      s.wetFilm,
      this.hdrOn, // the lights are above 1 only in the HDR path
      this.dropNormals.target.height,
    );

    // the scene's background clears colour and depth (three sets its own clear colour for it, so
    // the caller's stays untouched)
    const target = this.hdrOn ? this.hdr.target : output;
    // focus 'road': what lies on the glass, the drops and the wiper over them, is drawn alone,
    // blurred, and put over the sharp glass
    const drops = this.dropLenses.mesh;
    const blade = this.wiper.mesh;
    const soft = s.focus === 'road' && blurRadius >= MIN_BLUR_PIXELS && (drops.visible || blade.visible);
    const softDrops = soft && drops.visible;
    const softBlade = soft && blade.visible;
    if (soft) drops.visible = blade.visible = false;
    renderer.setRenderTarget(target);
    renderer.autoClearColor = true;
    renderer.autoClearDepth = true;
    renderer.autoClearStencil = false;
    renderer.render(this.scene, this.camera);
    if (soft) {
      this.focus.beginLayer(renderer, this.drawingBuffer.x, this.drawingBuffer.y);
      renderer.autoClear = false;
      drops.visible = softDrops;
      blade.visible = softBlade;
      if (softDrops) renderer.render(drops, this.camera);
      if (softBlade) renderer.render(blade, this.camera);
      this.focus.putLayerOver(renderer, target, blurRadius);
    }
    if (this.hdrOn) this.hdr.resolve(renderer, output, s);
    this.state.restore(renderer);
  }

  /**
   * The radius, in drawing-buffer pixels at the view's centre, of the circle of confusion of the
   * look's focus: the glass (at the eye's distance) and the scene (sceneDistance) are the two
   * distances; whichever is in focus, the other is blurred by aperture × |1/glass − 1/scene|.
   */
  private blurRadius(): number {
    const s = this.settings;
    if (s.focus === 'none') return 0;
    // measure()'s glass per pixel over the eye's distance: the angle of one pixel
    const pixelAngle = this.metresPerPixel / this.cameraDistance;
    return (0.5 * circleOfConfusion(s.aperture / 1000, this.cameraDistance, s.sceneDistance)) / pixelAngle;
  }

  /**
   * Runs the trail map's passes (rain's refill, the moving drops' paths, the wiper's sweep) for the
   * simulation's state `dt` seconds on, as render(dt) would, without drawing the glass: a caller
   * that steps the simulation ahead of the first shown frame keeps the mist in step with the drops.
   * Renderer state is as before afterwards. `refillInterval` (s) spaces the refill passes further
   * apart than the trail option's when given (fewer full-map passes; the refill adds up the time).
   */
  updateTrail(dt: number, refillInterval?: number): void {
    const renderer = this.renderer;
    this.look.check();
    this.state.save(renderer);
    this.placeCamera();
    this.drops.update(this.sim.pool, renderer);
    if (Number.isFinite(dt) && dt > 0) this.time += dt;
    this.bladeFilm.update(this.time, this.sim.wiper, this.trail.bladeHalfWidth);
    this.trail.evaporationRate = this.sim.mist.evaporationRate ?? 0;
    this.trail.update(renderer, dt, this.sim.mist.coverageRate, this.settings.mistRefillGain, this.sim.wiper, this.glass, this.microDroplets, refillInterval, this.rainRefill());
    this.state.restore(renderer);
  }

  /**
   * The simulation's rain logs and the coverage rates they stand for, or null (a simulation without
   * logs refills evenly). The object is kept and refreshed, not made per frame.
   */
  private rainRefill(): RainRefill | null {
    const sim = this.sim;
    if (sim.impacts === undefined || sim.splashes === undefined || sim.params === undefined) return null;
    const spray = Math.min(((sim.mist.sprayVolumeRate ?? 0) * COVER_PER_VOLUME) / SPRAY_DIAMETER, sim.mist.coverageRate);
    const r = this.rain;
    r.logs = sim as SplatSource;
    r.loggedCoverageRate = sim.mist.coverageRate - spray;
    r.unloggedCoverageRate = spray;
    return r;
  }

  private readonly rain: { logs: SplatSource; loggedCoverageRate: number; unloggedCoverageRate: number } = { logs: null as unknown as SplatSource, loggedCoverageRate: 0, unloggedCoverageRate: 0 };

  /** Samples how fast the simulation's moving drops clear the mist now (see TrailMap.sampleSweep). */
  sampleSweep(): void {
    this.trail.sampleSweep(this.sim.pool, this.sim.glass.width * this.sim.glass.height, this.rainRefill()?.logs ?? null);
  }

  /**
   * Starts the trail map at the steady density of this scene (TrailMap.prime: the rain's refill,
   * sim.mist.coverageRate × the look's mistRefillGain, against the clearing sampled so far); returns it.
   */
  primeTrail(): number {
    // with rain logs the splats measured meanwhile are the refill up to a gain of 1 (TrailMap.prime adds them)
    const g = this.settings.mistRefillGain;
    const rain = this.rainRefill();
    const even = rain ? this.sim.mist.coverageRate * Math.max(g - 1, 0) + rain.unloggedCoverageRate * Math.min(g, 1) : this.sim.mist.coverageRate * g;
    return this.trail.prime(even, this.sim.glass.width * this.sim.glass.height, rain ? Math.min(Math.max(g, 0), 1) : 0);
  }

  /**
   * Benchmark diagnostic: milliseconds each pass takes to run to completion (a 1-pixel readPixels
   * after each waits for the GPU), the fastest of `repeats` runs, then a whole frame. Slow; draws into the
   * renderer's current target and advances the trail map by 1/60 s per repeat.
   */
  profile(repeats = 5): Record<string, number> {
    const renderer = this.renderer;
    const gl = renderer.getContext();
    const pixel = new Uint8Array(4);
    const output = renderer.getRenderTarget();
    const sync = (): void => {
      renderer.setRenderTarget(null);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    };
    // the fastest of `repeats` runs: other processes on the machine only ever add time
    const time = (pass: () => void): number => {
      let best = Infinity;
      for (let i = 0; i < repeats; i++) {
        sync();
        const t0 = performance.now();
        pass();
        sync();
        best = Math.min(best, performance.now() - t0);
      }
      return +best.toFixed(2);
    };
    const source = this.background;
    const picture = source?.ready ? source.texture : this.fallbackBackground;
    const aspect = source?.ready ? source.aspect : 1;
    for (let i = 0; i < 3; i++) this.render(1 / 60); // uploads, mipmaps and shader compiles happen here
    this.state.save(renderer);
    const result = {
      sync: time(() => {}),
      blur: time(() => {
        this.blur.invalidate();
        this.blur.update(renderer, picture, aspect);
      }),
      dryBackgroundCopy: time(() => {
        const image = picture.image as { width?: number; height?: number; videoWidth?: number; videoHeight?: number } | null;
        this.dryBackground.invalidate();
        this.measure(picture, aspect);
        this.dryBackground.update(renderer, picture, image?.videoWidth || image?.width || 1, image?.videoHeight || image?.height || 1, 1 / this.texelsPerPixel);
      }),
      dropMapDebugOnly: time(() => this.dropNormals.render(renderer, this.camera)),
      trail: time(() => this.trail.update(renderer, 1 / 60, this.sim.mist.coverageRate, this.settings.mistRefillGain, null, this.glass, this.microDroplets)),
      composite: time(() => {
        renderer.setRenderTarget(this.hdrOn ? this.hdr.target : output);
        renderer.render(this.scene, this.camera);
      }),
      dropLenses: time(() => {
        renderer.setRenderTarget(this.hdrOn ? this.hdr.target : output);
        renderer.clear(false, true, false);
        renderer.render(this.dropLenses.mesh, this.camera);
      }),
      // the HDR path's bloom and tone mapping (0 on the 8-bit path)
      hdrResolve: this.hdrOn ? time(() => this.hdr.resolve(renderer, output, this.settings)) : 0,
      frame: time(() => this.render(1 / 60)),
    };
    this.state.restore(renderer);
    return result;
  }

  /** Frees every GPU resource this renderer created (not the background source). */
  dispose(): void {
    this.dropNormals.dispose();
    this.trail.dispose();
    this.microDroplets.dispose();
    this.blur.dispose();
    this.dryBackground.dispose();
    this.hdr.dispose();
    this.focus.dispose();
    this.wetness.dispose();
    this.bladeFilm.dispose();
    this.composite.dispose();
    this.wiper.dispose();
    this.dropLenses.dispose();
    this.drops.dispose();
    this.quad.dispose();
    this.fallbackBackground.dispose();
    this.scene.clear();
  }
}
