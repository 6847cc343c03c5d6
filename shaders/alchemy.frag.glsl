#version 300 es
#define SHADER_NAME alchemy-ao
// Alchemy screen-space ambient obscurance, in the thesis' hemisphere form.
//
// McGuire, Osman, Bukowski, Hennessy, "The Alchemy Screen-Space Ambient Obscurance Algorithm",
// HPG 2011, eq. (9-10); SPEC.md sections 2-3:
//
//   A(P) = max(0, 1 - (2 sigma / N) * sum_i w_i * max(0, v_i . n + z_P beta) / (v_i . v_i + epsilon)) ^ k
//
// where, for each kernel point s_i (tangent space, unit hemisphere, z along n):
//   S_i = P + TBN * (r * s_i)                       the sample, view space
//   Q_i = G-buffer position at the pixel S_i projects to   the occluder, view space
//   v_i = Q_i - P
// and w_i is the kernel's estimator weight (1 for uniformly drawn directions, 1 / (2 cos theta)
// for cosine-weighted ones). z_P < 0 (the camera looks down -z), so z_P * beta subtracts a bias
// that grows with distance. Samples off screen, behind the camera or on background add nothing.
//
// In:  uDepth, uNormal (G-buffer, chunks/gbuffer.glsl), uKernel, uNoise (chunks/kernel.glsl).
// Out: obscurance in [0, 1], 1 = unoccluded; background = 1.
// Defines: SAMPLE_COUNT (N), NOISE_SIZE.
precision highp float;
precision highp int;

#include <gbuffer>
#include <kernel>

uniform float uRadius;         // r, view-space units (= scene units: the view matrix is rigid)
uniform float uBias;           // beta
uniform float uIntensityScale; // 2 sigma / N
uniform float uContrast;       // k
uniform float uEpsilon;        // epsilon

out float oObscurance;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float z = gbuffer_depth(pixel);
  if (gbuffer_isBackground(z)) {
    oObscurance = 1.0;
    return;
  }
  vec3 P = gbuffer_viewPosition(pixel, z);
  vec3 n = gbuffer_normal(pixel);
  mat3 tbn = kernel_tangentBasis(pixel, n);
  ivec2 size = textureSize(uDepth, 0);
  float bias = z * uBias;

  float sum = 0.0;
  for (int i = 0; i < SAMPLE_COUNT; i++) {
    vec4 s = kernel_point(i);
    ivec2 q;
    if (!kernel_project(P + tbn * (s.xyz * uRadius), size, q)) continue;
    float zq = gbuffer_depth(q);
    if (gbuffer_isBackground(zq)) continue;
    vec3 v = gbuffer_viewPosition(q, zq) - P;
    sum += s.w * max(0.0, dot(v, n) + bias) / (dot(v, v) + uEpsilon);
  }
  oObscurance = pow(max(0.0, 1.0 - uIntensityScale * sum), uContrast);
}
