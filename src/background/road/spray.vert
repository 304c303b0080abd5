// The spray thrown up behind a car's wheels: camera-facing sheets (one instance each) at growing
// distances behind the car, in sheet metres (x across from the car's centre line, y up from the road).
#include <common>
#include <fog_pars_vertex>
varying vec2 vSheetPosition;
varying vec3 vSheet; // the instance colour: r its weight, g a seed, b how far behind the car (0–1)
void main() {
  vec4 local = vec4(position, 1.0);
  vSheet = vec3(1.0, 0.0, 0.0);
  #ifdef USE_INSTANCING
    vSheetPosition = position.xy * vec2(length(instanceMatrix[0].xyz), length(instanceMatrix[1].xyz));
    local = instanceMatrix * local;
  #else
    vSheetPosition = position.xy;
  #endif
  #ifdef USE_INSTANCING_COLOR
    vSheet = instanceColor;
  #endif
  vec4 mvPosition = modelViewMatrix * local;
  gl_Position = projectionMatrix * mvPosition;
  #include <fog_vertex>
}
