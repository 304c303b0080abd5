// One layer of the falling rain (road/rain.ts): the drops in a slab of air around a plane
// uDistance m ahead of the eye, drawn as the streaks they leave over the exposure. A grid of cells
// on the plane falls with the rain; a cell holds a streak with probability uShown, its drop's
// diameter drawn from Marshall–Palmer (slope uLambda, above D_MIN) and falling at the Atlas (1973)
// terminal speed, blown across by the wind and moving outward from the heading as the car drives
// into it (speed × offset / distance). A streak's opacity is that of a drop smeared over its
// length (Garg & Nayar: it covers each point it crosses for D / v of the exposure), narrower than a
// pixel the less, times the drops the streak stands for (uPerStreak).
#include "noise.glsl"
uniform vec2 uResolution;
uniform vec2 uTanHalf;     // tan of half the field of view across and up
uniform float uDistance;   // m
uniform float uHeading;    // how far above the view's centre the heading is, m on the plane
uniform vec2 uCell;        // m on the plane
uniform float uTime;       // s
uniform float uSpeed;      // the car's, m/s
uniform float uWind;       // across the view, m/s
uniform float uExposure;   // s
uniform float uLambda;     // Marshall–Palmer slope, 1/mm
uniform float uShown;      // probability that a cell shows a streak
uniform float uPerStreak;  // drops one streak stands for
uniform float uSeed;
uniform vec3 uRadiance;    // a drop's radiance: the sky it refracts (and the lights, at night)
uniform vec3 uHeadlight;   // at night, the radiance of a drop lit by our own headlights 1 m ahead; 0 by day

const float D_MIN = 0.5; // mm: smaller drops make no visible streak
const float V_CELLS = 1.0 / 3.0;

float fallSpeed(float diameter) {
  return max(9.65 - 10.3 * exp(-0.6 * diameter), 0.3);
}

vec2 imageVelocity(vec2 point, float fall) {
  return vec2(uWind, -fall) + vec2(point.x, point.y - uHeading) * (uSpeed / uDistance);
}

// the grid falls at the speed of a typical drop; each streak's own speed sets its length
float gridFall() { return fallSpeed(D_MIN + 1.0 / uLambda); }

void streak(vec2 cell, vec2 q, float pixel, inout float transmit, inout vec3 light) {
  vec3 h = vec3(hash13(vec3(cell, uSeed)), hash13(vec3(cell, uSeed + 17.0)), hash13(vec3(cell.yx, uSeed + 31.0)));
  if (h.x > uShown) return;
  float diameter = min(D_MIN - log(max(1.0 - h.y, 1e-4)) / uLambda, 6.0);
  vec2 offset = vec2(uWind, -gridFall()) * uTime;
  vec2 head = (cell + vec2(0.15 + 0.7 * h.z, fract(h.x * 37.1 + h.y * 11.3))) * uCell + offset;
  vec2 velocity = imageVelocity(head, fallSpeed(diameter));
  vec2 way = velocity * uExposure;
  float length2 = max(dot(way, way), 1e-8);
  float t = clamp(dot(head - q, way) / length2, 0.0, 1.0);
  float distance = length(head - t * way - q);
  float d = diameter * 1e-3;
  float width = max(d, pixel);
  float cover = 1.0 - smoothstep(0.5 * (width - pixel), 0.5 * (width + pixel), distance);
  float opacity = min(d / sqrt(length2 + d * d) * (d / width) * uPerStreak, 1.0) * cover;
  vec2 angle = head / uDistance;
  float beam = exp(-pow(angle.x / 0.35, 2.0) - pow((angle.y + 0.12) / 0.12, 2.0)) / (uDistance * uDistance);
  light += transmit * opacity * (uRadiance + uHeadlight * beam);
  transmit *= 1.0 - opacity;
}

void main() {
  vec2 ndc = gl_FragCoord.xy / uResolution * 2.0 - 1.0;
  vec2 q = ndc * uTanHalf * uDistance;
  float pixel = 2.0 * uTanHalf.y * uDistance / uResolution.y;
  vec2 offset = vec2(uWind, -gridFall()) * uTime;
  vec2 way = imageVelocity(q, gridFall()) * uExposure;
  float transmit = 1.0;
  vec3 light = vec3(0.0);
  vec2 last = vec2(1e9);
  // the streak through q has its head on the way ahead of q: the cells along it, each once
  for (float k = 0.0; k <= 1.0; k += V_CELLS) {
    vec2 cell = floor((q + k * way - offset) / uCell);
    if (cell == last) continue;
    last = cell;
    streak(cell, q, pixel, transmit, light);
  }
  gl_FragColor = vec4(light / max(1.0 - transmit, 1e-4), 1.0 - transmit);
}
