// Road spray: two plumes off the rear wheels that rise, widen and merge further behind the car,
// churned by noise that moves up and back with time. Lit by the overcast sky (uColour) and, at
// night, by the car's own tail lamps (uLampColour, scattered most near them). Fogged like the scene.
#include <common>
#include <fog_pars_fragment>
#include "noise.glsl"
uniform float uTime;
uniform float uDensity; // peak opacity: the car's speed and the water on the road (Traffic.setWeather)
uniform vec3 uColour;
uniform vec3 uLampColour;
uniform vec2 uLamp; // the tail lamps: half their spacing, their height, m
varying vec2 vSheetPosition;
varying vec3 vSheet;

void main() {
  vec2 p = vSheetPosition;
  float behind = vSheet.b;
  float spread = 0.25 + 0.4 * behind;
  float wheelX = 0.8 + 0.15 * behind;
  float plumes = exp(-pow((abs(p.x) - wheelX) / spread, 2.0)) + 0.5 * behind * exp(-pow(p.x / (0.8 + 0.5 * behind), 2.0));
  float height = 0.35 + 0.75 * behind;
  float vertical = exp(-p.y / height) * smoothstep(0.0, 0.06, p.y);
  vec3 q = vec3(p.x * 2.4, p.y * 2.8 - uTime * 1.8, uTime * 0.9 + vSheet.g * 11.0);
  float churn = 0.55 * valueNoise(q) + 0.3 * valueNoise(q * 2.3 + 3.1) + 0.15 * valueNoise(q * 5.3 + 7.7);
  float density = uDensity * vSheet.r * plumes * vertical * smoothstep(0.2, 0.8, churn);
  vec2 toLamp = vec2(abs(p.x) - uLamp.x, p.y - uLamp.y);
  vec3 colour = uColour + uLampColour * exp(-dot(toLamp, toLamp) / (0.18 + 0.5 * behind)) * (1.0 - 0.6 * behind);
  gl_FragColor = vec4(colour, clamp(density, 0.0, 0.9));
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
  #include <fog_fragment>
}
