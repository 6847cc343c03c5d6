#version 300 es
#define SHADER_NAME prepare-depth
// AO-only mode, first pass: turns an app's hardware depth buffer (and optionally its normals)
// into the G-buffer the obscurance stage reads.
//
// Depth: for clip = uProjection * vec4(P, 1), the stored depth d gives ndc_z = 2 d - 1, and
//   ndc_z = (m22 z + m32) / (m23 z + m33)  =>  z = (m32 - ndc_z m33) / (ndc_z m23 - m22)
// (m_cr = uProjection[c][r]), exact for perspective and orthographic projections. d = 1 (the
// far plane, where nothing was drawn) is background, written as z = 0.
// Depth, DEPTH_IS_VIEW_Z 1: uSourceDepth's r already holds view z (negative in front of the
// camera, 0 where nothing was drawn), as a pre-pass writes it when the depth buffer's own
// mapping is not the projection's (a logarithmic or reversed depth buffer).
// Normals, HAS_NORMALS 1: read from uSourceNormal, view space, decoded as n = 2 rgb - 1 when
// NORMALS_UNIT_ENCODED is 1 (an RGBA8 normal buffer) or taken as stored otherwise.
// Normals, HAS_NORMALS 0: reconstructed from the depth: n = normalize(dPdx x dPdy), each
// derivative taken towards the neighbour whose depth is closer, so silhouettes do not smear
// the normal across the depth edge; turned to face the camera.
// In: uSourceDepth (DEPTH_COMPONENT*, or R32F view z), uSourceNormal. Out: location 0 R32F view z, location 1
// RGBA8 view-space normal, packed as the G-buffer's (chunks/normal.glsl).
// Defines: DEPTH_IS_VIEW_Z, HAS_NORMALS, NORMALS_UNIT_ENCODED.
precision highp float;
precision highp int;

#include <depth>
#include <projection>
#include <normal>

uniform mat4 uProjection;            // the app's projection, for its depth mapping

uniform highp sampler2D uSourceDepth;
#if HAS_NORMALS
uniform sampler2D uSourceNormal;
#endif

layout(location = 0) out float oDepth;
layout(location = 1) out vec4 oNormal;

float viewZ(ivec2 pixel) {
  float d = texelFetch(uSourceDepth, clamp(pixel, ivec2(0), textureSize(uSourceDepth, 0) - 1), 0).r;
#if DEPTH_IS_VIEW_Z
  return d;
#else
  if (d >= 1.0) return 0.0;
  float ndc = d * 2.0 - 1.0;
  return (uProjection[3][2] - ndc * uProjection[3][3]) / (ndc * uProjection[2][3] - uProjection[2][2]);
#endif
}

vec3 viewPosition(ivec2 pixel, float z) {
  return projection_viewPosition((vec2(pixel) + 0.5) / vec2(textureSize(uSourceDepth, 0)), z);
}

// The derivative of P along `axis`, towards the side whose depth is closer to the centre's.
vec3 derivative(ivec2 pixel, vec3 P, ivec2 axis) {
  float zPlus = viewZ(pixel + axis);
  float zMinus = viewZ(pixel - axis);
  bool usePlus = !depth_isBackground(zPlus) && (depth_isBackground(zMinus) || abs(zPlus - P.z) <= abs(zMinus - P.z));
  if (usePlus) return viewPosition(pixel + axis, zPlus) - P;
  if (!depth_isBackground(zMinus)) return P - viewPosition(pixel - axis, zMinus);
  return vec3(0.0);
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float z = viewZ(pixel);
  oDepth = z;
  if (depth_isBackground(z)) {
    oNormal = vec4(0.0);
    return;
  }
  vec3 P = viewPosition(pixel, z);
#if HAS_NORMALS
  vec3 stored = texelFetch(uSourceNormal, pixel, 0).xyz;
  vec3 n = normalize(NORMALS_UNIT_ENCODED == 1 ? stored * 2.0 - 1.0 : stored);
#else
  vec3 n = cross(derivative(pixel, P, ivec2(1, 0)), derivative(pixel, P, ivec2(0, 1)));
  n = dot(n, n) > 0.0 ? normalize(n) : vec3(0.0, 0.0, 1.0);
#endif
  // Face the camera: the direction from P to the eye is -P (perspective) or +z (orthographic).
  vec3 toEye = uProjection[2][3] != 0.0 ? -P : vec3(0.0, 0.0, 1.0);
  if (dot(n, toEye) < 0.0) n = -n;
  oNormal = vec4(normal_encode(n), 0.0);
}
