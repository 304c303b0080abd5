// Drop normal map texel (screen space): RG = unit surface normal's components along the glass
// tangents (u, v), B = water thickness in mm, A = coverage (antialiased edge).
// Depth = 1 − thickness / 1 cm, so where drops overlap the thicker water wins (union of heights).
precision highp float;

in vec2 vLocal;
in vec3 vAxes;
in float vHeight;
in vec2 vAxis;
in float vCoverageScale;

out vec4 fragColor;

void main() {
  float a = vLocal.x >= 0.0 ? vAxes.x : vAxes.y;
  vec2 q = vLocal / vec2(a, vAxes.z);
  float r = length(q);
  float coverage = clamp((1.0 - r) / max(fwidth(r), 1e-5) + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  q /= max(r, 1.0); // the antialiased fringe outside the contact line keeps the rim's normal
  float w = sqrt(max(1.0 - dot(q, q), 0.0));
  // normal of the cap z = h √(1 − q²): ∝ (h q.x / a, h q.y / b, √(1 − q²))
  vec3 n = normalize(vec3(vHeight * q.x / a, vHeight * q.y / vAxes.z, w));
  vec2 tangential = n.x * vAxis + n.y * vec2(-vAxis.y, vAxis.x);
  float thickness = vHeight * w;
  fragColor = vec4(tangential, thickness * 1000.0, coverage * vCoverageScale);
  gl_FragDepth = clamp(1.0 - thickness * 100.0, 0.0, 1.0);
}
