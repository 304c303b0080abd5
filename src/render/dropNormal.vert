// One drop per quad, drawn with the view camera into the screen-space drop normal map.

#include "dropQuad.glsl"

out vec2 vLocal;          // fragment in the drop frame, m: x along the motion, y across
out vec3 vAxes;           // (front semi-axis, rear semi-axis, half-width), m
out float vHeight;        // apex height, m
out float vEta;           // cap height over contact radius
out vec2 vAxis;           // unit motion direction in (u, v)
out float vCoverageScale; // < 1 for sub-pixel drops drawn a pixel wide
flat out vec4 vOutline;   // the contact line's harmonics (dropQuad.glsl pinnedOutline)
out float vBlur;          // the way the drop went during the exposure, m (0: sharp)
out float vTip;           // rear reach in rear semi-axes (1 rounded; dropQuad.glsl)
#ifdef DROP_ID
flat out int vDrop;       // the drop's place in the drop buffer (ground truth's instance pass)
#endif

void main() {
  fetchDrop();
  DropQuad q = dropQuad();
  gl_Position = projectionMatrix * viewMatrix * vec4(glassPoint(q.surf), 1.0);
  vLocal = q.local;
  vAxes = q.axes;
  vHeight = q.height;
  vEta = q.eta;
  vAxis = q.axis;
  vCoverageScale = q.coverageScale;
  vTip = q.tip;
  vOutline = q.outline;
  vBlur = q.blur;
#ifdef DROP_ID
  vDrop = gl_VertexID >> 2;
#endif
}
