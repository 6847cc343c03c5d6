// G-buffer access, shared by every full-screen pass.
//
// Conventions: right-handed view space, the camera looks down -z, so a visible point has
// view-space z < 0. uDepth (R32F) holds that z; 0 marks background (no geometry is at z = 0,
// which is behind the near plane). uNormal (RGBA16F) holds the unit view-space normal in xyz.
// View-space positions are not stored: gbuffer_viewPosition reconstructs them exactly from z and
// the projection, for perspective and orthographic projections alike.

uniform sampler2D uDepth;
uniform sampler2D uNormal;
uniform mat4 uProjection;

float gbuffer_depth(ivec2 pixel) {
  return texelFetch(uDepth, pixel, 0).r;
}

bool gbuffer_isBackground(float z) {
  return z >= 0.0;
}

vec3 gbuffer_normal(ivec2 pixel) {
  return texelFetch(uNormal, pixel, 0).xyz;
}

// Inverts clip = uProjection * vec4(P, 1) for P.xy, given P.z = z, at the centre of `pixel`.
// Valid for any projection whose w row is (0, 0, m23, m33): perspective and orthographic.
vec3 gbuffer_viewPosition(ivec2 pixel, float z) {
  vec2 ndc = (vec2(pixel) + 0.5) / vec2(textureSize(uDepth, 0)) * 2.0 - 1.0;
  float w = uProjection[2][3] * z + uProjection[3][3];
  vec2 xy = (ndc * w - vec2(uProjection[2][0], uProjection[2][1]) * z - vec2(uProjection[3][0], uProjection[3][1]))
          / vec2(uProjection[0][0], uProjection[1][1]);
  return vec3(xy, z);
}
