// The windshield as the driver sees it: the background through dry glass, through the micro-droplet
// layer (weighted by the trail density) and through the drops, refracted as water lenses (paper
// §4.3–4.4). Needs glass.glsl. All colour is linear until the final encode.
precision highp float;

uniform sampler2D uDropMap;     // screen space: RG = drop normal along the tangents (u, v), B = thickness mm, A = coverage
uniform sampler2D uTrailMap;    // glass UV: R = micro-droplet density (1 covered, 0 cleared)
uniform sampler2D uMistMap;     // tiled: RG = micro-droplet normal xy × ½ + ½, B = thickness 0…1, A = coverage
uniform sampler2D uBackground;  // background picture, RGB colour (decoded to linear by the sampler)
uniform sampler2D uBlurFine;    // background UV: RGB = background blurred over ~1/128 of its width
uniform sampler2D uBlurCoarse;  // background UV: RGB = background blurred over ~1/32 of its width
uniform mat4 uViewProjection;   // projection × view of the camera the picture was taken with: direction → picture
uniform vec2 uBackgroundScale;  // cover fit of the picture to the viewport, ≤ 1 per axis
uniform vec2 uRefraction;       // (contrast, brightness) of the refracted image (paper §4.3)
uniform vec3 uMist;             // (amount 0…1, m per tile, texels per tile)
uniform float uSpecular;        // strength of the sun glint focused by the drops (0 = off)
uniform vec3 uSunDirection;     // unit, towards the sun, world
uniform int uDebugView;         // 0 final image, 1 drop normal map, 2 trail map, 3 micro-droplet layer
uniform vec2 uFrit;             // black ceramic border: (solid width, dotted fade width), m

in vec3 vWorld;
in vec2 vSurf;
in vec2 vGlassUv;
in vec3 vNormal;
in vec3 vTangentU;
out vec4 fragColor;

const float WATER_IOR = 1.333;
const float F0_WATER = 0.0204; // ((1.333 − 1) / (1.333 + 1))²
const vec3 INTERIOR = vec3(0.012, 0.011, 0.010); // the dark car interior a rim reflects
const vec3 SUN = vec3(9.0, 8.4, 7.4);

// Picture UV of a world direction: the background is the environment at infinity, laid out as
// the default view camera sees it, so dry glass shows the picture exactly as it is.
vec2 backgroundUv(vec3 direction) {
  vec4 clip = uViewProjection * vec4(direction, 0.0);
  vec2 ndc = clip.xy / max(clip.w, 1e-3);
  return clamp(0.5 * ndc * uBackgroundScale + 0.5, 0.0, 1.0);
}

vec3 background(vec3 direction) {
  return texture(uBackground, backgroundUv(direction)).rgb;
}

// Brightness and contrast of the image seen through water: a lens gathers light from a wider cone
// and looks brighter than its surroundings; contrast pivots about mid-grey.
vec3 graded(vec3 c) {
  const vec3 mid = vec3(0.214); // linear value of sRGB 0.5
  return uRefraction.y * max(mid + (c - mid) * uRefraction.x, 0.0);
}

// What the eye sees along V through a water surface with outward normal n on glass with outward
// normal N. The glass slab has parallel faces, so air → glass → water is one Snell step at the
// flat interface; then water → air leaves through the curved surface. Near the rim the ray meets
// that surface at grazing incidence: Fresnel reflection rises to total internal reflection, which
// sends the ray back into the car, so the rim shows the dark interior.
vec3 throughWater(vec3 V, vec3 N, vec3 n, out float transmittance) {
  vec3 inWater = refract(V, -N, 1.0 / WATER_IOR);
  vec3 outside = refract(inWater, -n, WATER_IOR);
  vec3 reflected = INTERIOR + 0.06 * background(reflect(reflect(inWater, n), N));
  if (dot(outside, outside) < 1e-6) {
    transmittance = 0.0;
    return reflected;
  }
  float c = 1.0 - clamp(dot(outside, n), 0.0, 1.0);
  float fresnel = F0_WATER + (1.0 - F0_WATER) * c * c * c * c * c;
  transmittance = 1.0 - fresnel;
  vec3 color = transmittance * graded(background(outside)) + fresnel * reflected;
  // The sun focused through the lens: a small bright glint where the drop looks straight at it.
  float glint = pow(max(dot(outside, uSunDirection), 0.0), 900.0);
  return color + uSpecular * transmittance * glint * SUN;
}

vec3 linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

// Halftone frit: a solid black band along the edges that breaks into shrinking dots (4 mm pitch);
// where a dot cell is only a few pixels wide the dots give way to their average cover.
// pixel = the pixel's footprint on the glass, m (taken outside any branch).
float frit(vec2 s, float pixel) {
  float edge = min(min(0.5 * uGlassSize.x - abs(s.x), s.y), uGlassSize.y - s.y);
  if (edge > uFrit.x + uFrit.y + pixel) return 0.0;
  float solid = 1.0 - smoothstep(uFrit.x - pixel, uFrit.x + pixel, edge);
  float fade = clamp(1.0 - (edge - uFrit.x) / max(uFrit.y, 1e-4), 0.0, 1.0);
  const float PITCH = 0.004;
  float r = length(fract(s / PITCH) - 0.5);
  float dotRadius = 0.5 * fade * fade;
  float aa = pixel / PITCH;
  float dots = 1.0 - smoothstep(dotRadius - aa, dotRadius + aa, r);
  dots = mix(dots, 3.14159 * dotRadius * dotRadius, smoothstep(0.12, 0.3, aa));
  return max(solid, dots);
}

void main() {
  vec3 V = normalize(vWorld - cameraPosition);
  vec3 N = normalize(vNormal);
  vec3 Tu = normalize(vTangentU);
  vec3 Tv = glassTangentV();

  float pixel = length(fwidth(vSurf)); // footprint of this pixel on the glass, m
  vec4 drop = texelFetch(uDropMap, ivec2(gl_FragCoord.xy), 0);
  float density = texture(uTrailMap, vGlassUv).r;
  vec4 mist = texture(uMistMap, vSurf / uMist.y);
  float mistCover = mist.a * density * uMist.x;

  if (uDebugView == 1) {
    fragColor = vec4(linearToSrgb(drop.a * vec3(0.5 + 0.5 * drop.rg, drop.b / 4.0)), 1.0);
    return;
  }
  if (uDebugView == 2) {
    fragColor = vec4(vec3(density), 1.0);
    return;
  }
  if (uDebugView == 3) {
    fragColor = vec4(mistCover * mix(vec3(0.5), vec3(mist.rg, mist.b), 1.0), 1.0);
    return;
  }

  // dry glass: the slab shifts the ray but keeps its direction
  vec3 color = background(V);

  // micro-droplets: resolved ones refract like the drops, unresolved ones (many per pixel) average
  // the scene around the view direction into a haze
  if (mistCover > 1e-3) {
    vec2 bgUv = backgroundUv(V);
    vec3 haze = 0.45 * texture(uBlurFine, bgUv).rgb + 0.55 * texture(uBlurCoarse, bgUv).rgb;
    haze = uRefraction.y * mix(haze, vec3(dot(haze, vec3(0.2126, 0.7152, 0.0722))), 0.25) * 0.92;
    float texelsPerPixel = pixel / uMist.y * uMist.z;
    float unresolved = smoothstep(0.5, 3.0, texelsPerPixel);
    vec3 mistColor = haze;
    if (unresolved < 1.0) {
      vec2 mn = mist.rg * 2.0 - 1.0;
      vec3 nMist = normalize(mn.x * Tu + mn.y * Tv + sqrt(max(1.0 - dot(mn, mn), 0.0)) * N);
      float t;
      mistColor = mix(throughWater(V, N, nMist, t), haze, unresolved);
    }
    color = mix(color, mistColor, mistCover);
  }

  // drops
  if (drop.a > 0.0) {
    vec3 nDrop = normalize(drop.r * Tu + drop.g * Tv + sqrt(max(1.0 - dot(drop.rg, drop.rg), 0.0)) * N);
    float t;
    vec3 lens = throughWater(V, N, nDrop, t);
    color = mix(color, lens, drop.a);
  }

  color = mix(color, INTERIOR, frit(vSurf, pixel));
  fragColor = vec4(linearToSrgb(color), 1.0);
}
