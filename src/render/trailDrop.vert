// A moving drop's footprint over the last frame, drawn in glass UV space: a capsule from where the
// drop was dt ago to where it is, as wide as the drop's contact line.

#include "glass.glsl"
#include "dropData.glsl"

uniform float uDt;       // s
uniform float uMinSpeed; // m/s; slower drops leave no trail
uniform vec2 uTexel;     // trail texel size, m

out vec2 vSurf;  // surface coordinates of the fragment, m
out vec2 vStart; // capsule axis, m
out vec2 vEnd;
out float vHalfWidth;

void main() {
  fetchDrop();
  float speed = aMotion.z;
  if (speed < uMinSpeed || aMotion.w < 0.0) { // slow or pinned
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // outside the clip volume: nothing is drawn
    return;
  }
  vec2 e = aMotion.xy / speed;
  vec2 p = vec2(-e.y, e.x);
  float halfWidth = aDrop.z * inversesqrt(max(aDrop.w, 1.0));
  float len = speed * uDt;
  float margin = 1.5 * max(uTexel.x, uTexel.y);
  float x = corner.x > 0.0 ? halfWidth + margin : -(len + halfWidth + margin);
  vec2 surf = aDrop.xy + x * e + corner.y * (halfWidth + margin) * p;
  gl_Position = vec4(glassUv(surf) * 2.0 - 1.0, 0.0, 1.0);
  vSurf = surf;
  vStart = aDrop.xy - len * e;
  vEnd = aDrop.xy;
  vHalfWidth = halfWidth;
}
