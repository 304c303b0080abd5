// The HDR path's last pass: the glass pass (linear, half floats) plus its bloom, exposed,
// tone-mapped (three.js's ACES filmic or AgX curve, tonemapping_pars_fragment, pasted in by
// hdrOutput.ts) and encoded to sRGB for the 8-bit canvas, dithered by ±½ of an 8-bit step so that
// the night sky's dark gradients do not band. TONE_MAPPING: 0 none (clip), 1 ACES, 2 AgX.
precision highp float;
uniform sampler2D uGlass;  // view pixels: RGB = the glass pass, linear
uniform sampler2D uBloom;  // half the view's size: RGB = the bloom pyramid's sum, linear
uniform vec2 uViewSize;    // the glass pass's size, pixels
uniform float uBloomWeight; // bloom strength / levels summed (0: no bloom)
out vec4 fragColor;

void main() {
  vec3 color = texelFetch(uGlass, ivec2(gl_FragCoord.xy), 0).rgb;
#if BLOOM
  color += uBloomWeight * texture(uBloom, gl_FragCoord.xy / uViewSize).rgb;
#endif
#if TONE_MAPPING == 1
  color = ACESFilmicToneMapping(color);
#elif TONE_MAPPING == 2
  color = AgXToneMapping(color);
#else
  color = clamp(toneMappingExposure * color, 0.0, 1.0);
#endif
  vec3 encoded = sRGBTransferOETF(vec4(color, 1.0)).rgb;
  // interleaved gradient noise (Jimenez 2014): a fixed pattern, so a still frame stays still
  float noise = fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
  fragColor = vec4(encoded + (noise - 0.5) / 255.0, 1.0);
}
