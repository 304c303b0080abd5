// Lens distortion: each output pixel shows the pinhole render at the point its distortion map
// names (camera.ts distortionMap); nothing where the map names no point.
precision highp float;

uniform sampler2D uSource;
uniform sampler2D uMap;

in vec2 vUv;
out vec4 fragColor;

void main() {
  vec2 at = texelFetch(uMap, ivec2(gl_FragCoord.xy), 0).xy;
  fragColor = at.x < 0.0 ? vec4(0.0, 0.0, 0.0, 1.0) : texture(uSource, at);
}
