// A drop on the glass, refracting the background as a water lens (paper §4.3–4.4), blended over
// the glass by its coverage (SrcAlpha, OneMinusSrcAlpha). Its surface comes straight from the
// drop's shape (dropShape.glsl), no normal map in between; where drops overlap, the depth test on
// the water thickness lets the thicker one win (union of heights). Only the drops' quads run this,
// not every pixel of the glass.
precision highp float;

#include "lens.glsl"
#include "dropShape.glsl"

in vec2 vLocal;
in vec3 vAxes;
in float vHeight;
in vec2 vAxis;
in float vCoverageScale;
in vec3 vView;
in vec2 vSurf;
in vec3 vNormal;
in vec3 vTangentU;
out vec4 fragColor;

void main() {
  float pixel = length(fwidth(vSurf));
  vec4 drop = dropSurface(vLocal, vAxes, vHeight, vAxis, vCoverageScale);
  vec3 N = normalize(vNormal);
  vec3 nDrop = normalFromTangential(drop.xy, normalize(vTangentU), glassTangentV(), N);
  float t;
  vec3 lens = throughWater(normalize(vView), N, nDrop, t);
  // the frit hides drops too (the glass under them applied it already)
  lens = mix(lens, INTERIOR, frit(vSurf, pixel));
  fragColor = vec4(linearToSrgb(lens), drop.a);
  gl_FragDepth = dropDepth(drop.z);
  // Discard only now: the background's mip level comes from derivatives across 2×2 pixels, which
  // an early discard of a neighbour would spoil; outside the drop nothing is written, depth
  // included (it would hide a neighbouring drop).
  if (drop.a <= 0.0) discard;
}
