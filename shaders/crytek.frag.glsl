#version 300 es
#define SHADER_NAME crytek-ssao
// Crytek SSAO in its normal-oriented hemisphere form (Mittring, "Finding Next Gen: CryEngine 2",
// SIGGRAPH 2007 course; the StarCraft II variant, Filion and McNaughton 2008); SPEC.md section 4:
//
//   AO(P) = (1 - (1/N) * sum_i w_i * occluded_i * range_i) ^ p
//
//   occluded_i = 1 when the surface seen at S_i's pixel is in front of S_i by more than the bias:
//                z(Q_i) >= z(S_i) + bias (view-space z grows towards the camera)
//   range_i    = smoothstep(0, 1, r / |z_P - z(Q_i)|): an occluder far outside the radius (a
//                foreground object in front of a distant wall) fades out instead of darkening
// with S_i = P + TBN * (r * s_i) as in the Alchemy pass and w_i the kernel weight.
//
// In:  uDepth, uNormal (G-buffer), uKernel, uNoise. Out: obscurance in [0, 1], 1 = unoccluded.
// Defines: SAMPLE_COUNT (N), NOISE_SIZE.
precision highp float;
precision highp int;

#include <gbuffer>
#include <kernel>

uniform float uRadius;     // r, scene units
uniform float uDepthBias;  // scene units
uniform float uPower;      // p
uniform float uInvCount;   // 1 / N

out float oObscurance;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float z = gbuffer_depth(pixel);
  if (gbuffer_isBackground(z)) {
    oObscurance = 1.0;
    return;
  }
  vec3 P = gbuffer_viewPosition(pixel, z);
  mat3 tbn = kernel_tangentBasis(pixel, gbuffer_normal(pixel));
  ivec2 size = textureSize(uDepth, 0);

  float occlusion = 0.0;
  for (int i = 0; i < SAMPLE_COUNT; i++) {
    vec4 s = kernel_point(i);
    vec3 S = P + tbn * (s.xyz * uRadius);
    ivec2 q;
    if (!kernel_project(S, size, q)) continue;
    float zq = gbuffer_depth(q);
    if (gbuffer_isBackground(zq)) continue;
    float range = smoothstep(0.0, 1.0, uRadius / max(abs(z - zq), 1e-6));
    occlusion += s.w * step(S.z + uDepthBias, zq) * range;
  }
  oObscurance = pow(clamp(1.0 - occlusion * uInvCount, 0.0, 1.0), uPower);
}
