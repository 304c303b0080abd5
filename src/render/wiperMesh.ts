import { BufferGeometry, CustomBlending, DoubleSide, Float32BufferAttribute, GLSL3, Mesh, OneFactor, OneMinusSrcAlphaFactor, ShaderMaterial, SrcAlphaFactor, Vector3, Vector4 } from 'three';
import type { DropPool } from '../sim/state/pool';
import type { LensUniforms } from './composite';
import type { GlassUniforms } from './glassUniforms';
import { resolveIncludes } from './shaderIncludes';
import type { WiperView } from './types';
import vertexShader from './wiper.vert?raw';
import fragmentShader from './wiper.frag?raw';
import ridgeVertexShader from './wiperRidge.vert?raw';
import ridgeFragmentShader from './wiperRidge.frag?raw';

const SEGMENTS = 24; // along the arm and blade, so they follow the glass's curve
/** Points along the blade where the bead's width is set (about 8 mm apart on a 0.5 m blade). */
export const RIDGE_BINS = 64;
/** Half-width of the rubber (wiper.vert's HALF_WIDTH[2]), m: the bead leans on its edge. */
const RUBBER_HALF_WIDTH = 0.0035;
/**
 * How far along the blade the water of one carried drop spreads in the bead (a Gaussian's σ), m:
 * the water pressed against the rubber runs along its edge into one continuous bead, which still
 * bulges where a large drop joined it.
 */
const RIDGE_SPREAD = 0.015;
/** A bead thinner than this is not drawn, m. */
const RIDGE_MIN_WIDTH = 2e-5;

/**
 * The wiper arm and blade, drawn over the glass at `sim.wiper.angle`. The geometry is built once in
 * the blade's own frame (radial fraction, lateral offset, part); the vertex shader turns it about
 * the pivot and lays it on the glass, so a moving blade uploads nothing but two uniforms.
 */
export class WiperMesh {
  /** The arm and blade; the bead of water ahead of the blade (`ridge`) is its child. */
  readonly mesh: Mesh;
  /**
   * The water the blade has collected this stroke: a bead along the rubber's leading edge, a
   * cylindrical cap whose cross-section at each point along the blade holds the volume of the
   * carried drops there (spread by RIDGE_SPREAD), refracting like a drop. The drops the blade
   * carries are drawn only as this bead (DropBuffer leaves them out); where the simulation drops
   * them (a reversal, a stop, off the blade's ends) they are drops again and the bead is gone.
   */
  readonly ridge: Mesh;
  private readonly geometry = new BufferGeometry();
  private readonly material: ShaderMaterial;
  private readonly ridgeGeometry = new BufferGeometry();
  private readonly ridgeMaterial: ShaderMaterial;
  private readonly uWiper = { value: new Vector4() };
  private readonly uWiperAngle = { value: 0 };
  /** rad the blade turned during the exposure (signed; 0: sharp). */
  private readonly uWiperSmear = { value: 0 };
  /** The bead's contact half-width at each of RIDGE_BINS points along the blade, m. */
  private readonly uRidge = { value: new Float32Array(RIDGE_BINS) };
  /** (leading side ±1, η = cap height over half-width, rubber half-width m). */
  private readonly uRidgeShape = { value: new Vector3(1, 1, RUBBER_HALF_WIDTH) };
  /** Carried volume per length of blade at each point, m³/m. */
  private readonly volumePerLength = new Float64Array(RIDGE_BINS);
  /** Gaussian weights of RIDGE_SPREAD in bins, for the bin length they were made for. */
  private readonly spread = new Float64Array(RIDGE_BINS);
  private spreadBins = 0;
  private spreadBinLength = NaN;
  /** [0] = the water the blade carries, m³ (a typed array: no boxed float per frame). */
  private readonly carried = new Float64Array(1);

  constructor(glass: GlassUniforms, fritSolid: { value: number }, lens: LensUniforms, pixelAngle: { value: number }) {
    const positions: number[] = [];
    const index: number[] = [];
    // drawn back to front as seen from inside the car: arm (farthest out), frame, rubber
    for (let part = 0; part < 3; part++) {
      const first = positions.length / 3;
      for (let i = 0; i <= SEGMENTS; i++) {
        const f = i / SEGMENTS;
        positions.push(f, -1, part, f, 1, part);
      }
      for (let i = 0; i < SEGMENTS; i++) {
        const a = first + 2 * i;
        index.push(a, a + 2, a + 1, a + 1, a + 2, a + 3);
      }
    }
    this.geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
    this.geometry.setIndex(index);
    this.material = new ShaderMaterial({
      name: 'Wiper',
      glslVersion: GLSL3,
      vertexShader: resolveIncludes(vertexShader, 'wiper.vert'),
      fragmentShader: resolveIncludes(fragmentShader, 'wiper.frag'),
      uniforms: {
        uGlassShape: glass.uGlassShape,
        uGlassSize: glass.uGlassSize,
        uWiper: this.uWiper,
        uWiperAngle: this.uWiperAngle,
        uWiperSmear: this.uWiperSmear,
        uFritSolid: fritSolid,
      },
      side: DoubleSide,
      // over the glass by the edge coverage (sRGB values blended: the 1-pixel fringe only); three
      // turns NormalBlending off on opaque materials, so the factors are given here
      blending: CustomBlending,
      blendSrc: SrcAlphaFactor,
      blendDst: OneMinusSrcAlphaFactor,
      blendSrcAlpha: OneFactor,
      blendDstAlpha: OneMinusSrcAlphaFactor,
      depthTest: false,
      depthWrite: false,
    });
    this.mesh = new Mesh(this.geometry, this.material);
    this.mesh.frustumCulled = false;
    this.mesh.matrixAutoUpdate = false;
    this.mesh.renderOrder = 2; // after the glass and the drops

    const ridgePositions: number[] = [];
    const ridgeIndex: number[] = [];
    for (let i = 0; i < RIDGE_BINS; i++) {
      const f = i / (RIDGE_BINS - 1);
      ridgePositions.push(f, -1, 0, f, 1, 0);
      if (i > 0) ridgeIndex.push(2 * i - 2, 2 * i, 2 * i - 1, 2 * i - 1, 2 * i, 2 * i + 1);
    }
    this.ridgeGeometry.setAttribute('position', new Float32BufferAttribute(ridgePositions, 3));
    this.ridgeGeometry.setIndex(ridgeIndex);
    this.ridgeMaterial = new ShaderMaterial({
      name: 'WiperRidge',
      glslVersion: GLSL3,
      defines: { RIDGE_BINS },
      vertexShader: resolveIncludes(ridgeVertexShader, 'wiperRidge.vert'),
      fragmentShader: resolveIncludes(ridgeFragmentShader, 'wiperRidge.frag'),
      uniforms: {
        ...lens,
        uWiper: this.uWiper,
        uWiperAngle: this.uWiperAngle,
        uRidge: this.uRidge,
        uRidgeShape: this.uRidgeShape,
        uPixelAngle: pixelAngle,
      },
      side: DoubleSide,
      blending: CustomBlending,
      blendSrc: SrcAlphaFactor,
      blendDst: OneMinusSrcAlphaFactor,
      blendSrcAlpha: OneFactor,
      blendDstAlpha: OneMinusSrcAlphaFactor,
      depthTest: false,
      depthWrite: false,
    });
    this.ridge = new Mesh(this.ridgeGeometry, this.ridgeMaterial);
    this.ridge.frustumCulled = false;
    this.ridge.matrixAutoUpdate = false;
    // the water lies on the glass, between the eye and the blade lifted off it
    this.ridge.renderOrder = 3;
    this.ridge.visible = false;
    this.mesh.add(this.ridge);
  }

  /** The water in the bead at the last update(), m³. */
  get carriedVolume(): number {
    return this.carried[0];
  }

  /**
   * Follows the blade, and shapes the bead from the drops of `pool` it carries. `smear`: the angle
   * the blade turned during the exposure, rad (its motion blur; 0 draws it sharp).
   */
  update(wiper: WiperView, pool?: DropPool, smear = 0): void {
    this.uWiper.value.set(wiper.pivotU, wiper.pivotV, wiper.innerRadius, wiper.outerRadius);
    this.uWiperAngle.value = wiper.angle;
    const turned = Number.isFinite(smear) ? smear : 0;
    if (this.uWiperSmear.value !== turned) this.uWiperSmear.value = turned;
    this.mesh.visible = wiper.outerRadius > wiper.innerRadius;
    this.ridge.visible = this.mesh.visible && pool !== undefined && this.shapeRidge(wiper, pool);
  }

  /** Fills uRidge from the carried drops; false when the blade carries none. */
  private shapeRidge(wiper: WiperView, pool: DropPool): boolean {
    const lambda = this.volumePerLength;
    lambda.fill(0);
    const length = wiper.outerRadius - wiper.innerRadius;
    const binLength = length / (RIDGE_BINS - 1);
    const ca = Math.cos(wiper.angle);
    const sa = Math.sin(wiper.angle);
    const { posU, posV, volume, radius, height, wiped } = pool;
    let total = 0;
    let ahead = 0; // volume-weighted lateral offset: the side the blade pushes towards
    let eta = 0;
    for (let i = 0, n = pool.count; i < n; i++) {
      if (wiped[i] !== 1) continue;
      const du = posU[i] - wiper.pivotU;
      const dv = posV[i] - wiper.pivotV;
      const f = (ca * du + sa * dv - wiper.innerRadius) / length;
      const bin = Math.min(RIDGE_BINS - 1, Math.max(0, Math.round(f * (RIDGE_BINS - 1))));
      const v = volume[i];
      lambda[bin] += v / binLength;
      total += v;
      ahead += v * (ca * dv - sa * du);
      eta += v * (height[i] > 0 && radius[i] > 0 ? Math.min(height[i] / radius[i], 1) : 1);
    }
    this.carried[0] = total;
    if (!(total > 0) || !(binLength > 0)) return false;
    this.makeSpread(binLength);
    // cross-section of a cylindrical cap of half-width w and height ηw: w² (θ − sin θ cos θ) / sin² θ,
    // θ = 2 atan η its contact angle (π/2 for a half cylinder)
    const capEta = Math.min(Math.max(eta / total, 0.05), 1);
    const theta = 2 * Math.atan(capEta);
    const sin = Math.sin(theta);
    const areaPerWidth2 = (theta - sin * Math.cos(theta)) / (sin * sin);
    const width = this.uRidge.value;
    const w = this.spread;
    const reach = this.spreadBins;
    for (let b = 0; b < RIDGE_BINS; b++) {
      let sum = 0;
      const from = Math.max(0, b - reach);
      const to = Math.min(RIDGE_BINS - 1, b + reach);
      for (let k = from; k <= to; k++) sum += w[Math.abs(k - b)] * lambda[k];
      const half = Math.sqrt(sum / areaPerWidth2);
      width[b] = half >= RIDGE_MIN_WIDTH ? half : 0;
    }
    this.uRidgeShape.value.set(ahead >= 0 ? 1 : -1, capEta, RUBBER_HALF_WIDTH);
    return true;
  }

  /** The normalised Gaussian of RIDGE_SPREAD over bins of `binLength`, made again only when that changes. */
  private makeSpread(binLength: number): void {
    if (binLength === this.spreadBinLength) return;
    this.spreadBinLength = binLength;
    const sigma = RIDGE_SPREAD / binLength;
    const reach = Math.min(RIDGE_BINS - 1, Math.ceil(3 * sigma));
    let norm = 0;
    for (let k = 0; k <= reach; k++) {
      this.spread[k] = Math.exp((-0.5 * k * k) / (sigma * sigma));
      norm += k === 0 ? this.spread[k] : 2 * this.spread[k];
    }
    for (let k = 0; k <= reach; k++) this.spread[k] /= norm;
    this.spreadBins = reach;
  }

  dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
    this.ridgeGeometry.dispose();
    this.ridgeMaterial.dispose();
  }
}
