import { describe, expect, it } from 'vitest';
import {
  bendSine, DEG, GRAVITY, impactAcross, meanBendCosine, normalClosingSpeed, surfaceFrame, surfacePoint, tangentialGravity, normalForce,
  type GlassShape, type Vec3,
} from '../../src/sim';

const curved: GlassShape = { tilt: 45 * DEG, width: 1, height: 0.5, curvatureRadius: 5 };
const v3 = (): Vec3 => ({ x: 0, y: 0, z: 0 });
const dot = (a: Vec3, b: Vec3) => a.x * b.x + a.y * b.y + a.z * b.z;

describe('windshield surface', () => {
  it('(u, v) are arc lengths: |∂P/∂u| = |∂P/∂v| = 1 and they match the frame', () => {
    const h = 1e-6;
    const a = v3(), b = v3(), tu = v3(), tv = v3(), n = v3();
    for (const u of [-0.5, -0.2, 0, 0.3, 0.5]) {
      surfacePoint(curved, u - h, 0.2, a);
      surfacePoint(curved, u + h, 0.2, b);
      const du = { x: (b.x - a.x) / (2 * h), y: (b.y - a.y) / (2 * h), z: (b.z - a.z) / (2 * h) };
      surfaceFrame(curved, u, tu, tv, n);
      expect(Math.hypot(du.x, du.y, du.z)).toBeCloseTo(1, 6);
      expect(du.x).toBeCloseTo(tu.x, 6);
      expect(du.y).toBeCloseTo(tu.y, 6);
      expect(du.z).toBeCloseTo(tu.z, 6);
      expect(dot(tu, tv)).toBeCloseTo(0, 12);
      expect(dot(tu, n)).toBeCloseTo(0, 12);
      expect(dot(tv, n)).toBeCloseTo(0, 12);
      expect(Math.hypot(n.x, n.y, n.z)).toBeCloseTo(1, 12);
    }
  });

  it('is tilted 45° and bulges forward: the sides bend back towards the driver', () => {
    const top = surfacePoint(curved, 0, 0.5, v3());
    expect(Math.atan2(top.y, top.z) / DEG).toBeCloseTo(45, 9);
    const side = surfacePoint(curved, 0.5, 0, v3());
    expect(side.z).toBeGreaterThan(0); // behind the middle of the bottom edge
    expect(side.x).toBeCloseTo(5 * Math.sin(0.1), 12);
    const n = v3();
    surfaceFrame(curved, 0, v3(), v3(), n);
    expect(n.y).toBeGreaterThan(0);
    expect(n.z).toBeLessThan(0); // outward normal faces forward-up
  });

  it('tangential gravity is the projection of (0, −g, 0) on the local frame', () => {
    const tu = v3(), tv = v3(), n = v3();
    const out = { u: 0, v: 0 };
    for (const u of [-0.5, 0, 0.4]) {
      surfaceFrame(curved, u, tu, tv, n);
      tangentialGravity(curved, GRAVITY, u, out);
      expect(out.u).toBeCloseTo(-GRAVITY * tu.y, 12);
      expect(out.v).toBeCloseTo(-GRAVITY * tv.y, 12);
      // the normal force carries the rest
      expect(normalForce(curved, GRAVITY, 1, u, 0)).toBeCloseTo(GRAVITY * n.y, 12);
    }
    expect(out.u).toBeGreaterThan(0); // right of centre, gravity pulls further right (downhill)
  });

  it('bendSine, the integration’s sin φ, is Math.sin to 1e-13 over the widest bend (|φ| ≤ π/2)', () => {
    let worst = 0;
    for (let k = -2000; k <= 2000; k++) {
      const phi = (k / 2000) * (Math.PI / 2);
      worst = Math.max(worst, Math.abs(bendSine(phi) - Math.sin(phi)));
    }
    expect(worst).toBeLessThan(1e-13);
    expect(worst).toBeGreaterThan(0); // a series, not Math.sin itself
    expect(bendSine(0)).toBe(0);
    expect(bendSine(-0.3)).toBe(-bendSine(0.3));
    expect(bendSine(NaN)).toBeNaN();
  });

  it('rain closes on the bent glass at cos φ of the centreline speed; the glass catches the mean of cos φ', () => {
    // rain in the car frame (car towards −z): (0, −v_t, U); closing speed −rain · n(u)
    const n = v3();
    const U = 20;
    const vt = 6.49; // 2 mm
    for (const u of [0, 0.2, 0.5]) {
      surfaceFrame(curved, u, v3(), v3(), n);
      const closing = vt * n.y - U * n.z;
      expect(closing).toBeCloseTo(Math.cos(u / 5) * normalClosingSpeed(2, U, curved.tilt), 12);
    }
    // (2R_c/W) sin(W/2R_c): 10 sin 0.1 = 0.998334 at 5 m; (2/π) sin(π/2) = 0.636620 at W/π; 1 flat
    expect(meanBendCosine(curved)).toBeCloseTo(0.998334, 6);
    expect(meanBendCosine({ ...curved, curvatureRadius: 1 / Math.PI })).toBeCloseTo(0.63662, 5);
    expect(meanBendCosine({ ...curved, curvatureRadius: 0 })).toBe(1);
    // impacts across: x = 0, ½, 1 map to the edges and the middle; x = ¾ to R_c asin(½ sin(W/2R_c))
    const tight = { ...curved, curvatureRadius: 1 / Math.PI };
    expect(impactAcross(tight, 0)).toBeCloseTo(-0.5, 12);
    expect(impactAcross(tight, 0.5)).toBeCloseTo(0, 12);
    expect(impactAcross(tight, 1)).toBeCloseTo(0.5, 12);
    expect(impactAcross(tight, 0.75)).toBeCloseTo((1 / Math.PI) * (Math.PI / 6), 12); // asin ½ = π/6: u = 1/6 m
    expect(impactAcross({ ...curved, curvatureRadius: 0 }, 0.75)).toBeCloseTo(0.25, 12);
  });
});
