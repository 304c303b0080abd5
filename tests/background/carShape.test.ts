// The cars ahead read as cars, not boxes: a greenhouse narrower at the roof than the body, round
// wheels (carBody() in road/props.ts, measured from its vertices).
import { describe, expect, it } from 'vitest';
import { carBody, CAR_PARTS } from '../../src/background/road/props';

const geometry = carBody();
const position = geometry.getAttribute('position');
const vertices = Array.from({ length: position.count }, (_, i) => ({ x: position.getX(i), y: position.getY(i), z: position.getZ(i) }));

/** The widest |x| and the rearmost z of the vertices between heights `from` and `to`, m. */
function section(from: number, to: number): { halfWidth: number; rear: number } {
  const band = vertices.filter((v) => v.y >= from && v.y <= to);
  return { halfWidth: Math.max(...band.map((v) => Math.abs(v.x))), rear: Math.max(...band.map((v) => v.z)) };
}

describe('carBody', () => {
  const { body, cabin } = CAR_PARTS;
  const roof = cabin.y + cabin.height / 2;

  it('is narrower at the roof than at the body, by the greenhouse’s tumblehome', () => {
    const shoulders = section(body.y - 0.1, body.y + 0.1);
    const top = section(roof - 0.01, roof + 0.01);
    expect(top.halfWidth / shoulders.halfWidth).toBeGreaterThan(0.6);
    expect(top.halfWidth / shoulders.halfWidth).toBeLessThan(0.8);
  });

  it('stands on round wheels', () => {
    const { wheel } = CAR_PARTS;
    const outer = wheel.x + wheel.width / 2;
    const rim = vertices.filter((v) => Math.abs(Math.abs(v.x) - outer) < 1e-4 && Math.hypot(v.y - wheel.y, Math.abs(v.z) - wheel.z) < wheel.radius + 1e-4);
    const radii = rim.map((v) => Math.hypot(v.y - wheel.y, Math.abs(v.z) - wheel.z)).filter((r) => r > wheel.radius / 2);
    expect(new Set(radii.map((r) => r.toFixed(4))).size).toBe(1);
    expect(radii[0]).toBeCloseTo(wheel.radius, 4);
    const angles = new Set(rim.filter((v) => v.z > 0 && v.x > 0).map((v) => Math.atan2(v.y - wheel.y, v.z - wheel.z).toFixed(3)));
    expect(angles.size).toBeGreaterThanOrEqual(10);
  });
});
