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

// Where a ray that enters the water at `local` (the drop's frame, m), going `step` along the glass
// and `rise` out of it per unit, leaves the cap. The cap (dropShape.glsl) is a sphere in units of
// the contact ellipse's semi-axes and of the apex height over η, so the exit is a ray-sphere
// intersection, on the half (front or rear semi-axis) it lands in; the rear tip and a pinned
// outline's harmonics are left out of it (they reshape the rim, where little is seen through).
vec2 sphereExit(vec2 local, vec2 step, float rise, float a, float b, float height, float eta) {
  float rho = (1.0 + eta * eta) / (2.0 * eta);
  vec3 o = vec3(local.x / a, local.y / b, rho - eta);
  vec3 d = vec3(step.x / a, step.y / b, rise * eta / height);
  float p = dot(o, d);
  float dd = dot(d, d);
  return local + step * ((-p + sqrt(max(p * p - dd * (dot(o, o) - rho * rho), 0.0))) / dd);
}

vec2 capExit(vec2 local, vec2 step, float rise, vec3 axes, float height, float eta) {
  vec2 at = sphereExit(local, step, rise, local.x >= 0.0 ? axes.x : axes.y, axes.z, height, eta);
  // a ray that crosses into the other half leaves through that half's sphere
  if ((at.x >= 0.0) != (local.x >= 0.0)) at = sphereExit(local, step, rise, at.x >= 0.0 ? axes.x : axes.y, axes.z, height, eta);
  return at;
}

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
  // when it runs slanted through the water (a view off the glass's normal): it leaves through
  // that point's normal.
  vec3 Tu = normalize(vTangentU);
  vec3 Tv = glassTangentV();
  vec3 inWater = refract(V, -N, 1.0 / WATER_IOR);
  vec2 across = vec2(dot(inWater, Tu), dot(inWater, Tv));
  vec2 step = vec2(dot(across, vAxis), dot(across, vec2(-vAxis.y, vAxis.x))); // in the drop's frame
  // (a drop a few pixels wide shows its light, not its image, below: it is left as it is)
  vec2 tangential = drop.xy;
  if (vPixels > 1.0) {
    vec4 exit = dropSurfaceShaped(capExit(local, step, max(dot(inWater, N), 0.05), vAxes, vHeight, vEta), vAxes, vHeight, vEta, vAxis, vCoverageScale, vTip);
    if (exit.a > 0.0) tangential = exit.xy;
  }
  vec3 nDrop = normalFromTangential(tangential, Tu, Tv, N);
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
