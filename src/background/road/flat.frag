// The colour lit per vertex (flat.vert), fogged.
#include <common>
#include <fog_pars_fragment>
varying vec3 vLit;
void main() {
  gl_FragColor = vec4(vLit, 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
  #include <fog_fragment>
}
