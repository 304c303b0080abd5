// A rain streak (rain.vert): its opacity across the line, soft over the last pixel.
varying float vAcross;
varying float vHalfWidth;
varying float vOpacity;
varying vec3 vRadiance;
void main() {
  float cover = 1.0 - smoothstep(vHalfWidth - 0.5, vHalfWidth + 0.5, abs(vAcross));
  float alpha = vOpacity * cover;
  gl_FragColor = vec4(vRadiance, alpha);
}
