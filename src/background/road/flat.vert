// Flat-shaded Lambert of the roadside objects and cars, lit per vertex: the same picture as
// MeshLambertMaterial({ flatShading: true }) (every vertex carries its face's normal and colour, so
// the lighting is constant over a triangle either way), without the per-pixel lighting and
// derivative normals that SwiftShader pays for on every covered pixel. Lights as three.js sets them
// up: hemisphere mix(ground, sky, ½ n·up + ½) and directional max(n·l, 0) × colour, × diffuse / π.
#include <common>
#include <color_pars_vertex>
#include <fog_pars_vertex>
uniform vec3 uHemisphereSky;
uniform vec3 uHemisphereGround;
uniform vec3 uSunColour;
uniform vec3 uSunDirection; // world space, towards the light
varying vec3 vLit;
void main() {
  #include <color_vertex>
  vec3 objectNormal = normal;
  vec4 local = vec4(position, 1.0);
  #ifdef USE_INSTANCING
    // the instance's rotation × scale: its inverse transpose without inverting (as three.js does)
    mat3 m = mat3(instanceMatrix);
    objectNormal = m * (objectNormal / vec3(dot(m[0], m[0]), dot(m[1], m[1]), dot(m[2], m[2])));
    local = instanceMatrix * local;
  #endif
  vec3 n = normalize(mat3(modelMatrix) * objectNormal); // meshes are only translated
  vec3 irradiance = mix(uHemisphereGround, uHemisphereSky, 0.5 * n.y + 0.5) +
                    max(dot(n, uSunDirection), 0.0) * uSunColour;
  vLit = vColor.rgb * irradiance * RECIPROCAL_PI;
  vec4 mvPosition = modelViewMatrix * local;
  gl_Position = projectionMatrix * mvPosition;
  #include <fog_vertex>
}
