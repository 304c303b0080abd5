// A drop on the glass, refracting the background as a water lens (paper §4.3–4.4), blended over
// the glass by its coverage (SrcAlpha, OneMinusSrcAlpha). Needs glass.glsl and lens.glsl. Only the
// drops' quads run this, not every pixel of the glass.
precision highp float;

uniform sampler2D uDropMap; // screen space: RG = drop normal along the tangents (u, v), B = thickness mm, A = coverage

in vec3 vView;
in vec2 vSurf;
in vec3 vNormal;
in vec3 vTangentU;
out vec4 fragColor;

void main() {
  float pixel = length(fwidth(vSurf));
  vec4 drop = texelFetch(uDropMap, ivec2(gl_FragCoord.xy), 0);
  vec3 N = normalize(vNormal);
  vec3 nDrop = normalize(drop.r * normalize(vTangentU) + drop.g * glassTangentV() + sqrt(max(1.0 - dot(drop.rg, drop.rg), 0.0)) * N);
  float t;
  vec3 lens = throughWater(normalize(vView), N, nDrop, t);
  // the frit hides drops too (the glass under them applied it already)
  lens = mix(lens, INTERIOR, frit(vSurf, pixel));
  fragColor = vec4(linearToSrgb(lens), drop.a);
  // Discard only now: the background's mip level comes from derivatives across 2×2 pixels, which
  // an early discard of a neighbour would spoil. A pixel outside the drop must not write depth
  // either (it would hide a neighbouring drop's quad).
  if (drop.a <= 0.0) discard;
}
