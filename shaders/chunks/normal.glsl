// The G-buffer's normal encoding: a unit vector in three bytes of an RGBA8 target, the fourth
// byte free for a material value. Mirrored in src/gl/normal-encoding.ts (readback, tests).
//
// Octahedral map (Cigolle, Donow, Evangelakos, Mara, McGuire, Meyer, "A Survey of Efficient
// Representations for Independent Unit Vectors", JCGT 3(2), 2014, section 3.3): n / |n|_1 on
// the upper half, the lower half folded over the diagonals, a point p in [-1, 1]^2. Each
// coordinate is quantised to 12 bits (step 2 / 4095: under 0.06 degrees of error) and the two
// 12-bit integers are packed into bytes r = x >> 4, g = (x & 15) << 4 | y >> 8, b = y & 255.
// RGBA16F, the obvious choice, writes twice the bytes per pixel and has only 10 bits of
// mantissa. The target is nearest-filtered: packed bytes do not
// interpolate.

vec2 normal_signNotZero(vec2 v) {
  return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
}

vec3 normal_encode(vec3 n) {
  vec2 p = n.xy / (abs(n.x) + abs(n.y) + abs(n.z));
  if (n.z < 0.0) p = (1.0 - abs(p.yx)) * normal_signNotZero(p);
  uvec2 q = uvec2(round(clamp(p * 0.5 + 0.5, 0.0, 1.0) * 4095.0));
  return vec3(uvec3(q.x >> 4u, ((q.x & 15u) << 4u) | (q.y >> 8u), q.y & 255u)) / 255.0;
}

vec3 normal_decode(vec3 bytes) {
  uvec3 b = uvec3(round(bytes * 255.0));
  vec2 p = vec2(uvec2((b.x << 4u) | (b.y >> 4u), ((b.y & 15u) << 8u) | b.z)) * (2.0 / 4095.0) - 1.0;
  vec3 n = vec3(p, 1.0 - abs(p.x) - abs(p.y));
  float t = max(-n.z, 0.0);
  n.xy -= t * normal_signNotZero(n.xy);
  return normalize(n);
}

// The Blinn-Phong exponent in the fourth byte, on a log scale: n in [1, 4096] as log2(n) / 12
// (steps of 3.3%, below what a highlight shows).
float normal_encodeShininess(float shininess) {
  return log2(clamp(shininess, 1.0, 4096.0)) / 12.0;
}

float normal_decodeShininess(float byte) {
  return exp2(byte * 12.0);
}
