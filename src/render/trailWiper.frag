// The wiper's swept sector since the last frame; MIN blending clears the micro-droplets in it.
precision highp float;

#include "glass.glsl"

uniform vec4 uWiper;         // (pivot u m, pivot v m, inner radius m, outer radius m)
uniform vec2 uSweep;         // swept angles (from, to), rad from +u towards +v, from ≤ to
uniform float uBladeHalfWidth; // m: the blade's own width widens the sector

in vec2 vUv;
// both attachments of the trail map (TrailMap): the half-float state and its 8-bit copy for display
layout(location = 0) out vec4 fragColor;
layout(location = 1) out vec4 fragDisplay;

const float PI = 3.14159265358979;

void main() {
  vec2 s = glassSurface(vUv);
  vec2 d = s - uWiper.xy;
  float r = length(d);
  float middle = 0.5 * (uSweep.x + uSweep.y);
  float halfSweep = 0.5 * (uSweep.y - uSweep.x) + uBladeHalfWidth / max(r, 1e-4);
  float rel = atan(d.y, d.x) - middle;
  rel -= 2.0 * PI * floor((rel + PI) / (2.0 * PI)); // wrap into [−π, π)
  float inside = step(abs(rel), halfSweep) * step(uWiper.z, r) * step(r, uWiper.w);
  float density = 1.0 - inside;
  fragColor = vec4(density, density, density, 1.0);
  fragDisplay = fragColor;
}
