// One halving of the bloom pyramid (dual-filter blur, Marius Bjørge, SIGGRAPH 2015: the texel's
// centre and four diagonal bilinear taps half a source texel out, 13 source texels in 5 fetches).
// PREFILTER (the first halving, from the glass pass): only what is above the threshold, with a
// soft knee so that a light fading under it does not pop.
precision highp float;
uniform sampler2D uSource;   // linear RGB (half floats): the glass pass, or the previous level
uniform vec2 uSourceTexel;   // 1 / the source's size
uniform vec2 uThreshold;     // (threshold, knee), linear
in vec2 vUv;
out vec4 fragColor;

#if PREFILTER
vec3 aboveThreshold(vec3 c) {
  float peak = max(max(c.r, c.g), c.b);
  float soft = clamp(peak - uThreshold.x + uThreshold.y, 0.0, 2.0 * uThreshold.y);
  soft = soft * soft / (4.0 * uThreshold.y + 1e-5);
  return c * max(soft, peak - uThreshold.x) / max(peak, 1e-5);
}
#endif

void main() {
  vec2 h = 0.5 * uSourceTexel;
  vec3 c = 4.0 * texture(uSource, vUv).rgb;
  c += texture(uSource, vUv + vec2(-h.x, -h.y)).rgb;
  c += texture(uSource, vUv + vec2(h.x, -h.y)).rgb;
  c += texture(uSource, vUv + vec2(-h.x, h.y)).rgb;
  c += texture(uSource, vUv + vec2(h.x, h.y)).rgb;
  c *= 0.125;
#if PREFILTER
  c = aboveThreshold(c);
#endif
  // a NaN or infinity from the scene would spread over the whole pyramid: drop it here
  if (any(isnan(c)) || any(isinf(c))) c = vec3(0.0);
  fragColor = vec4(c, 1.0);
}
