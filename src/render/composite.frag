// The windshield as the driver sees it: the background through dry glass and through the
// micro-droplet layer (weighted by the trail density), paper §4.2; the drops are drawn over it by
// dropLens.frag.
// Software renderers (SwiftShader) run every branch of a shader for every pixel, so what only some
// pixels need is compiled in or out instead: DEBUG_VIEW (0 final image, 1 drop normal map, 2 trail
// map, 3 micro-droplet layer), MIST_RESOLVED (1 when some pixel is small enough to resolve single
// micro-droplets), FRIT (1 on the border strips of the glass mesh, 0 inside) and DROP_MAP (1: the
// drops are refracted here, through the screen-space drop normal map, instead of by dropLens.frag
// over the glass).
precision highp float;

#include "lens.glsl"

uniform sampler2D uDropMap;     // screen space: RG = drop normal along the tangents (u, v), B = thickness mm, A = coverage
uniform sampler2D uTrailMap;    // glass UV (TrailMap.softTexture, 8 bits): R = micro-droplet density (1 covered, 0 cleared), softened; G = the share of glass the droplets cover
uniform sampler2D uMistMap;     // tiled: RG = mean micro-droplet normal xy × ½ + ½ (premultiplied by A), B = thickness 0…1, A = coverage
uniform sampler2D uDryBackground; // background UV: RGB = the picture, linear (above 1 for an HDR picture), ≤ 1 texel per screen pixel
uniform float uMistLod;         // mip level of the micro-droplet map where a texel ≈ a pixel (at the glass centre)
uniform vec3 uMist;             // (amount 0…1, m per tile, texels per tile)
#if WET
uniform sampler2D uWetness;     // glass UV × uWet.xy: R = wetness of the film 0…1 (WetnessMap)
uniform vec4 uWet;              // (glass UV → wetness UV x, y; film strength; one wetness texel in its UV)
#endif
#if BLADE_FILM
uniform sampler2D uBladeFilm;   // per angle round the wiper's pivot (−π…π over x): when the blade last passed, s (BladeFilm)
uniform vec4 uFilmWiper;        // (pivot u m, pivot v m, inner radius m, outer radius m)
uniform vec4 uFilmClock;        // (the renderer's time, s; film strength: the look's wetFilm; arc glare 0 or 1: the HDR path; the view's height, px)
// The film the blade leaves dries in about a second; its streaks, where the rubber edge chatters,
// are thicker and last a few (e-folding times, s).
const float FILM_DRYING = 0.5;
const float STREAK_DRYING = 1.5;
// Streaks: thin arcs at a few radii along the blade, 0.6–1.6 mm wide.
// Arc glare: the film and streaks lie along the blade's arcs, fine parallel lines that scatter a
// light's rays across themselves (as a grating does), so through freshly wiped glass a light is
// drawn out into a line along the radius through the pivot. What is scattered: a fraction
// ARC_GLARE_FRACTION of the light above 1 (the picture's lights, in the HDR path) spread over
// ARC_GLARE_REACH of the view's height either side, falling off as 1 / (d + 2 px).
const float ARC_GLARE_FRACTION = 0.12;
const float ARC_GLARE_REACH = 0.3;
const int ARC_GLARE_TAPS = 10;
// Each tap reads the picture's mip level half as wide as the stretch of line it stands for, so
// that a small light makes a line, not a row of dots.
vec3 arcGlare(vec2 uv, vec2 uvPerPixel, float heightPx) {
  float reach = ARC_GLARE_REACH * heightPx;
  float norm = ARC_GLARE_FRACTION / (2.0 * log((reach + 2.0) / 2.0));
  float texelsPerPixel = length(uvPerPixel * vec2(textureSize(uBackground, 0)));
  vec3 sum = vec3(0.0);
  for (int k = 1; k <= ARC_GLARE_TAPS; k++) {
    float f = float(k) / float(ARC_GLARE_TAPS);
    float d = reach * f * f;
    float width = reach * (2.0 * float(k) - 1.0) / float(ARC_GLARE_TAPS * ARC_GLARE_TAPS);
    float lod = log2(max(0.5 * width * texelsPerPixel, 1.0));
    vec3 ahead = max(textureLod(uBackground, foldUv(uv + uvPerPixel * d), lod).rgb - 1.0, 0.0);
    vec3 behind = max(textureLod(uBackground, foldUv(uv - uvPerPixel * d), lod).rgb - 1.0, 0.0);
    sum += (ahead + behind) * width / (d + 2.0);
  }
  return sum * norm;
}

float bladeStreaks(float radius) {
  float along = (radius - uFilmWiper.z) / max(uFilmWiper.w - uFilmWiper.z, 1e-3);
  float sum = 0.0;
  for (int k = 0; k < 5; k++) {
    float at = fract(0.137 + 0.618034 * float(k) + 0.05 * sin(float(k) * 7.3));
    float width = (0.0006 + 0.001 * fract(0.37 * float(k) + 0.11)) / max(uFilmWiper.w - uFilmWiper.z, 1e-3);
    float x = (along - at) / width;
    sum += exp(-x * x);
  }
  return sum;
}
#endif

in vec3 vBackground;
in vec2 vSurf;
flat in vec3 vAmbient;
#if MIST_RESOLVED || DROP_MAP
in vec3 vView;
in vec3 vNormal;
in vec3 vTangentU;
#endif
out vec4 fragColor;

// The micro-droplet normal under this pixel (unit, world). The map stores the mean normal over a
// texel, dry parts counting as 0 (premultiplied by coverage, which survives mipmapping), so divide by
// the coverage to get the water's own slope.
#if MIST_RESOLVED
vec3 mistNormal(vec4 mist, vec3 Tu, vec3 Tv, vec3 N) {
  vec2 mn = (mist.rg * 2.0 - 1.0) / max(mist.a, 0.02);
  float len2 = dot(mn, mn);
  if (len2 > 1.0) mn *= inversesqrt(len2);
  return normalFromTangential(mn, Tu, Tv, N);
}
#endif

// Unresolved micro-droplets are a diffuser, not a veil of grains: each droplet is a strong lens
// (caps of ~100°) that spreads the light it catches over tens of degrees, while the light between
// droplets passes straight. So the view through them is the sharp picture, weakened by the share
// of the glass the droplets cover (the map's mean coverage × the trail density × the look's
// amount, × a slow patchiness; TrailMap.softTexture), plus that light spread out: half of
// it over a few degrees (the haze, lens.glsl hazeColor: a narrow and a wide blur) and half over
// the whole view (the picture's mean). That lowers the contrast, softens edges into a ramp, lifts
// dark areas a little and grows halos round lights; nothing is absorbed.
const float WIDE_SCATTER = 0.5;

// Sub-millimetre droplets (issue 24, item 5): the rain's smallest impacts, resolved one by one
// where a pixel is no wider than a few of them. On a grid of SUB_CELL cells, a cell holds one for
// its lifetime (uSubDrops.y, s: until it merges into the mist or a running drop takes it), then a
// new one somewhere else in it, each with probability uSubDrops.x: the rain's rate of such impacts
// × the lifetime × a cell's area, so that more rain shows more of them. Each appears and fades
// over a tenth of its life, and only where the trail map says the glass is covered (the trail
// refilling after a drop or the blade brings them back one by one).
uniform vec4 uSubDrops;          // (probability per cell and life, lifetime s, renderer time s, defocus radius px: focus 'road')
const float SUB_CELL = 0.002;    // m
float subHash(vec3 p) {
  return fract(sin(dot(p, vec3(12.9898, 78.233, 37.719))) * 43758.5453);
}
// The droplets' cover at s (glass, m) for a pixel `pixel` m wide, 0…1: one per cell at most,
// 0.1–0.35 mm in radius, drawn at least most of a pixel wide, their cover scaled by the area ratio.
float subDroplets(vec2 s, float pixel, float density) {
  vec2 cell = floor(s / SUB_CELL);
  float phase = uSubDrops.z / uSubDrops.y + subHash(vec3(cell, 0.5));
  float life = floor(phase);
  float age = phase - life;
  vec3 key = vec3(cell, life);
  if (subHash(key + 1.7) >= uSubDrops.x) return 0.0;
  float radius = mix(0.0001, 0.00035, subHash(key + 2.3));
  float drawn = max(radius, 0.6 * pixel);
  vec2 centre = (cell + mix(vec2(0.2), vec2(0.8), vec2(subHash(key + 3.1), subHash(key + 4.9)))) * SUB_CELL;
  float r = length(s - centre);
  float cover = clamp((drawn - r) / max(pixel, 1e-6) + 0.5, 0.0, 1.0) * (radius * radius) / (drawn * drawn);
  // defocused (focus 'road'), a droplet's light spreads over the lens's disc: its contrast falls
  // with the disc's area, and a tenth of a millimetre under a disc of millimetres is gone
  float blur = uSubDrops.w * pixel;
  cover *= radius * radius / (radius * radius + blur * blur);
  // born once the trail map has refilled past its own share, fading in and out
  float present = step(subHash(key + 5.3), density) * smoothstep(0.0, 0.1, age) * (1.0 - smoothstep(0.9, 1.0, age));
  return cover * present;
}

void main() {
  ambientLight = vAmbient;
  float pixel = length(fwidth(vSurf)); // footprint of this pixel on the glass, m
  vec2 bgUv = pictureUv(vBackground);
  vec2 trail = texture(uTrailMap, glassUv(vSurf)).rg;
  float density = trail.r;
  float scattered = trail.g * uMist.x;
#if MIST_RESOLVED || DEBUG_VIEW == 3
  // The micro-droplet map at one mip level for the whole glass, the level of the glass centre's
  // pixel footprint: one bilinear fetch instead of a trilinear anisotropic one (the levels share
  // their mean coverage, so a level a bit off shows a finer or coarser grain, never a seam).
  vec4 mist = textureLod(uMistMap, vSurf / uMist.y, uMistLod);
  float mistCover = mist.a * density * uMist.x;
#endif

#if DEBUG_VIEW == 1
  vec4 drop = texelFetch(uDropMap, ivec2(gl_FragCoord.xy), 0);
  fragColor = vec4(linearToSrgb(drop.a * vec3(0.5 + 0.5 * drop.rg, drop.b / 4.0)), 1.0);
#elif DEBUG_VIEW == 2
  fragColor = vec4(vec3(density), 1.0);
#elif DEBUG_VIEW == 3
  fragColor = vec4(mistCover * vec3(mist.rg, mist.b), 1.0);
#else
  // dry glass: the slab shifts the ray but keeps its direction
  vec3 dry = texture(uDryBackground, bgUv).rgb;
  vec3 color = dry;
  vec3 mistColor = mix(hazeColor(bgUv), uRefraction.y * ambientLight, WIDE_SCATTER);
  color = mix(color, mistColor, scattered);
#if MIST_RESOLVED
  // zoomed in until single micro-droplets are pixels wide: each refracts like a drop, over the
  // picture (the diffuser above is what they average to when they are not resolved)
  float texelsPerPixel = pixel / uMist.y * uMist.z;
  float resolved = 1.0 - smoothstep(0.5, 3.0, texelsPerPixel);
  vec3 N = normalize(vNormal);
  float t;
  vec3 lens = throughWater(normalize(vView), N, mistNormal(mist, normalize(vTangentU), glassTangentV(), N), t);
  vec3 droplets = mix(dry, lens, mistCover);
  color = mix(color, droplets, resolved);
#endif
#if BLADE_FILM
  {
    // behind the blade: a film that dries in about a second, thicker streaks that last longer;
    // it softens and slightly bends the view, its streaks more than the rest
    vec2 fromPivot = vSurf - uFilmWiper.xy;
    float radius = length(fromPivot);
    float age = uFilmClock.x - texture(uBladeFilm, vec2(atan(fromPivot.y, fromPivot.x) / 6.2831853 + 0.5, 0.5)).r;
    float onBlade = step(uFilmWiper.z, radius) * step(radius, uFilmWiper.w);
    float streak = age < 6.0 * STREAK_DRYING ? bladeStreaks(radius) * exp(-age / STREAK_DRYING) : 0.0;
    float film = onBlade * (0.35 * exp(-age / FILM_DRYING) + 0.6 * streak);
    vec2 bend = 0.01 * vec2(dFdx(film), dFdy(film));
    vec3 filmView = mix(texture(uDryBackground, bgUv + bend).rgb, mistColor, 0.4);
    color = mix(color, filmView, clamp(film * uFilmClock.y, 0.0, 1.0));
    // the radius through the pivot, one screen pixel long, in the picture's UV
    mat2 surfPerPixel = mat2(dFdx(vSurf), dFdy(vSurf));
    vec2 radialPx = inverse(surfPerPixel) * (fromPivot / max(radius, 1e-6));
    vec2 uvPerPixel = mat2(dFdx(bgUv), dFdy(bgUv)) * (radialPx / max(length(radialPx), 1e-6));
    if (uFilmClock.z > 0.0 && film > 0.002) color += film * uFilmClock.y * arcGlare(bgUv, uvPerPixel, uFilmClock.w);
  }
#endif
  if (uSubDrops.x > 0.0 && pixel < 0.0015) {
    // each a tiny lens: the scene behind it gathered a little brighter, as the small drops' points
    float sub = subDroplets(vSurf, pixel, density);
    color = mix(color, mistColor * 1.25 + 0.02 * ambientLight, sub);
  }
#if WET
  // Hydrophilic glass has no Lotus effect: a running drop leaves a film, not clean glass. The film
  // is thickest where it was just laid and thins as it dries, so its edges are slopes that bend
  // the view a little (a UV shift along the wetness gradient); water scatters and absorbs a
  // little, so the path reads darker and a little hazy (the film's look: the look's wetFilm).
  vec2 wetUv = glassUv(vSurf) * uWet.xy;
  float wet = texture(uWetness, wetUv).r;
  vec2 slope = vec2(texture(uWetness, wetUv + vec2(uWet.w, 0.0)).r - texture(uWetness, wetUv - vec2(uWet.w, 0.0)).r,
                    texture(uWetness, wetUv + vec2(0.0, uWet.w)).r - texture(uWetness, wetUv - vec2(0.0, uWet.w)).r);
  vec3 film = texture(uDryBackground, bgUv - 0.003 * slope).rgb;
  film = mix(film, mistColor, 0.3) * 0.82;
  color = mix(color, film, clamp(wet * uWet.z, 0.0, 1.0));
#endif
#if DROP_MAP
  // the drops of the normal map: the same water lens as dropLens.frag, blended by coverage in
  // linear light. Computed for every pixel (no branch): the refracted fetch takes its mip level
  // from derivatives across 2×2 pixels, undefined in a branch that only some of them take.
  vec4 drop = texelFetch(uDropMap, ivec2(gl_FragCoord.xy), 0);
  vec3 Nd = normalize(vNormal);
  vec3 nDrop = normalFromTangential(drop.xy, normalize(vTangentU), glassTangentV(), Nd);
  float tDrop;
  vec3 dropColor = throughWater(normalize(vView), Nd, nDrop, tDrop);
  color = mix(color, dropColor, clamp(drop.a, 0.0, 1.0));
#endif
#if FRIT
  color = mix(color, INTERIOR, frit(vSurf, pixel));
#endif
  fragColor = vec4(linearToSrgb(color), 1.0);
#endif
}
