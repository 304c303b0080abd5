// Drop normal map texel (screen space): RG = unit surface normal's components along the glass
// tangents (u, v), B = water thickness in mm, A = coverage (antialiased edge).
// Depth = 1 − thickness / 1 cm, so where drops overlap the thicker water wins (union of heights).
precision highp float;

#include "dropShape.glsl"

in vec2 vLocal;
in vec3 vAxes;
in float vHeight;
in float vEta;
in vec2 vAxis;
in float vCoverageScale;
in float vTip;
flat in vec4 vOutline;
in float vBlur;
#ifdef DROP_ID
flat in int vDrop;
#endif

out vec4 fragColor;

void main() {
  dropOutline = vOutline;
  // smeared over the exposure as the lenses are (dropLens.frag)
  vec2 local = vLocal;
  float exposed = 1.0;
  if (vBlur > 0.0) exposed = motionSmear(vLocal, vAxes, vBlur, local);
  vec4 surface = dropSurfaceShaped(local, vAxes, vHeight, vEta, vAxis, vCoverageScale, vTip);
  surface.a *= exposed;
  if (surface.a <= 0.0) discard;
#ifdef DROP_ID
  // the drop's place in the buffer + 1, in three bytes (0: no drop)
  int k = vDrop + 1;
  fragColor = vec4(float(k & 255), float((k >> 8) & 255), float((k >> 16) & 255), 255.0) / 255.0;
#else
  fragColor = vec4(surface.xy, surface.z * 1000.0, surface.a);
#endif
  gl_FragDepth = dropDepth(surface.z);
}
