// A drop's water surface at this fragment, from its quad's varyings (dropQuad.glsl); shared by the
// drop normal map (dropNormal.frag) and the lenses over the glass (dropLens.frag).
// Returns (normal along the glass tangents u, v; water thickness m; coverage 0…1, antialiased).
//
// The surface is a spherical cap over the (stretched) contact ellipse, in units where the contact
// line is the unit circle q = 1: height η, sphere radius ρ = (1 + η²) / 2η, profile
// z(q) = h (√(ρ² − q²) − (ρ − η)) / η, slope at the contact line tan θ = 2η / (1 − η²) (θ the
// contact angle). A hemisphere (η = 1, ρ = 1) meets the glass at 90°, where total internal
// reflection makes the dark rim; a flat cap meets it at a small angle: no such rim, a gentle lens.
//
// A pointed rear (tip > 1) replaces the contact circle's distance |q| by the gauge of the convex
// hull of the circle and the point (−tip, 0): behind the tangent points it is the distance to the
// tangent lines, g = −q.x / tip + |q.y| √(1 − 1/tip²), so the cap rises from a straight-sided
// wedge; |q.y| is softened to √(q.y² + c²) − c (TAIL_ROUND), so its two sides meet in a rounded
// crest rather than a ridge, and the point is rounded. The normal follows z(g): it uses g ∇g where
// |q| uses q.
// The contact line's harmonics 2 and 3 (dropQuad.glsl pinnedOutline: (a₂ cos ψ₂, a₂ sin ψ₂, a₃ cos ψ₃,
// a₃ sin ψ₃)): main() sets it from its flat varying before dropSurfaceShaped(). The outline
// r(θ) = 1 + a₂ cos(2θ − ψ₂) + a₃ cos(3θ − ψ₃) rescales q radially, so the cap follows it.
vec4 dropOutline = vec4(0.0);
// How far from its axis the tail's sides round off into each other, in contact radii.
const float TAIL_ROUND = 0.25;

vec4 dropSurfaceShaped(vec2 local, vec3 axes, float height, float eta, vec2 axis, float coverageScale, float tip) {
  float a = local.x >= 0.0 ? axes.x : axes.y;
  vec2 q = local / vec2(a, axes.z);
  float r = length(q);
  // cos kθ, sin kθ from the direction (no atan): the Chebyshev forms
  vec2 d = q / max(r, 1e-6);
  float outline = 1.0 + dot(dropOutline, vec4(d.x * d.x - d.y * d.y, 2.0 * d.x * d.y, d.x * (4.0 * d.x * d.x - 3.0), d.y * (3.0 - 4.0 * d.y * d.y)));
  q /= outline;
  r /= outline;
  vec2 slope = q; // g ∇g
  if (tip > 1.0 && -tip * q.x > r) {
    // |q.y| softened over TAIL_ROUND: the water narrows smoothly into the tail, with no ridge
    // along its axis and a rounded point, as a running drop's does
    float side = sqrt(1.0 - 1.0 / (tip * tip));
    float across = sqrt(q.y * q.y + TAIL_ROUND * TAIL_ROUND);
    float wedge = -q.x / tip + (across - TAIL_ROUND) * side;
    if (wedge < r) {
      r = wedge;
      slope = r * vec2(-1.0 / tip, q.y / across * side);
    }
  }
  float coverage = clamp((1.0 - r) / max(fwidth(r), 1e-5) + 0.5, 0.0, 1.0);
  q = slope / max(r, 1.0); // the antialiased fringe outside the contact line keeps the rim's normal
  float g = min(r, 1.0);
  float rho = (1.0 + eta * eta) / (2.0 * eta);
  float S = sqrt(max(rho * rho - g * g, 0.0));
  // normal ∝ (−∂z/∂x, −∂z/∂y, 1) ∝ (h q.x / a, h q.y / b, η S)
  vec3 n = normalize(vec3(height * q.x / a, height * q.y / axes.z, eta * S));
  vec2 tangential = n.x * axis + n.y * vec2(-axis.y, axis.x);
  return vec4(tangential, height * max(S - (rho - eta), 0.0) / eta, coverage * coverageScale);
}

vec4 dropSurface(vec2 local, vec3 axes, float height, float eta, vec2 axis, float coverageScale) {
  return dropSurfaceShaped(local, axes, height, eta, axis, coverageScale, 1.0);
}

// Motion blur over the exposure: the drop's centre went from −blur to 0 along x (local frame), so
// the fragment at `local` was covered while the centre was at −s for s in [0, blur] ∩
// [−rear − x, front − x], front and rear the contact ellipse's reach at this y. Returns that share
// of the exposure, and in `seen` where in the drop the fragment lay at the middle of it (whose
// surface it shows, smeared).
float motionSmear(vec2 local, vec3 axes, float blur, out vec2 seen) {
  float across = sqrt(max(1.0 - (local.y / axes.z) * (local.y / axes.z), 0.0));
  float from = max(0.0, -axes.y * across - local.x);
  float to = min(blur, axes.x * across - local.x);
  seen = vec2(local.x + 0.5 * (from + to), local.y);
  return clamp((to - from) / blur, 0.0, 1.0);
}

// Where drops overlap the thicker water wins (union of heights): depth = 1 − thickness / 1 cm.
float dropDepth(float thickness) {
  return clamp(1.0 - thickness * 100.0, 0.0, 1.0);
}
