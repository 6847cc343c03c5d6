#version 300 es
#define SHADER_NAME alchemy-ao
// Alchemy screen-space ambient obscurance.
//
// McGuire, Osman, Bukowski, Hennessy, "The Alchemy Screen-Space Ambient Obscurance Algorithm",
// HPG 2011, eq. (9-10); Rouabeh 2018, §4.3.3, §4.4.2.2:
//
//   A(P) = max(0, 1 - (2 sigma / N) * sum_i w_i * g(|v_i|) * max(0, v_i . n + z_P beta) / (v_i . v_i + epsilon)) ^ k
//
// g is the range weight (halo suppression, schema.range): g(d) = clamp(a - b d, 0, 1), 1 up to
// 3/4 R r and 0 from R r on, so an occluder outside the ball of radius R r around P (a column far
// in front of the wall whose kernel it falls in) adds nothing; the paper's estimator integrates
// over that ball and assumes every Q_i lies in it. (a, b) = (1, 0) when R = 0: no limit.
// with v_i = Q_i - P, Q_i the G-buffer position at the texel of the i-th sample. z_P < 0 (the
// camera looks down -z), so z_P * beta subtracts a bias that grows with distance. Samples off
// screen, behind the camera or on background add nothing. Where the samples lie (SAMPLE_SPACE):
//
//   SAMPLE_SPACE_SCREEN (the paper's form): a disk of radius r facing the camera at P. The i-th
//     sample is read at uv_P + R_P (r s_i.xy) * (d uv / d view xy at z_P): the kernel point's
//     xy, turned by the per-pixel noise rotation R_P (its (cos, sin)) and scaled by the
//     projection at P's depth, so a sample is two multiply-adds, not a projection. w_i = 1.
//   SAMPLE_SPACE_HEMISPHERE (the thesis' form): S_i = P + TBN * (r s_i), the kernel point in the
//     normal-oriented hemisphere, projected to the texel it falls in; w_i is the kernel's
//     estimator weight (1 for uniformly drawn directions, 1 / (2 cos theta) for cosine ones).
//
// In:  uDepth, uNormal (G-buffer, chunks/gbuffer.glsl), uKernel, uNoise (chunks/kernel.glsl).
// Out: r = obscurance in [0, 1], 1 = unoccluded; g = the pixel's view z, so the filter reads
// both with one fetch per tap. Background = (1, 0).
// Defines: SAMPLE_COUNT (N), NOISE_SIZE, SAMPLE_SPACE.
//
// Speed (docs/performance.md): the sample loop is unrolled, every
// read is a texture() at a texel centre, and a sample off screen or on background is masked out
// rather than skipped, so the loop body has no branch.
precision highp float;
precision highp int;

#include <gbuffer>
#include <kernel>

uniform float uRadius;         // r, view-space units (= scene units: the view matrix is rigid)
uniform float uBias;           // beta
uniform float uIntensityScale; // 2 sigma / N (2 sigma r / N relative to r: src/techniques/alchemy/uniforms.ts)
uniform float uContrast;       // k
uniform float uEpsilon;        // epsilon (epsilon r^2 relative to r)
uniform vec2 uRangeFade;       // (a, b) of the range weight g(d) = clamp(a - b d, 0, 1)

out vec2 oObscurance;

void main() {
  vec2 size, uv;
  float z;
  if (!gbuffer_pixel(size, uv, z)) {
    oObscurance = vec2(1.0, 0.0);
    return;
  }
  vec3 P = projection_viewPosition(uv, z);
  vec3 n = gbuffer_normalAt(uv);
  float bias = z * uBias;
  float sum = 0.0;
#if SAMPLE_SPACE == SAMPLE_SPACE_SCREEN
  // d uv / d view xy at P's depth is uToTexture[0].xy / w_P (chunks/kernel.glsl); the rotation
  // and that scale fold into one 2x2 matrix, so each sample is uv + M s.xy.
  vec2 rotation = kernel_rotation();
  vec2 scale = uRadius * uToTexture[0].xy / (uToTexture[1].z * z + uToTexture[1].w);
  mat2 M = mat2(rotation.x * scale.x, rotation.y * scale.y, -rotation.y * scale.x, rotation.x * scale.y);
  #pragma unroll
  for (int i = 0; i < SAMPLE_COUNT; i++) {
    vec2 st = uv + M * kernel_point(i).xy;
    vec2 q = projection_texelCentre(st, size);
    float zq = gbuffer_depthAt(q);
    vec3 v = projection_viewPosition(q, zq) - P;
    float vv = dot(v, v);
    float term = clamp(uRangeFade.x - uRangeFade.y * sqrt(vv), 0.0, 1.0) * max(0.0, dot(v, n) + bias) / (vv + uEpsilon);
    sum += projection_onScreen(st) && !depth_isBackground(zq) ? term : 0.0;
  }
#else
  mat3 tbn = kernel_tangentBasis(n);
  #pragma unroll
  for (int i = 0; i < SAMPLE_COUNT; i++) {
    vec4 s = kernel_point(i);
    vec2 q;
    bool onScreen = projection_project(P + tbn * (s.xyz * uRadius), size, q);
    float zq = gbuffer_depthAt(q);
    vec3 v = projection_viewPosition(q, zq) - P;
    float vv = dot(v, v);
    float term = s.w * clamp(uRangeFade.x - uRangeFade.y * sqrt(vv), 0.0, 1.0) * max(0.0, dot(v, n) + bias) / (vv + uEpsilon);
    sum += onScreen && !depth_isBackground(zq) ? term : 0.0;
  }
#endif
  oObscurance = vec2(pow(max(0.0, 1.0 - uIntensityScale * sum), uContrast), z);
}
