// A drop's water surface at this fragment, from its quad's varyings (dropQuad.glsl); shared by the
// drop normal map (dropNormal.frag) and the lenses over the glass (dropLens.frag).
// Returns (normal along the glass tangents u, v; water thickness m; coverage 0…1, antialiased).

vec4 dropSurface(vec2 local, vec3 axes, float height, vec2 axis, float coverageScale) {
  float a = local.x >= 0.0 ? axes.x : axes.y;
  vec2 q = local / vec2(a, axes.z);
  float r = length(q);
  float coverage = clamp((1.0 - r) / max(fwidth(r), 1e-5) + 0.5, 0.0, 1.0);
  q /= max(r, 1.0); // the antialiased fringe outside the contact line keeps the rim's normal
  float w = sqrt(max(1.0 - dot(q, q), 0.0));
  // normal of the cap z = h √(1 − q²): ∝ (h q.x / a, h q.y / b, √(1 − q²))
  vec3 n = normalize(vec3(height * q.x / a, height * q.y / axes.z, w));
  vec2 tangential = n.x * axis + n.y * vec2(-axis.y, axis.x);
  return vec4(tangential, height * w, coverage * coverageScale);
}

// Where drops overlap the thicker water wins (union of heights): depth = 1 − thickness / 1 cm.
float dropDepth(float thickness) {
  return clamp(1.0 - thickness * 100.0, 0.0, 1.0);
}
