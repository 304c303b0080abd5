// The bead of water the blade pushes, a strip along its leading edge laid on the glass.
// position = (radial fraction 0…1 of the blade, lateral −1…1 across the bead, unused). The bead's
// half-width at each of RIDGE_BINS points along the blade comes from uRidge (WiperMesh.update()).
#include "glass.glsl"

uniform vec4 uWiper;      // (pivot u m, pivot v m, inner radius m, outer radius m)
uniform float uWiperAngle; // rad from +u towards +v
uniform float uRidge[RIDGE_BINS]; // contact half-width of the bead along the blade, m (0: no water there)
uniform vec3 uRidgeShape;  // (side ±1: the leading side, +1 towards +angle; η: cap height over half-width; rubber half-width m)
uniform float uPixelAngle; // radians per pixel at the image centre

out vec2 vSurf;       // surface coordinates, m
out float vAcross;    // across the bead over its half-width, ±1 at the contact lines
out float vWidth;     // the bead's half-width here, m (as drawn: at least a pixel's)
out float vCoverage;  // < 1 where the bead is narrower than the pixel it is drawn in
out vec2 vAlong;      // unit direction along the blade, (u, v), signed by the leading side
out vec3 vView;       // from the eye to the fragment, world, m
out vec3 vNormal;
out vec3 vTangentU;

const float EDGE = 1.6; // strip half-width over the bead's, for the antialiased contact line

void main() {
  float f = position.x;
  int bin = int(round(f * float(RIDGE_BINS - 1)));
  float width = uRidge[bin];
  float r = mix(uWiper.z, uWiper.w, f);
  vec2 along = vec2(cos(uWiperAngle), sin(uWiperAngle));
  vec2 across = uRidgeShape.x * vec2(-along.y, along.x);
  vec2 base = uWiper.xy + r * along;
  float pixel = distance(glassPoint(base), cameraPosition) * uPixelAngle;
  // a bead narrower than a pixel is drawn a pixel wide, its coverage scaled down by the ratio, so
  // a thin one fades instead of breaking into dashes
  float drawn = width > 0.0 ? max(width, 0.6 * pixel) : 0.0;
  vCoverage = width / max(drawn, 1e-9);
  // the bead leans on the rubber's leading edge
  vec2 s = base + (uRidgeShape.z + drawn + EDGE * position.y * drawn) * across;
  vec3 world = glassPoint(s);
  gl_Position = projectionMatrix * viewMatrix * vec4(world, 1.0);
  vSurf = s;
  vAcross = EDGE * position.y;
  vWidth = drawn;
  vAlong = uRidgeShape.x * along; // so that the drop profile's "across" is the bead's
  vView = world - cameraPosition;
  vNormal = glassNormal(s.x);
  vTangentU = glassTangentU(s.x);
}
