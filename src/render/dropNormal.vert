// One drop per instance, drawn with the view camera into the screen-space drop normal map.
// Needs glass.glsl and dropData.glsl. Drop shape: a hemisphere of radius R (paper §3.1) stretched along its motion
// into a teardrop of the same volume: semi-axes R·(1 + 0.4(s−1)) ahead and R·(1 + 1.6(s−1))
// behind (total length 2Rs), half-width R/√s and apex height R/√s.

uniform float uPixelAngle; // radians per pixel at the image centre (2 tan(fov/2) / height)

out vec2 vLocal;          // fragment in the drop frame, m: x along the motion, y across
out vec3 vAxes;           // (front semi-axis, rear semi-axis, half-width), m
out float vHeight;        // apex height, m
out vec2 vAxis;           // unit motion direction in (u, v)
out float vCoverageScale; // < 1 for sub-pixel drops drawn a pixel wide

void main() {
  fetchDrop();
  float radius = aDrop.z;
  float s = max(aDrop.w, 1.0);
  vec2 e = aMotion.z > 1e-4 ? aMotion.xy / aMotion.z : vec2(0.0, 1.0);
  vec2 p = vec2(-e.y, e.x);
  vec3 axes = radius * vec3(1.0 + 0.4 * (s - 1.0), 1.0 + 1.6 * (s - 1.0), inversesqrt(s));
  float height = radius * inversesqrt(s);

  vec3 centre = glassPoint(aDrop.xy);
  float pixel = distance(centre, cameraPosition) * uPixelAngle; // metres per pixel at the drop
  // A drop narrower than a pixel is drawn a pixel wide, its coverage scaled down by the area ratio,
  // so small drops fade instead of flickering.
  float grow = max(1.0, 0.6 * pixel / axes.z);
  axes *= grow;
  height *= grow;
  vCoverageScale = 1.0 / (grow * grow);

  float margin = 1.5 * pixel;
  vec2 local = vec2(corner.x > 0.0 ? axes.x + margin : -(axes.y + margin), corner.y * (axes.z + margin));
  vec3 world = glassPoint(aDrop.xy + local.x * e + local.y * p);
  gl_Position = projectionMatrix * viewMatrix * vec4(world, 1.0);

  vLocal = local;
  vAxes = axes;
  vHeight = height;
  vAxis = e;
}
