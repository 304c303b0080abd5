// The falling rain (road/rain.ts): one instance per streak, a thin quad between where its drop was
// at the start of the exposure and where it is now, in a box of air ahead of the eye (uBox: near
// and far depth, m) that the drops fall through and the car drives into; a drop that leaves it
// comes back in at the far end or the top, as a new drop. Positions are world offsets from the eye
// (the mesh sits at the camera), so the fall is vertical and the approach along the road.
attribute vec2 corner;      // x: 0 at the tail, 1 at the head; y: −1 or 1 across
attribute vec4 seed;        // per drop, uniform in [0, 1)
uniform vec2 uResolution;
uniform vec2 uTanHalf;      // tan of half the field of view across and up
uniform vec2 uBox;          // near and far depth of the box of air, m
uniform float uTime;
uniform float uSpeed;       // the car's, m/s
uniform float uWind;        // across, m/s
uniform float uExposure;    // s
uniform float uLambda;      // Marshall–Palmer slope, 1/mm
uniform float uPerStreak;   // drops one streak stands for
uniform float uShown;       // fraction of the instances drawn
uniform float uEyeHeight;   // m: no drop below the road
uniform vec3 uRadiance;
uniform vec3 uHeadlight;
varying float vAcross;      // px from the streak's middle line
varying float vHalfWidth;   // px: the drop's half width, at least half a pixel
varying float vOpacity;
varying vec3 vRadiance;

const float D_MIN = 0.5; // mm: smaller drops make no visible streak

float fallSpeed(float diameter) {
  return max(9.65 - 10.3 * exp(-0.6 * diameter), 0.3); // Atlas et al. (1973), m/s
}

void main() {
  vOpacity = 0.0;
  vAcross = 0.0;
  vHalfWidth = 0.5;
  vRadiance = vec3(0.0);
  gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // off screen unless drawn
  if (seed.w >= uShown) return;
  float diameter = min(D_MIN - log(max(1.0 - seed.w / max(uShown, 1e-6), 1e-4)) / uLambda, 6.0);
  float fall = fallSpeed(diameter);
  float depthSpan = uBox.y - uBox.x;
  // the box's cross-section is the view's at its far end, so that every drop that can be seen is in it
  vec2 half_ = uTanHalf * uBox.y * 1.05;
  float top = half_.y;
  float height = top + uEyeHeight;
  float z = uBox.y - fract(seed.z + uSpeed * uTime / depthSpan) * depthSpan;
  float x = (fract(seed.x + uWind * uTime / (2.0 * half_.x)) * 2.0 - 1.0) * half_.x;
  float y = top - fract(seed.y + fall * uTime / height) * height;
  vec3 head = vec3(x, y, -z);
  vec3 velocity = vec3(uWind, -fall, uSpeed);
  vec3 tail = head - velocity * uExposure;
  vec4 clipHead = projectionMatrix * modelViewMatrix * vec4(head, 1.0);
  vec4 clipTail = projectionMatrix * modelViewMatrix * vec4(tail, 1.0);
  if (clipHead.w < 0.1 || clipTail.w < 0.1) return;
  vec2 pxHead = clipHead.xy / clipHead.w * 0.5 * uResolution;
  vec2 pxTail = clipTail.xy / clipTail.w * 0.5 * uResolution;
  vec2 way = pxHead - pxTail;
  float wayLength = length(way);
  vec2 along = wayLength > 1e-3 ? way / wayLength : vec2(0.0, -1.0);
  vec2 across = vec2(-along.y, along.x);
  float pixelAngle = 2.0 * uTanHalf.y / uResolution.y;
  float d = diameter * 1e-3;
  float diameterPx = d / (z * pixelAngle);
  vHalfWidth = max(0.5 * diameterPx, 0.5);
  float halfQuad = vHalfWidth + 0.5;
  vec2 px = mix(pxTail, pxHead, corner.x) + across * corner.y * halfQuad + along * (corner.x * 2.0 - 1.0) * vHalfWidth;
  vAcross = corner.y * halfQuad;
  float clipZ = mix(clipTail.z / clipTail.w, clipHead.z / clipHead.w, corner.x);
  gl_Position = vec4(px / (0.5 * uResolution), clipZ, 1.0);
  // the drop covers each point of its streak for d / |v| of the exposure (Garg & Nayar), over a
  // line one pixel wide the less the narrower it is
  float travel = length(velocity) * uExposure;
  vOpacity = min(d / sqrt(travel * travel + d * d) * min(diameterPx, 1.0) * uPerStreak, 1.0);
  if (vOpacity < 0.002) gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // under a level in 8 bits: not drawn
  vec2 angle = vec2(x, y) / z;
  vec2 offBeam = vec2(angle.x / 0.35, (angle.y + 0.12) / 0.12);
  float beam = exp(-dot(offBeam, offBeam)) / (z * z);
  vRadiance = uRadiance + uHeadlight * beam;
}
