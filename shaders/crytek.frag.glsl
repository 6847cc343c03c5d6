#version 300 es
#define SHADER_NAME crytek-ssao
// Crytek SSAO in its normal-oriented hemisphere form (Mittring, "Finding Next Gen: CryEngine 2",
// SIGGRAPH 2007 course; the StarCraft II variant, Filion and McNaughton 2008); Mittring 2007; Rouabeh 2018, §4.3.4:
//
//   AO(P) = (1 - (1/N) * sum_i w_i * occluded_i * range_i * g(|z_P - z(Q_i)|)) ^ p
//
//   occluded_i = 1 when the surface seen at S_i's pixel is in front of S_i by more than the bias:
//                z(Q_i) >= z(S_i) + bias (view-space z grows towards the camera)
//   range_i    = smoothstep(0, 1, r / |z_P - z(Q_i)|): an occluder far outside the radius (a
//                foreground object in front of a distant wall) fades out instead of darkening
//   g          = the range weight of alchemy.frag.glsl (schema.range) on the same depth difference:
//                range_i is 1 inside r, so with R >= 1 g alone decides there; both fade beyond it
// with S_i = P + TBN * (r * s_i) as in the Alchemy pass and w_i the kernel weight.
//
// In:  uDepth, uNormal (G-buffer), uKernel, uNoise. Out: r = obscurance in [0, 1], 1 = unoccluded,
// g = view z (as alchemy.frag.glsl, whose speed notes apply here too). Background = (1, 0).
// Defines: SAMPLE_COUNT (N), NOISE_SIZE.
precision highp float;
precision highp int;

#include <gbuffer>
#include <kernel>

uniform float uRadius;     // r, scene units
uniform float uDepthBias;  // scene units (the bias times r relative to r: src/techniques/crytek/uniforms.ts)
uniform float uPower;      // p
uniform float uInvCount;   // 1 / N
uniform vec2 uRangeFade;   // (a, b) of g(d) = clamp(a - b d, 0, 1)

out vec2 oObscurance;

void main() {
  vec2 size, uv;
  float z;
  if (!gbuffer_pixel(size, uv, z)) {
    oObscurance = vec2(1.0, 0.0);
    return;
  }
  vec3 P = projection_viewPosition(uv, z);
  mat3 tbn = kernel_tangentBasis(gbuffer_normalAt(uv));

  float occlusion = 0.0;
  #pragma unroll
  for (int i = 0; i < SAMPLE_COUNT; i++) {
    vec4 s = kernel_point(i);
    vec3 S = P + tbn * (s.xyz * uRadius);
    vec2 q;
    bool onScreen = projection_project(S, size, q);
    float zq = gbuffer_depthAt(q);
    float dz = abs(z - zq);
    float range = smoothstep(0.0, 1.0, uRadius / max(dz, 1e-6)) * clamp(uRangeFade.x - uRangeFade.y * dz, 0.0, 1.0);
    float term = s.w * step(S.z + uDepthBias, zq) * range;
    occlusion += onScreen && !depth_isBackground(zq) ? term : 0.0;
  }
  oObscurance = vec2(pow(clamp(1.0 - occlusion * uInvCount, 0.0, 1.0), uPower), z);
}
