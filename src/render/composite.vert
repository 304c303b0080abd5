// The glass mesh: a grid over glass UV, bent onto the windshield here (needs glass.glsl).
out vec3 vWorld; // world position, m
out vec2 vSurf;  // surface coordinates (u, v), m
out vec2 vGlassUv;
out vec3 vNormal;   // outward glass normal (the glass bends only across: exact at the vertices)
out vec3 vTangentU; // tangent across

void main() {
  vGlassUv = uv;
  vSurf = vec2((uv.x - 0.5) * uGlassSize.x, uv.y * uGlassSize.y);
  vWorld = glassPoint(vSurf);
  vNormal = glassNormal(vSurf.x);
  vTangentU = glassTangentU(vSurf.x);
  gl_Position = projectionMatrix * viewMatrix * vec4(vWorld, 1.0);
}
