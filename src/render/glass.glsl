// The windshield surface in GLSL; mirrors surfacePoint / surfaceFrame of src/sim/glass.ts so that a
// drop at surface coordinates (u, v) lands exactly where the simulation puts it.
// Surface coordinates s = (u, v), metres: u across in [−W/2, W/2], v up the slope in [0, H].
uniform vec4 uGlassShape; // (sin tilt, cos tilt, horizontal curvature radius m (0 = flat), unused)
uniform vec2 uGlassSize;  // (width W, height H), m

// World position of the surface point s (car frame: x right, y up, z to the back).
vec3 glassPoint(vec2 s) {
  float across = s.x;
  float back = 0.0;
  if (uGlassShape.z > 0.0) {
    float phi = s.x / uGlassShape.z;
    float h = sin(0.5 * phi);
    across = uGlassShape.z * sin(phi);
    back = 2.0 * uGlassShape.z * h * h; // R (1 − cos φ), without the cancellation
  }
  return vec3(across, s.y * uGlassShape.x - back * uGlassShape.y, s.y * uGlassShape.y + back * uGlassShape.x);
}

float glassBend(float u) {
  return uGlassShape.z > 0.0 ? u / uGlassShape.z : 0.0;
}

// Outward unit normal (forward-up, away from the driver) at u.
vec3 glassNormal(float u) {
  float phi = glassBend(u);
  return vec3(sin(phi), cos(phi) * uGlassShape.y, -cos(phi) * uGlassShape.x);
}

// Unit tangent across the glass (∂P/∂u) at u.
vec3 glassTangentU(float u) {
  float phi = glassBend(u);
  return vec3(cos(phi), -sin(phi) * uGlassShape.y, sin(phi) * uGlassShape.x);
}

// Unit tangent up the slope (∂P/∂v); the same everywhere.
vec3 glassTangentV() {
  return vec3(0.0, uGlassShape.x, uGlassShape.y);
}

// Glass UV of a surface point: ((u / W) + 0.5, v / H).
vec2 glassUv(vec2 s) {
  return vec2(s.x / uGlassSize.x + 0.5, s.y / uGlassSize.y);
}

// The surface point of glass UV uv: the inverse of glassUv().
vec2 glassSurface(vec2 uv) {
  return vec2((uv.x - 0.5) * uGlassSize.x, uv.y * uGlassSize.y);
}

// A water surface's unit normal from its components along the glass tangents Tu, Tv (a drop's or
// a micro-droplet's slope, |tangential| ≤ 1), N the glass normal: the rest of it along N.
vec3 normalFromTangential(vec2 tangential, vec3 Tu, vec3 Tv, vec3 N) {
  return normalize(tangential.x * Tu + tangential.y * Tv + sqrt(max(1.0 - dot(tangential, tangential), 0.0)) * N);
}
