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
// Out: r = obscurance in [0, 1], 1 = unoccluded; g = the pixel's view z, so the filter reads
// both with one fetch per tap. Background = (1, 0).
// Defines: SAMPLE_COUNT (N), NOISE_SIZE.
//
// Speed (measured on SwiftShader, see README "Performance"): the sample loop is unrolled, every
// read is a texture() at a texel centre, and a sample off screen or on background is masked out
// rather than skipped, so the loop body has no branch.
precision highp float;
precision highp int;

#include <gbuffer>
#include <kernel>

uniform float uRadius;         // r, view-space units (= scene units: the view matrix is rigid)
uniform float uBias;           // beta
uniform float uIntensityScale; // 2 sigma / N (2 sigma r / N relative to r: src/uniforms.ts)
uniform float uContrast;       // k
uniform float uEpsilon;        // epsilon (epsilon r^2 relative to r)

out vec2 oObscurance;

void main() {
  vec2 size = vec2(textureSize(uDepth, 0));
  vec2 uv = gl_FragCoord.xy / size;
  float z = gbuffer_depthAt(uv);
  if (gbuffer_isBackground(z)) {
    oObscurance = vec2(1.0, 0.0);
    return;
  }
  vec3 P = kernel_viewPosition(uv, z);
  vec3 n = gbuffer_normalAt(uv);
  mat3 tbn = kernel_tangentBasis(n);
  float bias = z * uBias;

  float sum = 0.0;
  #pragma unroll
  for (int i = 0; i < SAMPLE_COUNT; i++) {
    vec4 s = kernel_point(i);
    vec2 q;
    bool onScreen = kernel_project(P + tbn * (s.xyz * uRadius), size, q);
    float zq = gbuffer_depthAt(q);
    vec3 v = kernel_viewPosition(q, zq) - P;
    float term = s.w * max(0.0, dot(v, n) + bias) / (dot(v, v) + uEpsilon);
    sum += onScreen && !gbuffer_isBackground(zq) ? term : 0.0;
  }
  oObscurance = vec2(pow(max(0.0, 1.0 - uIntensityScale * sum), uContrast), z);
}
