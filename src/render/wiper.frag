// Black rubber, a dark painted frame and arm, rounded by a soft highlight; hidden off the glass and
// behind the black frit band. The edges are antialiased: vAcross runs past ±1 (the part's edge) to
// the strip's, and the coverage of |vAcross| < 1 over this pixel blends the part over the glass.
precision highp float;

#include "glass.glsl"

uniform float uFritSolid; // m

in vec2 vSurf;
in float vAcross;
flat in int vPart;
out vec4 fragColor;

void main() {
  float edge = min(min(0.5 * uGlassSize.x - abs(vSurf.x), vSurf.y), uGlassSize.y - vSurf.y);
  if (edge < uFritSolid) discard;
  float coverage = clamp((1.0 - abs(vAcross)) / max(fwidth(vAcross), 1e-4) + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  vec3 base = vPart == 0 ? vec3(0.030) : vPart == 1 ? vec3(0.022) : vec3(0.008);
  float across = clamp(vAcross, -1.0, 1.0);
  float bulge = sqrt(max(1.0 - across * across, 0.0));
  float highlight = pow(max(1.0 - abs(across - 0.35), 0.0), 8.0) * (vPart == 2 ? 0.02 : 0.06);
  vec3 c = base * (0.55 + 0.45 * bulge) + highlight;
#ifdef HDR_OUTPUT
  fragColor = vec4(c, coverage); // linear: the HDR path encodes after the bloom
#else
  fragColor = vec4(sRGBTransferOETF(vec4(c, 1.0)).rgb, coverage); // three's encode (colorspace_pars_fragment)
#endif
}
