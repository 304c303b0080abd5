// Box-filters the source over this texel's footprint with TAPS×TAPS bilinear taps from mip level
// uSourceLod (0 without mipmaps), so a large reduction averages instead of aliasing: 4×4 taps of
// the full picture, or 2×2 of a level whose texels are already a quarter of the footprint.
precision highp float;

uniform sampler2D uSource;
uniform vec2 uTargetTexel; // 1 / target size
uniform float uSourceLod;

in vec2 vUv;
out vec4 fragColor;

void main() {
  vec3 sum = vec3(0.0);
  for (int y = 0; y < TAPS; y++) {
    for (int x = 0; x < TAPS; x++) {
      vec2 offset = (vec2(float(x), float(y)) - 0.5 * float(TAPS - 1)) / float(TAPS) * uTargetTexel;
      sum += textureLod(uSource, vUv + offset, uSourceLod).rgb;
    }
  }
  fragColor = vec4(sum / float(TAPS * TAPS), 1.0);
}
