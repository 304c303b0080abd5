// Where a drop's quad goes (call fetchDrop() first), shared by the drop normal map (dropNormal.vert)
// and the lenses drawn over the glass (dropLens.vert), so both cover exactly the same pixels. Drop
// shape: a spherical cap of contact radius R and height ηR (a hemisphere, η = 1, on treated glass,
// paper §3.1; flatter on untreated glass) stretched along its motion into a teardrop of the same
// volume: semi-axes R·(1 + 0.4(s−1)) ahead and R·(1 + 1.6(s−1)) behind (total length 2Rs),
// half-width R/√s and apex height ηR/√s. A running drop above the critical capillary number
// (DropPool.shape, sim/pearling.ts) has a pointed rear: the convex hull of its rear half and a
// tip CORNER_TIP (a corner) or CUSP_TIP (a cusp) rear semi-axes behind its centre.

#include "glass.glsl"
#include "dropData.glsl"

uniform float uPixelAngle; // radians per pixel at the image centre (2 tan(fov/2) / height)
uniform float uShutter;    // exposure time, s: a drop is drawn smeared over the way it went in it (0: none)

// Rear tips, in rear semi-axes: the hull's half-angle at the tip is asin(1 / tip). A corner's
// full opening angle closes from 180° to 60° as the drop speeds up (Podgorski et al. 2001); drawn
// at its middle, 90°; a cusp is sharper than the 60° it starts from, 40°.
const float CORNER_TIP = 1.41421356;
const float CUSP_TIP = 2.92380440;

struct DropQuad {
  vec2 surf;          // this corner on the glass, surface coordinates, m
  vec2 local;         // this corner in the drop frame, m: x along the motion, y across
  vec3 axes;          // (front semi-axis, rear semi-axis, half-width), m
  float height;       // apex height, m
  float eta;          // cap height over contact radius (1: a hemisphere)
  vec2 axis;          // unit motion direction in (u, v)
  float coverageScale; // < 1 for sub-pixel drops drawn a pixel wide
  float pixels;        // the drop's half-width on screen, px (before the sub-pixel growth)
  float tip;           // how far the rear reaches, in rear semi-axes (1: rounded)
  vec4 outline;        // the contact line's harmonics 2 and 3 (dropShape.glsl dropOutline)
  float blur;          // how far the drop went during the exposure, m (0 under a pixel: drawn sharp)
};

// A pinned contact line is held by the glass's defects where it lies, so its outline is no circle:
// r(θ) = R (1 + Σ a_k cos(k θ − ψ_k)), k = 2, 3, the amplitudes growing as the cap flattens (a flat
// cap on untreated glass, where the hysteresis is large: up to 12 % and 7 %; a hemisphere on a
// coating: none), the phases from a hash of where the drop sits (it does not move while pinned).
// A moving drop's contact line is drawn round (its stretch and rear tip shape it).
vec4 pinnedOutline(vec2 surf, float eta) {
  if (aMotion.w >= 0.0) return vec4(0.0);
  vec2 cell = floor(surf / 0.0005);
  vec4 h = fract(sin(vec4(dot(cell, vec2(12.9898, 78.233)), dot(cell, vec2(39.35, 11.13)), dot(cell, vec2(73.1, 27.7)), dot(cell, vec2(5.3, 91.7)))) * 43758.5453);
  float amplitude = 0.12 * (1.0 - eta);
  float a2 = amplitude * (0.4 + 0.6 * h.x);
  float a3 = 0.6 * amplitude * h.y;
  float p2 = 6.2831853 * h.z;
  float p3 = 6.2831853 * h.w;
  // a merged drop's oval (DropBuffer: in the velocity's place while it is still)
  vec2 oval = aMotion.z <= 1e-4 ? aMotion.xy : vec2(0.0);
  return vec4(a2 * cos(p2) + oval.x, a2 * sin(p2) + oval.y, a3 * cos(p3), a3 * sin(p3));
}

DropQuad dropQuad() {
  DropQuad q;
  float radius = aDrop.z;
  float s = max(aDrop.w, 1.0);
  vec2 e = aMotion.z > 1e-4 ? aMotion.xy / aMotion.z : vec2(0.0, 1.0);
  vec2 p = vec2(-e.y, e.x);
  vec3 axes = radius * vec3(1.0 + 0.4 * (s - 1.0), 1.0 + 1.6 * (s - 1.0), inversesqrt(s));
  float eta = clamp(abs(aMotion.w), 0.05, 1.0);
  float height = eta * radius * inversesqrt(s);

  vec3 centre = glassPoint(aDrop.xy);
  float pixel = distance(centre, cameraPosition) * uPixelAngle; // metres per pixel at the drop
  // A drop narrower than a pixel is drawn a pixel wide, its coverage scaled down by the area ratio,
  // so small drops fade instead of flickering.
  q.pixels = axes.z / pixel;
  float grow = max(1.0, 0.6 * pixel / axes.z);
  q.axes = axes * grow;
  q.height = height * grow;
  q.coverageScale = 1.0 / (grow * grow);
  q.eta = eta;
  q.tip = aShape > 1.5 ? CUSP_TIP : aShape > 0.5 ? CORNER_TIP : 1.0;
  q.outline = pinnedOutline(aDrop.xy, eta);

  // motion blur: the way the drop went during the exposure, behind it (the frame shows its end);
  // less than a pixel is drawn sharp
  float blur = aMotion.z * uShutter;
  q.blur = blur >= pixel ? blur : 0.0;

  // the antialiased fringe reaches half a pixel past the contact line (an irregular one reaches further)
  float margin = 0.75 * pixel;
  float reach = 1.0 + length(q.outline.xy) + length(q.outline.zw);
  q.local = vec2(corner.x > 0.0 ? reach * q.axes.x + margin : -(q.tip * reach * q.axes.y + margin + q.blur), corner.y * (reach * q.axes.z + margin));
  q.surf = aDrop.xy + q.local.x * e + q.local.y * p;
  q.axis = e;
  return q;
}
