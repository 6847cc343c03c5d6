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
// and w_i is the kernel's estimator weight (1 for uniformly drawn directions).
// TBN comes from Gram-Schmidt on the normal and the 4x4 noise tile's tangent-plane vector, which
// rotates the kernel per pixel. z_P < 0 (camera looks down -z), so z_P * beta subtracts a bias
// that grows with distance. Samples off screen, behind the camera or on background add nothing.
//
// In:  uDepth, uNormal (G-buffer, see chunks/gbuffer.glsl), uKernel (SAMPLE_COUNT x 1 RGBA32F:
//      xyz point, w weight), uNoise (4x4 RG32F: unit vector in the tangent plane).
// Out: obscurance in [0, 1], 1 = unoccluded; background = 1.
// Defines: SAMPLE_COUNT (N), NOISE_SIZE.
precision highp float;
precision highp int;

#include <gbuffer>

uniform sampler2D uKernel;
uniform sampler2D uNoise;
uniform float uRadius;         // r, view-space units (= scene units: the view matrix is rigid)
uniform float uBias;           // beta
uniform float uIntensityScale; // 2 sigma / N
uniform float uContrast;       // k
uniform float uEpsilon;        // epsilon

out float oObscurance;

mat3 tangentBasis(vec3 n, vec2 noise) {
  vec3 t = vec3(noise, 0.0) - n * dot(vec3(noise, 0.0), n);
  // The noise vector can be parallel to a normal that lies in the view plane: pick another axis.
  if (dot(t, t) < 1e-6) t = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) - n * n.x : vec3(0.0, 1.0, 0.0) - n * n.y;
  t = normalize(t);
  return mat3(t, cross(n, t), n);
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float z = gbuffer_depth(pixel);
  if (gbuffer_isBackground(z)) {
    oObscurance = 1.0;
    return;
  }
  vec3 P = gbuffer_viewPosition(pixel, z);
  vec3 n = gbuffer_normal(pixel);
  mat3 tbn = tangentBasis(n, texelFetch(uNoise, pixel % NOISE_SIZE, 0).xy);
  ivec2 size = textureSize(uDepth, 0);
  float bias = z * uBias;

  float sum = 0.0;
  for (int i = 0; i < SAMPLE_COUNT; i++) {
    vec4 kernel = texelFetch(uKernel, ivec2(i, 0), 0);
    vec3 S = P + tbn * (kernel.xyz * uRadius);
    vec4 clip = uProjection * vec4(S, 1.0);
    if (clip.w <= 0.0) continue;
    ivec2 q = ivec2(floor((clip.xy / clip.w * 0.5 + 0.5) * vec2(size)));
    if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
    float zq = gbuffer_depth(q);
    if (gbuffer_isBackground(zq)) continue;
    vec3 v = gbuffer_viewPosition(q, zq) - P;
    sum += kernel.w * max(0.0, dot(v, n) + bias) / (dot(v, v) + uEpsilon);
  }
  oObscurance = pow(max(0.0, 1.0 - uIntensityScale * sum), uContrast);
}
