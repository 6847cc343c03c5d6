// Inverting the projection, shared by the G-buffer reader and the AO-only prepare pass.
//
// For clip = uProjection * vec4(P, 1), with P.z known, P.xy follows from the pixel's NDC.
// Valid for any projection whose w row is (0, 0, m23, m33): perspective and orthographic.

uniform mat4 uProjection;

// NDC of the centre of `pixel` in a target of `size` pixels.
vec2 projection_ndc(ivec2 pixel, ivec2 size) {
  return (vec2(pixel) + 0.5) / vec2(size) * 2.0 - 1.0;
}

vec3 projection_viewPosition(vec2 ndc, float z) {
  float w = uProjection[2][3] * z + uProjection[3][3];
  vec2 xy = (ndc * w - vec2(uProjection[2][0], uProjection[2][1]) * z - vec2(uProjection[3][0], uProjection[3][1]))
          / vec2(uProjection[0][0], uProjection[1][1]);
  return vec3(xy, z);
}
