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
  vec3 nDrop = normalFromTangential(drop.xy, normalize(vTangentU), glassTangentV(), N);
  vec3 V = normalize(vView);
  float t;
  vec3 lens = throughWater(V, N, nDrop, t);
  // Small-drop level of detail: a lens a few pixels wide cannot show its image, only its light.
  // Below ~4 px of half-width it becomes a soft point of its refracted average: the blurred scene
  // (the haze, brightened as the image seen through water is) along four directions the lens
  // refracts to, through its surface halfway out in each direction along the glass (an inverted
  // image: the lower half sees the sky above), plus the soft glint; its dark rim fades out with
  // the detail.
  float detail = smoothstep(1.0, 4.0, vPixels);
  vec3 inWater = refract(V, -N, 1.0 / WATER_IOR);
  vec3 Tu = normalize(vTangentU);
  vec3 Tv = glassTangentV();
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
