// Wet road, shoulders and grass, shaded procedurally. Lane paint is box-filtered with fwidth so it
// does not shimmer in the distance; reflections are a Fresnel-weighted sky plus tail-light streaks.
// Two variants: GROUND_ASPHALT for the carriageway (ASPHALT_LEFT ≤ x ≤ ASPHALT_RIGHT), without it
// for the verges and grass either side, which need no paint, water or streaks (the ground is split
// into those strips so that each pixel runs only its own part: SwiftShader runs every line).
#include <common>
#include <fog_pars_fragment>

const float LOG2E = 1.4426950408889634;

// uNoise: 8 m across × 24 m along of road (tiling), r = fine grain (repeating every 4 m), g =
// large blotches, b = medium mottling (repeating every 8 × 6 m); one fetch for all three.
// uTravel wraps at a multiple of 24 and 18.
uniform sampler2D uNoise;
// Distance travelled along the road, m, wrapped to a multiple of every pattern period.
uniform float uTravel;
uniform vec3 uSkyZenith;
uniform vec3 uSkyHorizon;
uniform vec3 uAmbient;
// Per car ahead: x of its left and right tail lamp, z of both, and 1 / (0.22 × its distance ahead),
// the inverse length of its lamps' streaks (precomputed: only a few cars, many pixels).
uniform vec4 uCarLamps[CAR_COUNT];
uniform vec3 uLightColor;
#ifdef NIGHT
// The median's street lamps (one every uLampHead.z m of road, at along-road s ≡ 0): their heads at
// x = uLampHead.x, uLampHead.y above the road; uLampLight = their light colour × the illuminance
// straight below a head (linear, ≫ the ambient).
uniform vec3 uLampHead;
uniform vec3 uLampLight;
// What the wet road's gloss spreads of a lamp's radiance (linear): its lobe is wider than the lamp.
uniform vec3 uLampGlow;
#endif

varying vec3 vWorld;

// Lateral layout, m (x grows to the right; the car drives towards −z).
const float LANE_LINE_HALF = 0.075;
const float LEFT_EDGE_LINE = -3.6;
const float RIGHT_EDGE_LINE = 3.6;
const float ASPHALT_LEFT = -4.7;
const float ASPHALT_RIGHT = 6.1;
const float VERGE_WIDTH = 0.9;
// Dashed lane divider: DASH m of paint every DASH_PERIOD m.
const float DASH = 6.0;
const float DASH_PERIOD = 18.0;

// Box-filtered pulse |x| < h, for a filter width w.
float pulse(float x, float h, float w) {
  return (clamp(x + 0.5 * w, -h, h) - clamp(x - 0.5 * w, -h, h)) / w;
}

// Integral of the dash pattern (1 on [0, DASH) of each period) from 0 to t.
float dashIntegral(float t) {
  return floor(t / DASH_PERIOD) * DASH + clamp(mod(t, DASH_PERIOD), 0.0, DASH);
}

float dashes(float s, float w) {
  return (dashIntegral(s + 0.5 * w) - dashIntegral(s - 0.5 * w)) / w;
}

#ifdef GROUND_ASPHALT
// Both of a car's lamps mirrored at this point: exp(-along) × exp(-(dx / width)²), evaluated as
// one exponential per lamp.
float streak(vec4 car) {
  float dz = vWorld.z - car.z;                 // > 0 between the lamps and the viewer
  float along = dz > 0.0 ? dz * car.w : dz * dz * 8.0;
  float width = 0.09 + 0.006 * max(dz, 0.0);
  float inverseWidth2 = 1.0 / (width * width);
  float left = vWorld.x - car.x;
  float right = vWorld.x - car.y;
  return exp2(-LOG2E * (along + left * left * inverseWidth2)) +
         exp2(-LOG2E * (along + right * right * inverseWidth2));
}
#endif

#ifdef NIGHT
// Illuminance from a lamp `dz` m along the road (point source: inverse square × cosine, E0 h³/r³).
float lampPool(float dx, float dz) {
  float h = uLampHead.y;
  float r2 = dx * dx + dz * dz + h * h;
  return h * h * h * inversesqrt(r2 * r2 * r2);
}

// A lamp's share by its distance along the road: whole within 1.5 periods, none beyond 2.5.
float lampWeight(float dz, float period) {
  return 1.0 - smoothstep(1.5 * period, 2.5 * period, abs(dz));
}

// The wet road's glossy reflection of the lamp `dz` m along from this point: a narrow Phong lobe
// (~2° wide) about the mirror direction, which grazing incidence stretches into a streak towards
// the viewer.
float lampGloss(vec3 mirrored, float dz) {
  vec3 toLamp = normalize(vec3(uLampHead.x - vWorld.x, uLampHead.y, dz));
  return exp2(1500.0 * (dot(mirrored, toLamp) - 1.0));
}
#endif

vec3 skyAt(float elevation) {
  return mix(uSkyHorizon, uSkyZenith, smoothstep(0.0, 0.7, elevation));
}

void main() {
  float x = vWorld.x;
  // along-road coordinate fixed to the asphalt: a mark at s stays put on the road as we drive
  float s = uTravel - vWorld.z;

  vec3 noise = texture2D(uNoise, vec2(x / 8.0, s / 24.0)).rgb;
  float grain = noise.r;
  float mottle = noise.b;

#ifdef GROUND_ASPHALT
  // the carriageway, ASPHALT_LEFT ≤ x ≤ ASPHALT_RIGHT: asphalt, paint, water, reflected lights
  vec2 fw = max(fwidth(vec2(x, s)), vec2(1e-4));
  float blotch = noise.g;

  vec3 albedo = vec3(0.055, 0.056, 0.058) * (0.75 + 0.5 * grain) * (0.8 + 0.35 * mottle);
  // patched / worn areas a little lighter
  albedo *= mix(1.0, 1.25, smoothstep(0.62, 0.7, blotch));

  // --- paint: solid edge lines, dashed divider --------------------------------------------------
  float paint = pulse(x - LEFT_EDGE_LINE, LANE_LINE_HALF, fw.x) +
                pulse(x - RIGHT_EDGE_LINE, LANE_LINE_HALF, fw.x) +
                pulse(x, LANE_LINE_HALF, fw.x) * dashes(s, fw.y);
  paint = clamp(paint * (0.75 + 0.25 * grain), 0.0, 1.0); // worn
  albedo = mix(albedo, vec3(0.7, 0.7, 0.66), paint);

  // --- water ----------------------------------------------------------------------------------
  // wheel ruts hold a film of water; puddles where the blotch noise is high
  float rutWidth = max(fw.x, 0.3);
  float ruts = pulse(abs(x + 1.8) - 0.85, 0.25, rutWidth) + pulse(abs(x - 1.8) - 0.85, 0.25, rutWidth);
  float puddles = smoothstep(0.58, 0.85, blotch);
  float wet = max((0.28 + 0.1 * ruts + 0.45 * puddles) * (0.85 + 0.3 * grain), 0.1);
#else
  // either side of it: the gravel verge, then grass; damp (no paint, no standing water)
  float vergeMask = step(ASPHALT_LEFT - VERGE_WIDTH, x) * step(x, ASPHALT_RIGHT + VERGE_WIDTH);
  vec3 gravel = vec3(0.09, 0.085, 0.075) * (0.6 + 0.8 * grain);
  vec3 grass = mix(vec3(0.028, 0.045, 0.02), vec3(0.06, 0.055, 0.03), mottle) * (0.7 + 0.6 * grain);
  vec3 albedo = mix(grass, gravel, vergeMask);
  const float paint = 0.0;
  const float wet = 0.1;
#endif

  vec3 toEye = cameraPosition - vWorld;
  float cosTheta = clamp(toEye.y * inversesqrt(dot(toEye, toEye)), 0.0, 1.0);
  float grazing = 1.0 - cosTheta;
  float grazing2 = grazing * grazing;
  float fresnel = 0.02 + 0.98 * (grazing2 * grazing2 * grazing);
  float reflectance = clamp(fresnel * wet, 0.0, 0.7) * (1.0 - 0.7 * paint);

#ifdef NIGHT
  // The lamps within two and a half periods along the road, the outer ones faded out: the set
  // moves on by one lamp where the nearest changes (half-way between two), and the lamp that
  // enters or leaves then has weight 0, so the light has no seam across the road. (The nearest
  // lamp and the next one beyond it alone switched the second lamp from behind to ahead right
  // abreast of the nearest: the wet road's gloss of it jumped there, a hard line across the road.)
  float period = uLampHead.z;
  float dz0 = period * floor(s / period + 0.5) - s; // along −z from this point to the nearest lamp, m
  float dx = uLampHead.x - x;
  float pool = 0.0;
  for (int k = -2; k <= 2; k++) {
    float dz = dz0 + float(k) * period;
    pool += lampWeight(dz, period) * lampPool(dx, dz);
  }
  vec3 light = uAmbient + uLampLight * pool;
#else
  vec3 light = uAmbient;
#endif
  vec3 colour = albedo * light * (1.0 - reflectance) + skyAt(cosTheta) * reflectance;
#if defined(NIGHT) && defined(GROUND_ASPHALT)
  // the world's −z is the road's +s: a lamp dz along the road lies at world z offset −dz
  vec3 mirrored = reflect(-normalize(toEye), vec3(0.0, 1.0, 0.0));
  float gloss = 0.0;
  for (int k = -2; k <= 2; k++) {
    float dz = dz0 + float(k) * period;
    gloss += lampWeight(dz, period) * lampGloss(mirrored, -dz);
  }
  colour += uLampGlow * reflectance * gloss;
#endif

#ifdef GROUND_ASPHALT
  // tail lights mirrored in the wet asphalt: a streak from below each lamp towards the viewer.
  // STREAK_CARS is STREAK(i) for each car whose streaks can reach this strip of the carriageway
  // (the road scene splits it across where they do), e.g. STREAK(1) STREAK(2).
  float streaks = 0.0;
  #define STREAK(i) streaks += streak(uCarLamps[i]);
  STREAK_CARS
  colour += uLightColor * streaks * (0.25 + wet) * 0.6;
#endif

  gl_FragColor = vec4(colour, 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
  #include <fog_fragment>
}
