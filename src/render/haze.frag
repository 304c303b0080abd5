// What a pixel of unresolved micro-droplets shows: the two blurred copies of the background mixed
// (a spread of refraction angles up to ~25°), slightly desaturated and dimmed (the brightness of the
// image seen through water is applied where it is read, lens.glsl hazeColor). Output, in background
// UV, into 8-bit UNORM: RGB = √(linear colour) (≤ 0.92, so never clamped), A = 1. A software
// renderer filters 8-bit texels in fixed point, at about half the cost of half floats; the square
// root keeps the dark tones' precision (a blurred texture: filtering √c instead of c differs by
// well under a level).
precision highp float;

uniform sampler2D uFine;     // background blurred over ~1/128 of its width
uniform sampler2D uCoarse;   // background blurred over ~1/32 of its width

in vec2 vUv;
out vec4 fragColor;

void main() {
  vec3 haze = 0.45 * texture(uFine, vUv).rgb + 0.55 * texture(uCoarse, vUv).rgb;
  haze = mix(haze, vec3(dot(haze, vec3(0.2126, 0.7152, 0.0722))), 0.25) * 0.92;
  fragColor = vec4(sqrt(max(haze, 0.0)), 1.0);
}
