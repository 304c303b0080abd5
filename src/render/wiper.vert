// The wiper, built about its pivot in the glass plane and placed on the glass.
// position = (radial fraction 0…1, lateral offset −1…1, part: 0 arm, 1 blade frame, 2 rubber). The
// strips are drawn wider than the parts by EDGE, so that their edges can be antialiased (wiper.frag).
#include "glass.glsl"

uniform vec4 uWiper;      // (pivot u m, pivot v m, inner radius m, outer radius m)
uniform float uWiperAngle; // rad from +u towards +v
uniform float uWiperSmear; // rad the blade turned during the exposure (signed; 0: drawn sharp)

out vec2 vSurf;      // surface coordinates, m
out float vHalfWidth; // the part's half-width, m
out float vAcross;   // −1…1 across the part
flat out int vPart;

const vec3 HALF_WIDTH = vec3(0.006, 0.0065, 0.0035); // arm, frame, rubber, m
const vec3 LIFT = vec3(0.022, 0.009, 0.002);         // distance out from the glass, m
const float EDGE = 1.6; // strip half-width over the part's

void main() {
  int part = int(position.z + 0.5);
  float inner = uWiper.z;
  float outer = uWiper.w;
  float r;
  if (part == 0) r = position.x * mix(inner, outer, 0.5); // the arm reaches the blade's middle
  else if (part == 1) r = mix(inner + 0.01, outer - 0.01, position.x);
  else r = mix(inner, outer, position.x);
  // motion blur: the trailing side of each strip stays where the blade was when the exposure
  // began, so the strip covers the whole sector it swept (wiper.frag shares its darkness out)
  bool trailing = uWiperSmear * position.y < 0.0;
  float angle = trailing ? uWiperAngle - uWiperSmear : uWiperAngle;
  vec2 along = vec2(cos(angle), sin(angle));
  vec2 across = vec2(-along.y, along.x);
  float halfWidth = HALF_WIDTH[part];
  vec2 s = uWiper.xy + r * along + EDGE * position.y * halfWidth * across;
  vec3 world = glassPoint(s) + LIFT[part] * glassNormal(s.x);
  gl_Position = projectionMatrix * viewMatrix * vec4(world, 1.0);
  vSurf = s;
  vAcross = EDGE * position.y;
  vPart = part;
  vHalfWidth = halfWidth;
}
