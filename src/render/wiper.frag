// Black rubber, a dark painted frame and arm, rounded by a soft highlight; hidden off the glass and
// behind the black frit band.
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
  vec3 base = vPart == 0 ? vec3(0.030) : vPart == 1 ? vec3(0.022) : vec3(0.008);
  float bulge = sqrt(max(1.0 - vAcross * vAcross, 0.0));
  float highlight = pow(max(1.0 - abs(vAcross - 0.35), 0.0), 8.0) * (vPart == 2 ? 0.02 : 0.06);
  vec3 c = base * (0.55 + 0.45 * bulge) + highlight;
  fragColor = sRGBTransferOETF(vec4(c, 1.0)); // three's encode (colorspace_pars_fragment)
}
