// The drops over the glass: each drop's quad (dropQuad.glsl), with its shape for dropShape.glsl
// and what the lens shading needs of the glass under it.

#include "dropQuad.glsl"

uniform sampler2D uAmbient; // one texel: the picture's mean colour (BackgroundBlur.mean)

out vec2 vLocal;          // fragment in the drop frame, m: x along the motion, y across
out vec3 vAxes;           // (front semi-axis, rear semi-axis, half-width), m
out float vHeight;        // apex height, m
out float vEta;           // cap height over contact radius
out vec2 vAxis;           // unit motion direction in (u, v)
out float vCoverageScale; // < 1 for sub-pixel drops drawn a pixel wide
flat out vec4 vOutline;   // the contact line's harmonics (dropQuad.glsl pinnedOutline)
out float vTip;           // rear reach in rear semi-axes (1 rounded; dropQuad.glsl)
out float vPixels;        // half-width on screen, px
out vec3 vView;           // from the eye to the fragment, world, m (not unit)
out vec2 vSurf;           // surface coordinates, m
out vec3 vNormal;         // outward glass normal
out vec3 vTangentU;       // tangent across
flat out vec3 vAmbient;   // the picture's mean colour (fetched per vertex, not per pixel)
out float vBlur;          // the way the drop went during the exposure, m (0: sharp)

void main() {
  fetchDrop();
  DropQuad q = dropQuad();
  vec3 world = glassPoint(q.surf);
  vLocal = q.local;
  vAxes = q.axes;
  vHeight = q.height;
  vEta = q.eta;
  vAxis = q.axis;
  vCoverageScale = q.coverageScale;
  vTip = q.tip;
  vOutline = q.outline;
  vPixels = q.pixels;
  vView = world - cameraPosition;
  vSurf = q.surf;
  vNormal = glassNormal(q.surf.x);
  vTangentU = glassTangentU(q.surf.x);
  vAmbient = texelFetch(uAmbient, ivec2(0), 0).rgb;
  vBlur = q.blur;
  gl_Position = projectionMatrix * viewMatrix * vec4(world, 1.0);
}
