// Output 1 − footprint; MIN blending clears the micro-droplets under the drop's path.
precision highp float;

uniform vec2 uTexel; // trail texel size, m

in vec2 vSurf;
in vec2 vStart;
in vec2 vEnd;
in float vHalfWidth;

// both attachments of the trail map (TrailMap): the half-float state and its 8-bit copy for display
layout(location = 0) out vec4 fragColor;
layout(location = 1) out vec4 fragDisplay;

void main() {
  vec2 axis = vEnd - vStart;
  float t = clamp(dot(vSurf - vStart, axis) / max(dot(axis, axis), 1e-12), 0.0, 1.0);
  float d = distance(vSurf, vStart + t * axis);
  float texel = max(uTexel.x, uTexel.y);
  float footprint = 1.0 - smoothstep(vHalfWidth - 0.5 * texel, vHalfWidth + 0.5 * texel, d);
  float density = 1.0 - footprint;
  fragColor = vec4(density, density, density, 1.0);
  fragDisplay = fragColor;
}
