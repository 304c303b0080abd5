// The drops over the glass: the same quads as the drop normal map (dropQuad.glsl), with what the
// lens shading needs of the glass under them. Needs glass.glsl, dropData.glsl and dropQuad.glsl.

out vec3 vView;     // from the eye to the fragment, world, m (not unit)
out vec2 vSurf;     // surface coordinates, m
out vec3 vNormal;   // outward glass normal
out vec3 vTangentU; // tangent across

void main() {
  fetchDrop();
  DropQuad q = dropQuad();
  vec3 world = glassPoint(q.surf);
  vView = world - cameraPosition;
  vSurf = q.surf;
  vNormal = glassNormal(q.surf.x);
  vTangentU = glassTangentU(q.surf.x);
  gl_Position = projectionMatrix * viewMatrix * vec4(world, 1.0);
  // one depth for every lens: with the depth test, a pixel two quads overlap is blended once
  gl_Position.z = 0.0;
}
