#version 300 es
#define SHADER_NAME upsample
// Depth-aware upsampling of the half-resolution obscurance (joint bilateral upsampling, Kopf,
// Cohen, Lischinski, Uyttendaele, SIGGRAPH 2007), over the four half-size texels i around p:
//
//   A(p) = sum_i b_i W_i A_i / sum_i b_i W_i
//   b_i  = bilinear weight of texel i at p
//   W_i  = exp(-((z_i - z_p) / (tau * |z_p|))^2)     tau = the bilateral's depth tolerance
//
// so obscurance never bleeds across a silhouette. When all four lie across one (a feature
// thinner than a half-size texel), p takes the texel nearest to it in depth.
// In: uDepth (full-size R32F view z), uAOHalf (half-size RG32F: obscurance, view z).
// Out: obscurance; background = 1.
precision highp float;
precision highp int;

#include <depth>

uniform sampler2D uDepth;
uniform sampler2D uAOHalf;
uniform float uDepthTolerance;  // tau

out float oObscurance;

void main() {
  vec2 uv = gl_FragCoord.xy / vec2(textureSize(uDepth, 0));
  float z = texture(uDepth, uv).r;
  if (depth_isBackground(z)) {
    oObscurance = 1.0;
    return;
  }
  vec2 size = vec2(textureSize(uAOHalf, 0));
  vec2 t = uv * size - 0.5;
  vec2 base = floor(t);
  vec2 f = t - base;
  vec2 uv00 = (base + 0.5) / size;
  vec2 d = 1.0 / size;
  vec2 s00 = texture(uAOHalf, uv00).rg;
  vec2 s10 = texture(uAOHalf, uv00 + vec2(d.x, 0.0)).rg;
  vec2 s01 = texture(uAOHalf, uv00 + vec2(0.0, d.y)).rg;
  vec2 s11 = texture(uAOHalf, uv00 + d).rg;
  vec4 ao = vec4(s00.r, s10.r, s01.r, s11.r);
  vec4 dz = (vec4(s00.g, s10.g, s01.g, s11.g) - z) / (uDepthTolerance * abs(z));
  vec4 w = vec4((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y) * exp(-dz * dz);
  float total = dot(w, vec4(1.0));
  if (total < 1e-4) {
    vec4 distance = abs(dz);
    w = vec4(equal(distance, vec4(min(min(distance.x, distance.y), min(distance.z, distance.w)))));
    total = dot(w, vec4(1.0));
  }
  oObscurance = dot(w, ao) / total;
}
