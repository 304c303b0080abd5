// Rain refills the micro-droplet layer: density relaxes toward 1 by the fraction uRefill this frame;
// once the rain has stopped the droplets evaporate, a fraction 1 − uKeep of them.
precision highp float;

uniform sampler2D uPrevious; // trail map of the last frame: R = micro-droplet density
uniform float uRefill;       // 1 − exp(−coverageRate · dt · gain)
uniform float uKeep;         // exp(−evaporationRate · dt)

in vec2 vUv;
// both attachments of the trail map (TrailMap): the half-float state and its 8-bit copy
layout(location = 0) out vec4 fragColor;
layout(location = 1) out vec4 fragDisplay;

void main() {
  float density = texture(uPrevious, vUv).r;
  density += (1.0 - density) * uRefill;
  density *= uKeep;
  fragColor = vec4(density, density, density, 1.0);
  fragDisplay = fragColor;
}
