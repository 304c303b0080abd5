// Black rubber, a dark painted frame and arm, rounded by a soft highlight; hidden off the glass and
// behind the black frit band. The edges are antialiased: vAcross runs past ±1 (the part's edge) to
// the strip's, and the coverage of |vAcross| < 1 over this pixel blends the part over the glass.
precision highp float;

#include "glass.glsl"

uniform float uFritSolid; // m
uniform vec4 uWiper;        // (pivot u m, pivot v m, inner radius m, outer radius m)
uniform float uWiperAngle;  // rad
uniform float uWiperSmear;  // rad the blade turned during the exposure (signed)

in vec2 vSurf;
in float vAcross;
in float vHalfWidth;
flat in int vPart;
out vec4 fragColor;

void main() {
  float edge = min(min(0.5 * uGlassSize.x - abs(vSurf.x), vSurf.y), uGlassSize.y - vSurf.y);
  if (edge < uFritSolid) discard;
  float coverage = clamp((1.0 - abs(vAcross)) / max(fwidth(vAcross), 1e-4) + 0.5, 0.0, 1.0);
  float smeared = 0.0;
  if (uWiperSmear != 0.0) {
    // over the exposure the part (half-angle h at this radius) turned from −smear to 0 relative to
    // where it is now: the share of the exposure it covered this point, with half a pixel's
    // antialiasing at the sector's edges
    vec2 d = vSurf - uWiper.xy;
    float r = max(length(d), 1e-4);
    float alpha = atan(d.y, d.x) - uWiperAngle;
    alpha = mod(alpha + 3.14159265, 6.2831853) - 3.14159265;
    float h = vHalfWidth / r;
    float pixel = 0.5 * fwidth(alpha);
    float from = min(-uWiperSmear, 0.0);
    float to = max(-uWiperSmear, 0.0);
    float covered = max(min(alpha + h + pixel, to) - max(alpha - h - pixel, from), 0.0);
    coverage = clamp(covered / max(abs(uWiperSmear), 1e-6), 0.0, 1.0);
    smeared = 1.0;
    // the frame is the widest part and hides the arm and rubber where it runs (their union is its
    // sector): blended one over another, their shares would darken the sweep too much
    if (vPart != 1 && r > uWiper.z + 0.01 && r < uWiper.w - 0.01) discard;
  }
  if (coverage <= 0.0) discard;
  vec3 base = vPart == 0 ? vec3(0.030) : vPart == 1 ? vec3(0.022) : vec3(0.008);
  float across = clamp(vAcross, -1.0, 1.0);
  float bulge = sqrt(max(1.0 - across * across, 0.0));
  float highlight = pow(max(1.0 - abs(across - 0.35), 0.0), 8.0) * (vPart == 2 ? 0.02 : 0.06);
  // smeared, the part's rounded shading averages out (π/4 of its bulge, and a little highlight)
  vec3 c = smeared > 0.0 ? base * (0.55 + 0.45 * 0.785) + (vPart == 2 ? 0.002 : 0.006) : base * (0.55 + 0.45 * bulge) + highlight;
#ifdef HDR_OUTPUT
  fragColor = vec4(c, coverage); // linear: the HDR path encodes after the bloom
#else
  fragColor = vec4(sRGBTransferOETF(vec4(c, 1.0)).rgb, coverage); // three's encode (colorspace_pars_fragment)
#endif
}
