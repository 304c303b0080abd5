// A drop on the glass, refracting the background as a water lens (paper §4.3–4.4), blended over
// the glass by its coverage (SrcAlpha, OneMinusSrcAlpha). Its surface comes straight from the
// drop's shape (dropShape.glsl), no normal map in between; where drops overlap, the depth test on
// the water thickness lets the thicker one win (union of heights). Only the drops' quads run this,
// not every pixel of the glass.
precision highp float;

#include "lens.glsl"
#include "dropShape.glsl"

in vec2 vLocal;
in vec3 vAxes;
in float vHeight;
in float vEta;
in vec2 vAxis;
in float vCoverageScale;
in float vTip;
flat in vec4 vOutline;
in float vPixels;
in vec3 vView;
in vec2 vSurf;
in vec3 vNormal;
in vec3 vTangentU;
flat in vec3 vAmbient;
in float vBlur;
out vec4 fragColor;

// Steps of the search for where the refracted ray leaves the cap (ballLens.browser.test.ts: the
// image through a drop seen 31° off the glass's normal against a ray-traced one).
const int EXIT_STEPS = 2;

void main() {
  dropOutline = vOutline;
  ambientLight = vAmbient;
  float pixel = length(fwidth(vSurf));
  // a fast drop smeared over the way it went during the exposure: the surface of where the
  // fragment lay in it, by the share of the exposure it was there
  vec2 local = vLocal;
  float exposed = 1.0;
  if (vBlur > 0.0) exposed = motionSmear(vLocal, vAxes, vBlur, local);
  vec4 drop = dropSurfaceShaped(local, vAxes, vHeight, vEta, vAxis, vCoverageScale, vTip);
  drop.a *= exposed;
  vec3 N = normalize(vNormal);
  vec3 V = normalize(vView);
  // The ray enters the water here but leaves the cap where it meets the surface, beside this point
  // when it runs slanted through the water (a view off the glass's normal): the point along the
  // refracted ray whose height over the glass is the cap's there, found by regula falsi (Illinois)
  // between the entry (below the surface) and the apex's height (above it); the ray leaves through
  // that point's normal.
  vec3 Tu = normalize(vTangentU);
  vec3 Tv = glassTangentV();
  vec3 inWater = refract(V, -N, 1.0 / WATER_IOR);
  float rise = max(dot(inWater, N), 0.2); // height gained per unit along the ray
  vec2 across = vec2(dot(inWater, Tu), dot(inWater, Tv));
  vec2 step = vec2(dot(across, vAxis), dot(across, vec2(-vAxis.y, vAxis.x))); // in the drop's frame
  vec4 exit = drop;
  float a = 0.0;
  float fa = drop.z;
  float b = vHeight / rise;
  float fb = dropSurfaceShaped(local + b * step, vAxes, vHeight, vEta, vAxis, vCoverageScale, vTip).z - vHeight;
  for (int k = 0; k < EXIT_STEPS; k++) {
    float c = (a * fb - b * fa) / min(fb - fa, -1e-12);
    exit = dropSurfaceShaped(local + c * step, vAxes, vHeight, vEta, vAxis, vCoverageScale, vTip);
    float fc = exit.z - c * rise;
    if (fc > 0.0) {
      a = c;
      fa = fc;
      fb *= 0.5;
    } else {
      b = c;
      fb = fc;
      fa *= 0.5;
    }
  }
  vec3 nDrop = normalFromTangential(exit.a > 0.0 ? exit.xy : drop.xy, Tu, Tv, N);
  float t;
  vec3 lens = throughWater(V, N, nDrop, t);
  // Small-drop level of detail: a lens a few pixels wide cannot show its image, only its light.
  // Below ~4 px of half-width it becomes a soft point of its refracted average: the blurred scene
  // (the haze, brightened as the image seen through water is) along four directions the lens
  // refracts to, through its surface halfway out in each direction along the glass (an inverted
  // image: the lower half sees the sky above), plus the soft glint; its dark rim fades out with
  // the detail.
  float detail = smoothstep(1.0, 4.0, vPixels);
  vec3 average = vec3(0.0);
  for (int k = 0; k < 4; k++) {
    vec2 slope = 0.55 * vec2(k == 0 ? 1.0 : k == 1 ? -1.0 : 0.0, k == 2 ? 1.0 : k == 3 ? -1.0 : 0.0);
    vec3 seen = refract(inWater, -normalFromTangential(slope, Tu, Tv, N), WATER_IOR);
    average += 0.25 * (hazeColor(backgroundUv(seen)) + uSpecular * 0.02 * pow32(max(dot(seen, uSunDirection), 0.0)) * SUN);
  }
  lens = mix(average, lens, detail);
  float dome = clamp(drop.z / max(vHeight, 1e-9), 0.0, 1.0); // 1 at the apex, 0 at the contact line
  drop.a *= mix(dome, 1.0, detail);
  // the frit hides drops too (the glass under them applied it already)
  lens = mix(lens, INTERIOR, frit(vSurf, pixel));
  fragColor = vec4(linearToSrgb(lens), drop.a);
  gl_FragDepth = dropDepth(drop.z);
  // Discard only now: the background's mip level comes from derivatives across 2×2 pixels, which
  // an early discard of a neighbour would spoil; outside the drop nothing is written, depth
  // included (it would hide a neighbouring drop).
  if (drop.a <= 0.0) discard;
}
