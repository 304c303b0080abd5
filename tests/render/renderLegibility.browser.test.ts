// The drops read as water at any size (issue: the first impression): measured in the rendered image.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import { DataTexture, RGBAFormat, SRGBColorSpace, UnsignedByteType, type WebGLRenderer } from 'three';
import type { WindshieldRenderer } from '../../src/render';
import { defaultParams } from '../../src/sim/params';
import { capGeometry, type CapGeometry } from '../../src/sim/formulas/forces';
import { brightPicture, dropMask, lumaAt, renderDropMask, screenPixel } from '../helpers/picture';
import { addDrop, createRenderRig, disposeRenderRig, readCanvas, TextureBackground, type TestSim } from '../helpers/renderHelpers';

const W = 320;
const H = 180;

/** A bright overcast picture: sRGB 190–230 from the bottom up, a faint checker (8 levels) so the lens has something to show. */
const overcast = (): DataTexture => brightPicture({ from: 190, to: 230, checker: 8 });

/** Vertical red and blue stripes, `period` texels each: to count how a lens scales the picture (the car's interior is grey). */
function stripes(width = 4096, height = 8, period = 4): DataTexture {
  const data = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const k = 4 * (y * width + x);
      const red = Math.floor(x / period) % 2 === 0;
      data[k] = red ? 210 : 50;
      data[k + 1] = 60;
      data[k + 2] = red ? 50 : 210;
      data[k + 3] = 255;
    }
  }
  const texture = new DataTexture(data, width, height, RGBAFormat, UnsignedByteType);
  texture.colorSpace = SRGBColorSpace;
  texture.needsUpdate = true;
  return texture;
}

/** The covered pixels' count and second moments: the long axis over the short one. */
function shapeOf(mask: Uint8Array): { n: number; aspect: number; length: number } {
  let n = 0;
  let sx = 0;
  let sy = 0;
  for (let k = 0; k < mask.length; k++) if (mask[k]) (n++, (sx += k % W), (sy += Math.floor(k / W)));
  const cx = sx / n;
  const cy = sy / n;
  let xx = 0;
  let yy = 0;
  let xy = 0;
  for (let k = 0; k < mask.length; k++) {
    if (!mask[k]) continue;
    const dx = (k % W) - cx;
    const dy = Math.floor(k / W) - cy;
    xx += dx * dx;
    yy += dy * dy;
    xy += dx * dy;
  }
  const mean = (xx + yy) / (2 * n);
  const spread = Math.sqrt(((xx - yy) / (2 * n)) ** 2 + (xy / n) ** 2);
  return { n, aspect: Math.sqrt((mean + spread) / Math.max(mean - spread, 1e-9)), length: 4 * Math.sqrt(mean + spread) };
}

/** Screen position (px, origin bottom left) of surface point (u, v) on the test glass. */
const onScreen = (view: WindshieldRenderer, sim: TestSim, u: number, v: number): { x: number; y: number } => screenPixel(view, sim.glass, u, v, W, H);

describe('legible drops', () => {
  let renderer: WebGLRenderer;
  let sim: TestSim;
  let view: WindshieldRenderer;
  let background: TextureBackground;

  beforeEach(() => {
    ({ renderer, sim, view, background } = createRenderRig(W, H, { capacity: 512, picture: overcast(), options: { fov: 75, microDroplets: { url: null }, trail: { resolution: 256 } }, mist: false }));
  });
  afterEach(() => disposeRenderRig({ renderer, sim, view, background }));

  it('drops are brighter than the glass around them over a bright background (paper §4.3)', async () => {
    // at the sizes drops have in a full view (≤ ~3 px across): a lens gathers light from a wider
    // cone than the glass beside it. (A lens many pixels wide shows its dark rim of total internal
    // reflection, and can average darker.)
    for (const [fov, radius] of [
      [75, 0.0008], // the paper's view
      [30, 0.0012],
    ] as const) {
      sim.pool.clear();
      view.fov = fov;
      for (let i = 0; i < 60; i++) addDrop(sim.pool, -0.12 + 0.04 * (i % 7) + 0.01 * Math.sin(i), 0.19 + 0.018 * Math.floor(i / 7), radius);
      view.render(1 / 30);
      const picture = readCanvas(renderer);
      await page.screenshot({ element: renderer.domElement, path: `../../test-results/screenshots/legible-bright-${fov}.png` });
      const mask = renderDropMask(view, renderer);
      // the glass around the drops: pixels within 3 px of a drop but outside every drop
      let inside = 0;
      let insideCount = 0;
      let around = 0;
      let aroundCount = 0;
      for (let y = 3; y < H - 3; y++) {
        for (let x = 3; x < W - 3; x++) {
          const k = y * W + x;
          if (mask[k]) {
            inside += lumaAt(picture, k);
            insideCount++;
            continue;
          }
          let near = false;
          for (let dy = -3; dy <= 3 && !near; dy++) for (let dx = -3; dx <= 3 && !near; dx++) near = mask[k + dy * W + dx] === 1;
          if (near) {
            around += lumaAt(picture, k);
            aroundCount++;
          }
        }
      }
      expect(insideCount, `fov ${fov}`).toBeGreaterThan(20);
      expect(inside / insideCount, `fov ${fov}`).toBeGreaterThan(around / aroundCount);
    }
  });

  it('a drop a few pixels wide is a soft bright point, not a dark ring', () => {
    view.fov = 12; // a 1.6 mm drop is ~2.6 px across, as the median drop is at 1280×720 in the paper's view
    const at = (i: number): [number, number] => [-0.08 + 0.04 * (i % 5), 0.225 + 0.015 * Math.floor(i / 5)];
    for (let i = 0; i < 20; i++) addDrop(sim.pool, ...at(i), 0.0008);
    view.render(1 / 30);
    const wet = readCanvas(renderer);
    sim.pool.clear();
    view.render(1 / 30);
    const dry = readCanvas(renderer);
    // per drop: its darkest pixel within 2 px of its centre against the dry glass there, and its brightest
    let darkest = 0;
    let brightest = 0;
    for (let i = 0; i < 20; i++) {
      const { x, y } = onScreen(view, sim, ...at(i));
      let low = Infinity;
      let high = -Infinity;
      for (let dy = -2; dy <= 2; dy++) {
        for (let dx = -2; dx <= 2; dx++) {
          const k = (Math.round(y) + dy) * W + Math.round(x) + dx;
          const change = (lumaAt(wet, k) - lumaAt(dry, k)) / lumaAt(dry, k);
          low = Math.min(low, change);
          high = Math.max(high, change);
        }
      }
      darkest = Math.min(darkest, low);
      brightest += high / 20;
    }
    // a ring of total internal reflection takes a pixel well towards the interior's black
    expect(darkest).toBeGreaterThan(-0.15);
    expect(brightest).toBeGreaterThan(0.03); // a bright point
  });

  it('elongation grows with speed in the rendered image', () => {
    view.fov = 12;
    const { stretchPerSpeed, maxStretch } = defaultParams();
    const aspects: number[] = [];
    for (const speed of [0, 0.6, 1.5]) {
      sim.pool.clear();
      addDrop(sim.pool, 0, 0.25, 0.0015, 0, speed, Math.min(1 + stretchPerSpeed * speed, maxStretch));
      const mask = renderDropMask(view, renderer);
      const { n, aspect } = shapeOf(mask);
      aspects.push(aspect);
      expect(n).toBeGreaterThan(30);
    }
    expect(aspects[0]).toBeLessThan(1.35); // at rest: round (the glass's slope foreshortens a little)
    expect(aspects[1]).toBeGreaterThan(aspects[0] * 1.2);
    expect(aspects[2]).toBeGreaterThan(aspects[1] * 1.2);
  });

  it('pearling outlines: a corner and a cusp point the rear of a running drop, its front stays round', () => {
    view.fov = 5;
    const outline: { front: number; length: number; taper: number }[] = [];
    for (const shape of [0, 1, 2]) {
      sim.pool.clear();
      const i = addDrop(sim.pool, 0, 0.25, 0.0015, 0, 0.6, 1.3); // climbing: its rear is below it on screen
      sim.pool.shape[i] = shape;
      const mask = renderDropMask(view, renderer);
      const widths = new Int32Array(H);
      for (let k = 0; k < mask.length; k++) widths[Math.floor(k / W)] += mask[k];
      let bottom = H;
      let top = -1;
      for (let y = 0; y < H; y++) if (widths[y] > 0) (bottom = Math.min(bottom, y), (top = y));
      const length = top - bottom + 1;
      // the width an eighth of the length above the rear end, over the widest row: a pointed rear is narrow there
      const taper = widths[bottom + Math.round(length / 8)] / Math.max(...widths);
      outline.push({ front: top, length, taper });
    }
    const [rounded, corner, cusp] = outline;
    console.log(`outline length / taper: rounded ${rounded.length} px / ${rounded.taper.toFixed(2)}, corner ${corner.length} / ${corner.taper.toFixed(2)}, cusp ${cusp.length} / ${cusp.taper.toFixed(2)}`);
    expect(rounded.length).toBeGreaterThan(14);
    // the front is the rounded drop's (the tip grows behind)
    expect(Math.abs(corner.front - rounded.front)).toBeLessThanOrEqual(1);
    expect(Math.abs(cusp.front - rounded.front)).toBeLessThanOrEqual(1);
    // the rear reaches further: a corner's tip √2 rear semi-axes behind the centre, a cusp's 2.9
    expect(corner.length).toBeGreaterThan(rounded.length * 1.1);
    expect(cusp.length).toBeGreaterThan(corner.length * 1.2);
    // and narrows to a point
    expect(corner.taper).toBeLessThan(rounded.taper);
    expect(cusp.taper).toBeLessThan(rounded.taper * 0.7);
  });

  it('a cusp narrows smoothly into its tail: no ridge along its axis (test-results/screenshots/cusp-tail.png)', async () => {
    view.fov = 5;
    sim.pool.clear();
    const i = addDrop(sim.pool, 0, 0.25, 0.0015, 0, 0.6, 1.3); // climbing: its tail below it on screen
    sim.pool.shape[i] = 2;
    view.settings.debugView = 'drops';
    view.render(0);
    const pixels = readCanvas(renderer);
    view.settings.debugView = 'none';
    view.render(0);
    await page.screenshot({ element: renderer.domElement, path: '../../test-results/screenshots/cusp-tail.png' });
    const mask = dropMask(pixels);
    const rows: number[] = [];
    for (let y = 0; y < H; y++) if (mask.subarray(y * W, (y + 1) * W).some((m) => m)) rows.push(y);
    const [bottom, top] = [rows[0], rows[rows.length - 1]];
    // the tail's rows (the lower third of the outline), wide enough to see a crest: how much of
    // the across-normal's (R, ½ + ½ n_u) change across a row happens between two neighbours
    const jumps: number[] = [];
    for (let y = bottom + 2; y < bottom + (top - bottom) / 3; y++) {
      const across: number[] = [];
      for (let x = 0; x < W; x++) if (mask[y * W + x]) across.push(pixels[4 * (y * W + x)]);
      if (across.length < 6) continue;
      const inner = across.slice(1, -1); // the antialiased edge pixels left out
      let jump = 0;
      for (let k = 1; k < inner.length; k++) jump = Math.max(jump, Math.abs(inner[k] - inner[k - 1]));
      jumps.push(jump / Math.max(Math.max(...inner) - Math.min(...inner), 1));
    }
    const worst = Math.max(...jumps);
    console.log(`tail rows ${jumps.length}: largest share of the across-normal's change between neighbours ${worst.toFixed(2)}`);
    expect(jumps.length).toBeGreaterThan(3);
    // a ridge turns the normal from one side to the other between two pixels (a share near 1)
    expect(worst).toBeLessThan(0.5);
  });

  it('a pinned merged drop is drawn as its oval, along its axis', () => {
    view.fov = 5;
    const a2 = 0.3;
    /** The footprint's width across the screen (along u), px, with the oval's long axis at `axis` from +u. */
    const width = (axis: number | null): number => {
      sim.pool.clear();
      const i = addDrop(sim.pool, 0, 0.25, 0.0015); // at rest, pinned
      if (axis !== null) {
        sim.pool.peanut[i] = a2;
        sim.pool.peanutAxis[i] = axis;
      }
      const mask = renderDropMask(view, renderer);
      const columns = new Set<number>();
      for (let k = 0; k < mask.length; k++) if (mask[k]) columns.add(k % W);
      return columns.size;
    };
    const [round, along, across] = [width(null), width(0), width(Math.PI / 2)];
    console.log(`footprint width across the screen: round ${round} px, oval along u ${along} px, across ${across} px (a₂ ${a2}: ${(1 + a2).toFixed(2)} and ${(1 - a2).toFixed(2)} × round)`);
    expect(along / round).toBeGreaterThan((1 + a2) * 0.9);
    expect(along / round).toBeLessThan((1 + a2) * 1.1);
    expect(across / round).toBeGreaterThan((1 - a2) * 0.85);
    expect(across / round).toBeLessThan((1 - a2) * 1.15);
  });

  it('a flat cap on untreated glass: a smaller rim and a weaker lens than a hemisphere of its volume', () => {
    view.fov = 3; // one 8 µL drop, ~30 px across
    view.setBackground(new TextureBackground(stripes(), 16 / 9));
    background.dispose();
    const volume = 8e-9;
    const hemisphere = Math.cbrt((3 * volume) / (2 * Math.PI));
    const { advancingAngle, recedingAngle } = { advancingAngle: 40, recedingAngle: 8 }; // PARAM presets: untreated glass
    const cap: CapGeometry = capGeometry(volume, (((advancingAngle + recedingAngle) / 2) * Math.PI) / 180, { contactRadius: 0, footprintRadius: 0, height: 0, frontalArea: 0 });
    const measure = (radius: number, height: number): { rim: number; power: number } => {
      sim.pool.clear();
      const i = addDrop(sim.pool, 0, 0.25, radius);
      sim.pool.height[i] = height;
      view.render(1 / 30);
      const wet = readCanvas(renderer);
      const mask = renderDropMask(view, renderer);
      sim.pool.clear();
      view.render(1 / 30);
      const dry = readCanvas(renderer);
      // rim: drop pixels that show the car's grey interior (total internal reflection), not the
      // coloured stripes outside
      let covered = 0;
      let dark = 0;
      for (let k = 0; k < mask.length; k++) {
        if (!mask[k]) continue;
        covered++;
        const chroma = Math.max(wet[4 * k], wet[4 * k + 1], wet[4 * k + 2]) - Math.min(wet[4 * k], wet[4 * k + 1], wet[4 * k + 2]);
        if (chroma < 40) dark++;
      }
      // lens power |1 − m|: stripe edges per pixel along the drop's middle row, inside its central
      // half, against the same row of the dry glass (m < 0 for an inverted image: a strong lens)
      const { x, y } = onScreen(view, sim, 0, 0.25);
      const row = Math.round(y);
      const half = Math.round(0.5 * Math.sqrt(covered / Math.PI));
      const edges = (p: Uint8Array): number => {
        let n = 0;
        for (let px = Math.round(x) - half; px < Math.round(x) + half; px++) {
          const k = 4 * (row * W + px);
          if (p[k] > p[k + 2] !== p[k + 4] > p[k + 6]) n++;
        }
        return n;
      };
      const m = edges(dry) / Math.max(edges(wet), 0.5); // fewer edges: magnified
        return { rim: dark / covered, power: Math.abs(1 - m) };
    };
    const round = measure(hemisphere, hemisphere);
    const flat = measure(cap.footprintRadius, cap.height);
    expect(round.rim).toBeGreaterThan(0.1); // the hemisphere's ring of total internal reflection
    expect(flat.rim).toBeLessThan(0.5 * round.rim);
    expect(flat.power).toBeLessThan(round.power);
  });

  it('the wiper blade and arm have antialiased edges (blended pixels, not one step)', () => {
    sim.wiper.angle = Math.PI / 3; // across the middle of the glass
    view.render(1 / 30);
    const withWiper = readCanvas(renderer);
    const outer = sim.wiper.outerRadius;
    sim.wiper.outerRadius = sim.wiper.innerRadius; // no blade drawn
    view.render(1 / 30);
    const without = readCanvas(renderer);
    sim.wiper.outerRadius = outer;
    // the wiper's footprint, and its edge: footprint pixels beside a pixel it leaves untouched
    const changed = new Uint8Array(W * H);
    let darkest = 255;
    for (let k = 0; k < changed.length; k++) {
      if (Math.abs(lumaAt(withWiper, k) - lumaAt(without, k)) > 4) {
        changed[k] = 1;
        darkest = Math.min(darkest, lumaAt(withWiper, k));
      }
    }
    let edge = 0;
    let blended = 0;
    for (let y = 1; y < H - 1; y++) {
      for (let x = 1; x < W - 1; x++) {
        const k = y * W + x;
        if (!changed[k] || (changed[k - 1] && changed[k + 1] && changed[k - W] && changed[k + W])) continue;
        edge++;
        // how far from the glass towards the blade's own dark colour
        const t = (lumaAt(without, k) - lumaAt(withWiper, k)) / Math.max(lumaAt(without, k) - darkest, 1);
        if (t < 0.7) blended++;
      }
    }
    expect(edge).toBeGreaterThan(100);
    expect(blended / edge).toBeGreaterThan(0.3);
  });

  it('a drop the wiper carries is no skewer: its water is drawn in the bead along the blade, not as a stretched lens', () => {
    view.fov = 12;
    const { maxStretch } = defaultParams();
    addDrop(sim.pool, 0, 0.25, 0.0015);
    const still = shapeOf(renderDropMask(view, renderer));
    sim.pool.clear();
    const i = addDrop(sim.pool, 0, 0.25, 0.0015, 0.8, 0.6, maxStretch); // at the blade's speed: stretch at its cap
    sim.pool.wiped[i] = 1;
    const carried = shapeOf(renderDropMask(view, renderer));
    expect(still.n).toBeGreaterThan(30);
    expect(carried.n).toBe(0); // (tests/render/renderDetail.browser.test.ts measures the bead)
    expect(view.wiper.carriedVolume).toBeCloseTo(sim.pool.volume[i], 15);
  });

  it('a drop against daylight has a dark outline and a bright core (the interior reflected at its rim is dark)', () => {
    // big coated drops (contact radius 2.5 mm) close up: tens of pixels across
    view.fov = 5;
    const spots: [number, number][] = [
      [-0.012, 0.238],
      [0.012, 0.238],
      [-0.012, 0.262],
      [0.012, 0.262],
    ];
    const radius = 0.0025;
    // a dull day, the road's levels (sRGB 80–120): the old fixed headliner (linear 0.16) outshone it
    background.texture.dispose();
    background = new TextureBackground(brightPicture({ from: 80, to: 120, checker: 8 }), 16 / 9);
    view.setBackground(background);
    for (const [u, v] of spots) addDrop(sim.pool, u, v, radius);
    view.render(1 / 30);
    const picture = readCanvas(renderer);
    let ringDarker = 0;
    const seen: string[] = [];
    for (const [u, v] of spots) {
      const c = onScreen(view, sim, u, v);
      const r = Math.hypot(onScreen(view, sim, u + radius, v).x - c.x, onScreen(view, sim, u, v + radius).y - c.y) / Math.SQRT2;
      let ring = 0;
      let ringN = 0;
      let core = 0;
      let coreN = 0;
      let around = 0;
      let aroundN = 0;
      for (let y = Math.floor(c.y - 2 * r); y <= c.y + 2 * r; y++) {
        for (let x = Math.floor(c.x - 2 * r); x <= c.x + 2 * r; x++) {
          if (x < 0 || y < 0 || x >= W || y >= H) continue;
          const d = Math.hypot(x + 0.5 - c.x, y + 0.5 - c.y) / r;
          const l = lumaAt(picture, y * W + x);
          if (d > 0.75 && d < 0.95) (ring += l), ringN++;
          else if (d < 0.4) (core += l), coreN++;
          else if (d > 1.3 && d < 1.8) (around += l), aroundN++;
        }
      }
      ring /= ringN;
      core /= coreN;
      around /= aroundN;
      seen.push(`r ${r.toFixed(1)} px: ring ${ring.toFixed(0)}, core ${core.toFixed(0)}, around ${around.toFixed(0)}`);
      expect(r).toBeGreaterThan(8);
      // the band of total internal reflection shows the car's interior, a few per cent of the
      // scene's light: under 0.6 of the glass around (the fixed interior of f7b7754: 0.82)
      if (ring < 0.6 * around) ringDarker++;
      expect(core).toBeGreaterThan(ring + 10);
    }
    console.log(seen.join('; '));
    // every drop's (the look review at f7b7754, on the road at 5–10 px: darker in 0 % of day drops)
    expect(ringDarker).toBe(spots.length);
  });

  it('pinned flat caps have irregular footprints; pinned hemispheres stay round', () => {
    view.fov = 6;
    const spots: [number, number][] = [];
    for (let i = 0; i < 6; i++) spots.push([-0.025 + 0.01 * i, 0.25]);
    const aspects = (eta: number): number[] => {
      sim.pool.clear();
      for (const [u, v] of spots) {
        const i = addDrop(sim.pool, u, v, 0.0018);
        sim.pool.height[i] = eta * 0.0018;
        sim.pool.pinned[i] = 1;
      }
      view.render(0);
      const mask = renderDropMask(view, renderer);
      return spots.map(([u, v]) => {
        const c = onScreen(view, sim, u, v);
        const half = 12;
        let n = 0;
        let xx = 0;
        let yy = 0;
        let xy = 0;
        let sx = 0;
        let sy = 0;
        for (let y = Math.round(c.y) - half; y <= Math.round(c.y) + half; y++) {
          for (let x = Math.round(c.x) - half; x <= Math.round(c.x) + half; x++) {
            if (!mask[y * W + x]) continue;
            n++;
            sx += x;
            sy += y;
            xx += x * x;
            yy += y * y;
            xy += x * y;
          }
        }
        const mx = sx / n;
        const my = sy / n;
        const vx = xx / n - mx * mx;
        const vy = yy / n - my * my;
        const cxy = xy / n - mx * my;
        const mean = (vx + vy) / 2;
        const spread = Math.sqrt(((vx - vy) / 2) ** 2 + cxy ** 2);
        expect(n, 'a drop of tens of pixels').toBeGreaterThan(60);
        return Math.sqrt((mean + spread) / (mean - spread));
      });
    };
    const flat = aspects(0.2);
    const round = aspects(1);
    console.log(`footprint aspect, pinned flat caps: ${flat.map((a) => a.toFixed(3)).join(', ')}; pinned hemispheres: ${round.map((a) => a.toFixed(3)).join(', ')}`);
    // the second harmonic of a flat cap's contact line (a₂ 4–10 %) makes its footprint an oval,
    // each its own (the screen's slant stretches all alike by a few per cent: hence the hemispheres')
    const roundest = Math.max(...round);
    expect(roundest).toBeLessThan(1.08);
    expect(Math.max(...flat)).toBeGreaterThan(roundest + 0.04);
    expect(flat.filter((a) => a > roundest + 0.02).length).toBeGreaterThanOrEqual(3);
  });
});
