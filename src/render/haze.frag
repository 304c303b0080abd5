// What a pixel of unresolved micro-droplets shows: the two blurred copies of the background mixed
// (a spread of refraction angles up to ~25°), slightly desaturated and graded like the image seen
// through water. Output: RGB linear, A = 1, in background UV.
precision highp float;

uniform sampler2D uFine;     // background blurred over ~1/128 of its width
uniform sampler2D uCoarse;   // background blurred over ~1/32 of its width
uniform float uBrightness;   // brightness of the image seen through water (1 = as is)

in vec2 vUv;
out vec4 fragColor;

void main() {
  vec3 haze = 0.45 * texture(uFine, vUv).rgb + 0.55 * texture(uCoarse, vUv).rgb;
  haze = uBrightness * mix(haze, vec3(dot(haze, vec3(0.2126, 0.7152, 0.0722))), 0.25) * 0.92;
  fragColor = vec4(haze, 1.0);
}
