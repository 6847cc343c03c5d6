#version 300 es
#define SHADER_NAME downsample
// Half-size G-buffer for the half-resolution obscurance: each half-size texel p copies one
// full-size texel of its 2x2 block, chosen on a rotated grid,
//   q = 2 p + ((p.y & 1) ^ 1, (p.x & 1) ^ 1)
// as in the depth MIP chain of Scalable Ambient Obscurance (McGuire, Mara, Luebke, HPG 2012,
// section 3.2): a real depth and normal rather than an average, so no surface is invented
// across a silhouette, and neighbouring texels take alternating corners of their blocks.
//
// The passes at half size rebuild a texel's position at the half-size texel's centre, half a
// full-size pixel from q's in x and y. With q's depth there, a plane would come out as a zig-zag
// of alternating corners, and a horizon search counts its teeth as occluders (on a floor seen at
// a grazing angle, tenths of occlusion). So the depth written is where the view ray through the
// half-size centre c meets q's tangent plane: with P_q q's position, n its normal and
// X(z) = A + z B the view position at c for view z (affine: chunks/projection.glsl),
//   z_c = n . (P_q - A) / (n . B),
// exact on a plane. Where the plane lies nearly along the ray (|n . B| small) or the move is
// over 5% of z_q (the ray leaves q's surface within the half pixel), q's own depth is kept.
// In: uDepth (R32F view z), uNormal (G-buffer). Out: location 0 R32F view z, location 1 the normal texel as stored
// (RGBA8, chunks/normal.glsl: packed bytes are copied, never averaged).
precision highp float;
precision highp int;

#include <depth>
#include <projection>
#include <normal>

uniform sampler2D uDepth;
uniform sampler2D uNormal;

layout(location = 0) out float oDepth;
layout(location = 1) out vec4 oNormal;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 fullSize = textureSize(uDepth, 0);
  ivec2 q = min(2 * p + ivec2((p.y & 1) ^ 1, (p.x & 1) ^ 1), fullSize - 1);
  float zq = texelFetch(uDepth, q, 0).r;
  vec4 normalTexel = texelFetch(uNormal, q, 0);
  oNormal = normalTexel;
  oDepth = zq;
  if (depth_isBackground(zq)) return;
  vec3 Pq = projection_viewPosition((vec2(q) + 0.5) / vec2(fullSize), zq);
  vec3 n = normal_decode(normalTexel.rgb);
  // The half-size target is ceil(full / 2) texels: the centre as the passes there compute it.
  vec2 c = (vec2(p) + 0.5) / vec2((fullSize + 1) / 2);
  vec3 A = projection_viewPosition(c, 0.0);
  vec3 B = projection_viewPosition(c, 1.0) - A;
  float nB = dot(n, B);
  float zc = dot(n, Pq - A) / (abs(nB) > 1e-6 ? nB : 1.0);
  if (abs(nB) > 1e-6 && abs(zc - zq) < 0.05 * abs(zq)) oDepth = zc;
}
