// Overcast rain sky: a dark-grey zenith fading to a bright misty horizon (the fog colour), with
// soft cloud mottling from value noise. The camera never turns, so the road scene draws this once
// into a screen-sized cache and, with SKY_CACHED defined, the dome only copies its pixel from it.
#ifdef SKY_CACHED
uniform sampler2D uSkyCache;
#endif
uniform vec3 uSkyZenith;
uniform vec3 uSkyHorizon;

varying vec3 vDirection;

#include "noise.glsl"

void main() {
  #ifdef SKY_CACHED
  gl_FragColor = texelFetch(uSkyCache, ivec2(gl_FragCoord.xy), 0);
  return;
  #endif
  vec3 direction = normalize(vDirection);
  float elevation = max(direction.y, 0.0);
  // clouds stretched horizontally, flattening towards the horizon
  vec3 cloudPoint = vec3(direction.x, direction.y * 2.5, direction.z) / (elevation + 0.25) * 2.0;
  float clouds = 0.5 * valueNoise(cloudPoint) + 0.3 * valueNoise(cloudPoint * 2.7) +
                 0.2 * valueNoise(cloudPoint * 6.1);
  vec3 colour = mix(uSkyHorizon, uSkyZenith, smoothstep(0.0, 0.55, elevation));
  colour *= 1.0 + (clouds - 0.5) * 0.5 * smoothstep(0.0, 0.12, elevation);
  gl_FragColor = vec4(colour, 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}
