// The scene's pure geometry: the low-poly props, their baking into rows, the hills and the
// carriageway's strips. Nothing here touches a renderer.
import {
  BoxGeometry,
  BufferGeometry,
  Color,
  ConeGeometry,
  CylinderGeometry,
  IcosahedronGeometry,
  Float32BufferAttribute,
  type Matrix4,
  Vector3,
} from 'three';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';
import { ASPHALT_LEFT, ASPHALT_RIGHT, CAR_DRIFT, CARS, EYE_X, TAIL_LAMP } from './layout';

/** Gives every vertex of `geometry` one colour (for merged, vertex-coloured low-poly models). */
export function paint(geometry: BufferGeometry, hex: string): BufferGeometry {
  const colour = new Color(hex);
  const count = geometry.getAttribute('position').count;
  const colours = new Float32Array(count * 3);
  for (let i = 0; i < count; i++) colour.toArray(colours, i * 3);
  geometry.setAttribute('color', new Float32BufferAttribute(colours, 3));
  return geometry;
}

/**
 * Merges parts (each disposed) into one non-indexed geometry for flat shading: zero-area triangles
 * (a cone's tip) dropped, every vertex given its triangle's normal.
 */
export function merge(parts: BufferGeometry[]): BufferGeometry {
  // polyhedra are non-indexed, boxes and cones indexed: merge them all as triangle soup
  const soups = parts.map((part) => (part.index === null ? part : part.toNonIndexed()));
  // positions and colours only: the normals are the faces' (below), and nothing reads uvs
  for (const soup of soups) {
    soup.deleteAttribute('normal');
    soup.deleteAttribute('uv');
  }
  const merged = mergeGeometries(soups, false);
  for (const part of new Set([...parts, ...soups])) part.dispose();
  if (merged === null) throw new Error('roadScene: could not merge geometries');
  const flat = withoutDegenerateTriangles(merged);
  flat.computeVertexNormals(); // non-indexed: the face normals
  return flat;
}

/** A copy of non-indexed `geometry` (disposed) without its zero-area triangles. */
export function withoutDegenerateTriangles(geometry: BufferGeometry): BufferGeometry {
  const position = geometry.getAttribute('position');
  const keep: number[] = [];
  const a = new Vector3();
  const b = new Vector3();
  const c = new Vector3();
  for (let t = 0; t < position.count / 3; t++) {
    a.fromBufferAttribute(position, 3 * t);
    b.fromBufferAttribute(position, 3 * t + 1).sub(a);
    c.fromBufferAttribute(position, 3 * t + 2).sub(a);
    if (b.cross(c).lengthSq() > 1e-12) keep.push(t);
  }
  const result = new BufferGeometry();
  for (const name of Object.keys(geometry.attributes)) {
    const source = geometry.getAttribute(name);
    const size = source.itemSize;
    const array = new Float32Array(keep.length * 3 * size);
    keep.forEach((t, i) => {
      for (let k = 0; k < 3 * size; k++) array[i * 3 * size + k] = source.array[3 * t * size + k];
    });
    result.setAttribute(name, new Float32BufferAttribute(array, size));
  }
  geometry.dispose();
  return result;
}

/**
 * Copies of non-indexed `geometry` (position, normal, colour) placed by `transforms` (rotation and
 * uniform scale), their colours times `tints`, as one static geometry.
 */
export function bake(geometry: BufferGeometry, transforms: Matrix4[], tints: number[]): BufferGeometry {
  const position = geometry.getAttribute('position');
  const normal = geometry.getAttribute('normal');
  const colour = geometry.getAttribute('color');
  const n = position.count;
  const positions = new Float32Array(transforms.length * n * 3);
  const normals = new Float32Array(transforms.length * n * 3);
  const colours = new Float32Array(transforms.length * n * 3);
  const vertex = new Vector3();
  transforms.forEach((matrix, copy) => {
    for (let i = 0; i < n; i++) {
      const k = (copy * n + i) * 3;
      vertex.fromBufferAttribute(position, i).applyMatrix4(matrix).toArray(positions, k);
      vertex.fromBufferAttribute(normal, i).transformDirection(matrix).toArray(normals, k);
      for (let c = 0; c < 3; c++) colours[k + c] = colour.array[i * 3 + c] * tints[copy];
    }
  });
  const baked = new BufferGeometry();
  baked.setAttribute('position', new Float32BufferAttribute(positions, 3));
  baked.setAttribute('normal', new Float32BufferAttribute(normals, 3));
  baked.setAttribute('color', new Float32BufferAttribute(colours, 3));
  return baked;
}

export function box(w: number, h: number, d: number, x: number, y: number, z: number, hex: string) {
  return paint(new BoxGeometry(w, h, d).translate(x, y, z), hex);
}

/**
 * ConeGeometry(radius, height, segments) with its base as a fan from one corner (segments − 2
 * triangles) instead of from the centre (segments): the same polygon, fewer triangles, and the
 * bases of a tree's tiers are seen edge-on, as thin slivers whose every pixel SwiftShader's MSAA
 * rasteriser pays for.
 */
export function cone(radius: number, height: number, segments: number): BufferGeometry {
  const side = new ConeGeometry(radius, height, segments, 1, true).toNonIndexed();
  const corner = (i: number): Vector3 => {
    const theta = (i / segments) * Math.PI * 2; // as CylinderGeometry places them
    return new Vector3(radius * Math.sin(theta), -height / 2, radius * Math.cos(theta));
  };
  const positions: number[] = [];
  for (let i = 1; i < segments - 1; i++) {
    const [a, b, c] = [corner(0), corner(i), corner(i + 1)];
    // facing down
    const down = b.clone().sub(a).cross(c.clone().sub(a)).y < 0;
    for (const v of down ? [a, b, c] : [a, c, b]) positions.push(v.x, v.y, v.z);
  }
  const base = new BufferGeometry();
  base.setAttribute('position', new Float32BufferAttribute(positions, 3));
  base.setAttribute('normal', new Float32BufferAttribute(positions.map((_, k) => (k % 3 === 1 ? -1 : 0)), 3));
  base.setAttribute('uv', new Float32BufferAttribute(new Array((positions.length / 3) * 2).fill(0), 2));
  const result = mergeGeometries([side, base], false);
  side.dispose();
  base.dispose();
  if (result === null) throw new Error('roadScene: could not build a cone');
  return result;
}

// Trunks and poles are open cylinders: their bottom faces the ground below the eye, a trunk's top
// is inside the foliage and a pole's above the eye facing up (never seen, but every triangle costs).
export function conifer(): BufferGeometry {
  // five whorls of branches, each tier twisted against the one below and a little lopsided, so
  // that the outline is ragged rather than a stack of cones
  const tiers = [
    { radius: 1.55, height: 2.2, y: 2.2, shade: '#243b29' },
    { radius: 1.3, height: 2.0, y: 3.3, shade: '#27402c' },
    { radius: 1.05, height: 1.8, y: 4.35, shade: '#2a442f' },
    { radius: 0.8, height: 1.6, y: 5.3, shade: '#2e4a33' },
    { radius: 0.5, height: 1.5, y: 6.2, shade: '#31503a' },
  ];
  return merge([
    paint(new CylinderGeometry(0.12, 0.16, 1.6, 5, 1, true).translate(0, 0.8, 0), '#3b3128'),
    ...tiers.map(({ radius, height, y, shade }, k) =>
      paint(cone(radius, height, 7).rotateY(k * 0.9).scale(1 + 0.08 * ((k % 2) * 2 - 1), 1, 1).translate(0.05 * ((k % 3) - 1), y, 0), shade),
    ),
  ]);
}

export function broadleaf(): BufferGeometry {
  // a crown of clumps of foliage round the top of the trunk, lighter where the sky lights it
  const clumps = [
    { r: 1.7, x: 0, y: 3.7, z: 0, shade: '#3b4f2e' },
    { r: 1.25, x: 1.1, y: 4.5, z: 0.3, shade: '#44583a' },
    { r: 1.2, x: -1.0, y: 4.3, z: -0.2, shade: '#3f5532' },
    { r: 1.0, x: 0.2, y: 5.3, z: 0.1, shade: '#4a5f3e' },
    { r: 0.9, x: -0.3, y: 3.2, z: 0.9, shade: '#374a2c' },
  ];
  return merge([
    paint(new CylinderGeometry(0.14, 0.2, 2.4, 5, 1, true).translate(0, 1.2, 0), '#3d342b'),
    paint(new CylinderGeometry(0.05, 0.08, 1.2, 4, 1, true).rotateZ(0.7).translate(0.45, 2.6, 0), '#3d342b'),
    ...clumps.map(({ r, x, y, z, shade }, k) =>
      paint(new IcosahedronGeometry(r, 0).rotateY(k * 1.3).rotateX(k * 0.7).scale(1, 0.85, 1).translate(x, y, z), shade),
    ),
  ]);
}

export function lampPost(): BufferGeometry {
  return merge([
    paint(new CylinderGeometry(0.07, 0.11, 10, 6, 1, true).translate(0, 5, 0), '#8b9096'),
    box(3.4, 0.1, 0.1, 1.7, 9.8, 0, '#8b9096'),
    box(0.7, 0.16, 0.3, 3.4, 9.72, 0, '#5d6268'),
  ]);
}

export function utilityPole(): BufferGeometry {
  return merge([
    paint(new CylinderGeometry(0.11, 0.14, 9, 6, 1, true).translate(0, 4.5, 0), '#4a3d30'),
    box(1.8, 0.1, 0.1, 0, 8.3, 0, '#4a3d30'),
    box(0.08, 0.16, 0.08, -0.75, 8.43, 0, '#c8cbc6'),
    box(0.08, 0.16, 0.08, 0.75, 8.43, 0, '#c8cbc6'),
  ]);
}

export function delineator(): BufferGeometry {
  return merge([
    box(0.12, 1.0, 0.1, 0, 0.5, 0, '#d9dbd8'),
    box(0.125, 0.22, 0.105, 0, 0.78, 0, '#1b1b1b'),
    box(0.06, 0.1, 0.11, 0, 0.78, 0, '#e39a2a'),
  ]);
}

/**
 * A box whose top face is narrower and shorter than its bottom (a car's body and cabin): the
 * bottom spans `width` × z0..z1 at height y0, the top `topWidth` × topZ0..topZ1 at y1, centred on
 * x = 0. Each face is one colour of `colours` (bottom, top, front (−z), rear (+z), left, right),
 * its vertices carrying the face's normal (flat shading). Non-indexed.
 */
export function taperedBox(
  bottom: { width: number; z0: number; z1: number; y: number },
  top: { width: number; z0: number; z1: number; y: number },
  colours: { bottom: string; top: string; front: string; rear: string; sides: string },
): BufferGeometry {
  const b = bottom.width / 2;
  const t = top.width / 2;
  // corners: bottom 0–3, top 4–7, each (left front, right front, right rear, left rear)
  const v = [
    [-b, bottom.y, bottom.z0], [b, bottom.y, bottom.z0], [b, bottom.y, bottom.z1], [-b, bottom.y, bottom.z1],
    [-t, top.y, top.z0], [t, top.y, top.z0], [t, top.y, top.z1], [-t, top.y, top.z1],
  ].map(([x, y, z]) => new Vector3(x, y, z));
  // quads counter-clockwise seen from outside
  const faces: Array<[number[], string]> = [
    [[0, 1, 2, 3], colours.bottom],
    [[4, 7, 6, 5], colours.top],
    [[0, 4, 5, 1], colours.front],
    [[3, 2, 6, 7], colours.rear],
    [[0, 3, 7, 4], colours.sides],
    [[1, 5, 6, 2], colours.sides],
  ];
  const positions: number[] = [];
  const colourValues: number[] = [];
  const colour = new Color();
  for (const [[a, b1, c, d], hex] of faces) {
    colour.set(hex);
    for (const k of [a, b1, c, a, c, d]) {
      positions.push(v[k].x, v[k].y, v[k].z);
      colourValues.push(colour.r, colour.g, colour.b);
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
  geometry.setAttribute('color', new Float32BufferAttribute(colourValues, 3));
  return geometry;
}

/**
 * The parts of carBody(), m: the lower body and the cabin (the greenhouse, narrower at the roof,
 * its windscreen and rear window sloped) as tapered boxes, the bumper, wheels and underbody. The
 * car's centre is at x = z = 0 on the ground, its rear towards +z.
 */
export const CAR_PARTS = {
  body: { width: 1.8, topWidth: 1.7, height: 0.68, y: 0.6, length: 4.4, z0: -2.2, z1: 2.16, topZ0: -2.0, topZ1: 2.08 },
  cabin: { width: 1.6, topWidth: 1.22, height: 0.5, y: 1.19, z0: -0.95, z1: 1.7, topZ0: -0.15, topZ1: 1.12 },
  roof: { thickness: 0.05 },
  bumper: { width: 1.84, height: 0.22, length: 0.12, y: 0.37, z: 2.16 },
  plate: { width: 0.52, height: 0.12, y: 0.58 },
  wheel: { radius: 0.31, width: 0.22, x: 0.79, y: 0.31, z: 1.35 },
  mirror: { x: 0.98, y: 1.0, z: -0.75 },
} as const;

/**
 * A generic hatchback: tapered lower body and greenhouse (tinted glass at the sides, front and
 * rear, the roof and body in the car's colour: vertex colour white × the instance colour), black
 * bumper and underbody, round wheels, mirrors; the rear is at z = +2.22.
 */
export function carBody(): BufferGeometry {
  const { body, cabin, roof, bumper, plate, wheel, mirror } = CAR_PARTS;
  const paint_ = '#ffffff';
  const glass = '#1a2027';
  const lower = taperedBox(
    { width: body.width, z0: body.z0, z1: body.z1, y: body.y - body.height / 2 },
    { width: body.topWidth, z0: body.topZ0, z1: body.topZ1, y: body.y + body.height / 2 },
    { bottom: '#0b0b0b', top: paint_, front: paint_, rear: paint_, sides: paint_ },
  );
  const greenhouse = taperedBox(
    { width: cabin.width, z0: cabin.z0, z1: cabin.z1, y: cabin.y - cabin.height / 2 },
    { width: cabin.topWidth, z0: cabin.topZ0, z1: cabin.topZ1, y: cabin.y + cabin.height / 2 },
    { bottom: glass, top: paint_, front: glass, rear: glass, sides: glass },
  );
  const roofTop = cabin.y + cabin.height / 2;
  const roofSlab = taperedBox(
    { width: cabin.topWidth + 0.02, z0: cabin.topZ0 - 0.02, z1: cabin.topZ1 + 0.04, y: roofTop },
    { width: cabin.topWidth - 0.06, z0: cabin.topZ0 + 0.04, z1: cabin.topZ1 - 0.02, y: roofTop + roof.thickness },
    { bottom: paint_, top: paint_, front: paint_, rear: paint_, sides: paint_ },
  );
  const wheels = [-1, 1].flatMap((side) =>
    [-1, 1].map((end) =>
      paint(
        new CylinderGeometry(wheel.radius, wheel.radius, wheel.width, 10, 1, false)
          .rotateZ(Math.PI / 2)
          .translate(side * wheel.x, wheel.y, end * wheel.z),
        '#101010',
      ),
    ),
  );
  const mirrors = [-1, 1].map((side) => box(0.14, 0.1, 0.08, side * mirror.x, mirror.y, mirror.z, '#ffffff'));
  return merge([
    lower,
    greenhouse,
    roofSlab,
    box(bumper.width, bumper.height, bumper.length, 0, bumper.y, bumper.z, '#1e1f21'),
    box(plate.width, plate.height, 0.02, 0, plate.y, body.z1 + 0.01, '#c9cbc4'),
    box(body.width - 0.3, 0.14, body.length - 0.6, 0, 0.19, 0, '#080808'),
    ...wheels,
    ...mirrors,
  ]);
}

/** A misty hill range on the horizon: a strip between y = −2 and a noisy ridge, ±70° wide. */
export function hills(random: () => number, ridgeOut: number[]): BufferGeometry {
  const segments = 90;
  const positions = new Float32Array((segments + 1) * 2 * 3);
  const phases = [random() * 6.28, random() * 6.28, random() * 6.28];
  const indices: number[] = [];
  for (let i = 0; i <= segments; i++) {
    const angle = (i / segments - 0.5) * (140 * Math.PI) / 180;
    const radius = 190 + 25 * Math.sin(angle * 5 + phases[0]);
    const ridge = 12 + 7 * Math.sin(angle * 3 + phases[1]) + 4 * Math.sin(angle * 11 + phases[2]) +
      2 * Math.sin(angle * 29);
    const x = EYE_X + Math.sin(angle) * radius;
    const z = -Math.cos(angle) * radius;
    positions.set([x, -2, z, x, ridge, z], i * 6);
    ridgeOut.push(angle, radius, ridge); // x = EYE_X + sin(angle) radius: angles from the eye
    if (i < segments) {
      const a = i * 2;
      indices.push(a, a + 2, a + 1, a + 1, a + 2, a + 3);
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
  geometry.setIndex(indices);
  return geometry;
}

/**
 * The carriageway cut across into strips by the cars whose tail-light streaks can reach them:
 * a streak (ground.frag) is < e⁻⁹ of its peak beyond 3 widths of its lamp, its width growing
 * with the distance behind the lamp, at most the lamp's distance ahead of the eye; lanes and lamp
 * positions from CARS and CAR_DRIFT. Strips narrower than 1 m are
 * merged into a neighbour (evaluating both sets), so that there are few materials.
 */
export function streakStrips(): Array<{ left: number; right: number; cars: number[] }> {
  const reach = CARS.map((car) => {
    const farthest = -(car.z - CAR_DRIFT.along + TAIL_LAMP.behind); // lamp distance ahead of the eye, m
    const spread = 3 * (0.09 + 0.006 * farthest) + TAIL_LAMP.halfSpacing + CAR_DRIFT.across;
    return [car.x - spread, car.x + spread];
  });
  const cuts = [...new Set([ASPHALT_LEFT, ASPHALT_RIGHT, ...reach.flat()])]
    .filter((x) => x >= ASPHALT_LEFT && x <= ASPHALT_RIGHT)
    .sort((a, b) => a - b);
  const strips: Array<{ left: number; right: number; cars: number[] }> = [];
  for (let i = 0; i + 1 < cuts.length; i++) {
    const [left, right] = [cuts[i], cuts[i + 1]];
    const cars = reach.flatMap(([from, to], car) => (from < right && to > left ? [car] : []));
    strips.push({ left, right, cars });
  }
  for (let i = 0; i < strips.length; ) {
    const narrow = strips[i].right - strips[i].left < 1;
    if (!narrow || strips.length === 1) {
      i++;
      continue;
    }
    // into the next strip (the previous one at the right end)
    const j = i + 1 < strips.length ? i + 1 : i - 1;
    const [a, b] = [strips[Math.min(i, j)], strips[Math.max(i, j)]];
    const merged = { left: a.left, right: b.right, cars: [...new Set([...a.cars, ...b.cars])].sort((p, q) => p - q) };
    strips.splice(Math.min(i, j), 2, merged);
    i = Math.max(0, Math.min(i, j) - 1);
  }
  return strips;
}

