// A layer of the falling rain: a full-screen triangle at the depth of the layer's plane, so that
// whatever stands nearer (a car, the road at the bottom of the view) hides the rain behind it.
uniform float uDepthNdc;
void main() {
  gl_Position = vec4(position.xy, uDepthNdc, 1.0);
}
