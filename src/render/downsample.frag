// Box-filters the source over this texel's footprint with 4×4 bilinear taps (≈ 8×8 source texels),
// so a large reduction averages instead of aliasing.
precision highp float;

uniform sampler2D uSource;
uniform vec2 uTargetTexel; // 1 / target size

in vec2 vUv;
out vec4 fragColor;

void main() {
  vec3 sum = vec3(0.0);
  for (int y = 0; y < 4; y++) {
    for (int x = 0; x < 4; x++) {
      vec2 offset = (vec2(float(x), float(y)) - 1.5) * 0.25 * uTargetTexel;
      sum += texture(uSource, vUv + offset).rgb;
    }
  }
  fragColor = vec4(sum / 16.0, 1.0);
}
