// Rain refills the micro-droplet layer: density relaxes toward 1 by the fraction uRefill this frame.
// G = density × the micro-droplet map's coverage over this texel (the map's mip level of the texel's
// footprint, from the implicit derivatives of this full-screen pass).
precision highp float;

#include "glass.glsl"

uniform sampler2D uPrevious; // trail map of the last frame: R = micro-droplet density
uniform float uRefill;       // 1 − exp(−coverageRate · dt · gain)
uniform sampler2D uMistMap;  // tiled micro-droplet map: A = coverage
uniform float uMistTile;     // m per tile

in vec2 vUv;
// both attachments of the trail map (TrailMap): the half-float state and its 8-bit copy for display
layout(location = 0) out vec4 fragColor;
layout(location = 1) out vec4 fragDisplay;

void main() {
  float density = texture(uPrevious, vUv).r;
  density += (1.0 - density) * uRefill;
  vec2 surf = glassSurface(vUv);
  float coverage = texture(uMistMap, surf / uMistTile).a;
  fragColor = vec4(density, density * coverage, density, 1.0);
  fragDisplay = fragColor;
}
