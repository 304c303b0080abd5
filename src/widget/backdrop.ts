/**
 * What a player shows behind the glass: the background asked for (kept while no canvas is
 * attached), the source showing it (a FallbackSwitch: the road stands in for a failed video or
 * picture), and its clock. The backdrop is the source's one owner: it advances it once per frame,
 * however many renderers sample its texture (both halves of the split view), and it hands the
 * road scene's traffic to the glasses as their spray source.
 */
import type { WebGLRenderer } from 'three';
import { RoadSceneSource, createBackground, type BackgroundSpec, type FallbackSwitch } from '../background';
import { backgroundSpecProblem } from '../background/fallback';
import { nearestCarAhead } from '../background/road/traffic';
import type { Simulation } from '../sim';
import { errorText } from '../sim/describe';
import { backgroundFromUrl } from '../background/spec';

export interface RoadSize {
  width: number;
  height: number;
  samples: number;
}

export class Backdrop {
  private spec: BackgroundSpec;
  private source: FallbackSwitch | null = null;
  private lastTexture: unknown = null;
  private lastReady = false;
  /** The car ahead found last: distance, m, and frontal area, m² (nearestCarAhead()). */
  private readonly carAhead = new Float64Array(2);

  /** `spec`: the background asked for at start (checked like show()'s). */
  constructor(
    spec: unknown,
    private readonly say: (message: string) => void,
  ) {
    this.spec = spec === undefined ? { kind: 'road' } : this.check(spec);
  }

  /** What was asked to be shown (the road may stand in for it after a failure). */
  get request(): BackgroundSpec {
    return this.spec;
  }

  /** The source shown, null while no canvas is attached. */
  get current(): FallbackSwitch | null {
    return this.source;
  }

  /** True when the picture only changes as time moves (the road); a video, webcam or canvas may change any frame. */
  get still(): boolean {
    return this.source === null || this.source.current instanceof RoadSceneSource;
  }

  /** Shows `spec` (a string is read as by backgroundFromUrl); a malformed one is reported and the road shown. */
  show(spec: unknown, road: RoadSize, paused: boolean): void {
    this.spec = this.check(spec);
    if (this.source === null) return;
    try {
      this.source.show(this.spec);
    } catch (error) {
      // whatever the source met on its way in: the road, said once, and the player runs on
      this.say(`The background could not be shown (${errorText(error)}). Showing the road scene instead.`);
      this.spec = { kind: 'road' };
      this.source.show(this.spec);
    }
    this.fitRoad(road);
    this.syncVideo(paused);
  }

  /** Creates the source on `renderer`'s canvas (attach). `onError`: a failure, after the road has replaced it. */
  attach(road: RoadSize, onError: (message: string) => void): void {
    this.source?.dispose();
    this.source = createBackground(this.spec, { onError, road });
  }

  /** Frees the source (the request is kept for the next attach). */
  release(): void {
    this.source?.dispose();
    this.source = null;
    this.lastTexture = null;
    this.lastReady = false;
  }

  /** Advances the source by `dt` seconds at the car's `speed`, m/s: once per frame. */
  update(renderer: WebGLRenderer, dt: number, speed: number): void {
    this.source?.update(renderer, dt, speed);
  }

  /**
   * Once a frame, after the source moved: while the road scene with its cars is shown, its nearest
   * car ahead in our lane is the glasses' scene traffic (the twin's only while split; see
   * Simulation.setSceneTraffic(): it sprays while the user's `trafficDistance` is 0, and a distance
   * the user sets wins). Another background, or the road without traffic: none. The road's
   * falling rain and spray follow the simulation's rain rate and crosswind. Allocates nothing.
   */
  feedScene(sim: Simulation, twin: Simulation | null): void {
    const source = this.source?.current;
    const road = source instanceof RoadSceneSource && source.showsTraffic ? source : null;
    const ahead = road !== null && Number.isFinite(road.travel) && nearestCarAhead(road.travel, this.carAhead);
    if (source instanceof RoadSceneSource) {
      // the rain that falls on the glass falls in the scene too, blown by the same crosswind
      source.rainRate = sim.params.rainRate;
      source.wind = sim.params.crosswind / 3.6;
    }
    const distance = ahead ? this.carAhead[0] : 0;
    sim.setSceneTraffic(distance, this.carAhead[1]);
    if (twin !== null) twin.setSceneTraffic(distance, this.carAhead[1]);
  }

  /** True when the texture to sample or its readiness changed since the last call. */
  changed(): boolean {
    const source = this.source;
    if (source === null || (source.texture === this.lastTexture && source.ready === this.lastReady)) return false;
    this.lastTexture = source.texture;
    this.lastReady = source.ready;
    return true;
  }

  /** Sizes the road scene's target (when the road is shown). */
  fitRoad(road: RoadSize): void {
    const current = this.source?.current;
    if (current instanceof RoadSceneSource) current.setSize(road.width, road.height);
  }

  /** After a context loss: the road is drawn again. */
  invalidate(): void {
    this.source?.invalidate();
  }

  /** A video behind the glass pauses with the simulation. */
  syncVideo(paused: boolean): void {
    const current = this.source?.current as { video?: unknown } | undefined;
    const video = current?.video;
    if (!(video instanceof HTMLVideoElement)) return;
    if (paused) video.pause();
    else if (video.paused) void video.play().catch(() => {});
  }

  /** `spec` if it can be tried; else the road scene, with a message. Never throws, whatever `spec` is. */
  private check(spec: unknown): BackgroundSpec {
    let problem: string | null;
    let request: unknown = null;
    try {
      request = typeof spec === 'string' ? backgroundFromUrl(spec) : plainSpec(spec);
      problem = request === null ? 'The background spec could not be read.' : (canvasProblem(request) ?? backgroundSpecProblem(request));
    } catch {
      // a Proxy's trap or a getter deeper in (an address's toString, a file's prototype) threw
      problem = 'The background spec could not be read.';
    }
    if (problem === null) return request as BackgroundSpec;
    this.say(`${problem} Showing the road scene instead.`);
    return { kind: 'road' };
  }
}

/**
 * What is wrong with the canvas of a canvas spec that backgroundSpecProblem() cannot see: a Proxy
 * (of a canvas or not) passes or throws at `instanceof`, and would throw later, in a frame, where
 * WebGL refuses it. The platform's own width getter tells a real canvas from anything else
 * without running a trap. Null for a real canvas or another kind.
 */
function canvasProblem(spec: unknown): string | null {
  const { kind, canvas } = spec as { kind?: unknown; canvas?: unknown };
  if (kind !== 'canvas' || canvas === undefined) return null;
  const brands = [typeof HTMLCanvasElement !== 'undefined' ? HTMLCanvasElement : null, typeof OffscreenCanvas !== 'undefined' ? OffscreenCanvas : null];
  for (const brand of brands) {
    const width = brand === null ? undefined : Object.getOwnPropertyDescriptor(brand.prototype, 'width')?.get;
    if (width === undefined) continue;
    try {
      width.call(canvas);
      return null;
    } catch {
      // not this kind of canvas
    }
  }
  return 'The canvas given is not a canvas element or OffscreenCanvas (it could not be read).';
}

/**
 * The fields of a spec copied into a plain object, each read once: a getter cannot answer one
 * thing to the check and another to the source, and one that throws (or a Proxy's trap) makes the
 * spec unreadable (null) instead of throwing. Anything that is not an object is returned as is.
 */
function plainSpec(spec: unknown): unknown {
  if (typeof spec !== 'object' || spec === null) return spec;
  try {
    const { kind, url, file, canvas, lighting } = spec as Record<string, unknown>;
    const copy: Record<string, unknown> = { kind };
    if (lighting !== undefined) copy.lighting = lighting;
    if (url !== undefined) copy.url = url;
    if (file !== undefined) copy.file = file;
    if (canvas !== undefined) copy.canvas = canvas;
    return copy;
  } catch {
    return null;
  }
}
