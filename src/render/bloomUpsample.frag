// One doubling of the bloom pyramid (dual filter: eight bilinear taps on a ring around the texel),
// added onto the finer level (blending One, One), so the finest level ends up holding every
// level's blur at once.
precision highp float;
uniform sampler2D uSource;   // the coarser level, linear RGB (half floats)
uniform vec2 uSourceTexel;   // 1 / the coarser level's size
in vec2 vUv;
out vec4 fragColor;

void main() {
  vec2 h = 0.5 * uSourceTexel;
  vec3 c = texture(uSource, vUv + vec2(-2.0 * h.x, 0.0)).rgb;
  c += texture(uSource, vUv + vec2(2.0 * h.x, 0.0)).rgb;
  c += texture(uSource, vUv + vec2(0.0, -2.0 * h.y)).rgb;
  c += texture(uSource, vUv + vec2(0.0, 2.0 * h.y)).rgb;
  c += 2.0 * texture(uSource, vUv + vec2(-h.x, -h.y)).rgb;
  c += 2.0 * texture(uSource, vUv + vec2(h.x, -h.y)).rgb;
  c += 2.0 * texture(uSource, vUv + vec2(-h.x, h.y)).rgb;
  c += 2.0 * texture(uSource, vUv + vec2(h.x, h.y)).rgb;
  fragColor = vec4(c / 12.0, 1.0);
}
