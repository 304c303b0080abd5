// The live drops, pulled by the vertex shader from a float texture: vertex 4i + c is corner c of
// drop i's quad (one indexed draw call for every drop, no per-instance work in the driver).
// 2 texels per drop: (u m, v m, contact radius m, stretch ≥ 1), (vel u m/s, vel v m/s, speed m/s,
// ±(η + 2 k): η the cap's height over its contact radius, 0 < η ≤ 1, k the outline (0 rounded,
// 1 a rear corner, 2 a cusp: DropPool.shape), negative while the drop is pinned). fetchDrop()
// splits the two: aMotion.w = ±η, aShape = k.
uniform highp sampler2D uDropData;

vec4 aDrop;   // (u m, v m, radius m, stretch s ≥ 1)
vec4 aMotion; // (velocity u m/s, velocity v m/s, speed m/s, ±η)
vec2 corner;  // this vertex's quad corner in {−1, 1}²
float aShape; // the outline: 0 rounded, 1 a rear corner, 2 a cusp

void fetchDrop() {
  int drop = gl_VertexID >> 2;
  int c = gl_VertexID & 3;
  int width = textureSize(uDropData, 0).x;
  int texel = 2 * drop;
  ivec2 p = ivec2(texel % width, texel / width);
  aDrop = texelFetch(uDropData, p, 0);
  aMotion = texelFetch(uDropData, p + ivec2(1, 0), 0);
  float packed = abs(aMotion.w);
  aShape = floor(0.5 * packed);
  aMotion.w = sign(aMotion.w) * (packed - 2.0 * aShape);
  corner = vec2(c == 1 || c == 2 ? 1.0 : -1.0, c >= 2 ? 1.0 : -1.0);
}
