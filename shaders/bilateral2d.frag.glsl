#version 300 es
#define SHADER_NAME bilateral-2d
// The thesis' bilateral filter (Rouabeh 2018, §2.6, §4.3.5; Tomasi and Manduchi 1998): one pass, a 2D nested
// loop, with the range term on the obscurance itself rather than on depth:
//
//   BF[A]_p = 1 / W_p * sum_q G_ss(|p - q|) G_sr(|A_p - A_q|) A_q,   W_p = sum_q G_ss G_sr
//
// G_ss is the separable Gaussian table uWeights (weight of offset (dx, dy) = w[|dx|] w[|dy|]),
// G_sr(d) = exp(-d^2 / (2 sigma_r^2)). Kept for the study; the separable depth-aware bilateral
// is the stronger design (Rouabeh 2018, §2.6, §4.3.5).
// In: uAO, uDepth (for the background mask). Out: filtered obscurance; background = 1.
// Defines: BLUR_RADIUS (R: the window is (2R + 1)^2 taps).
precision highp float;
precision highp int;

#include <gbuffer>

uniform sampler2D uAO;
uniform float uWeights[BLUR_RADIUS + 1];
uniform float uRangeFactor; // 1 / (2 sigma_r^2)

out float oObscurance;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  if (depth_isBackground(gbuffer_depth(p))) {
    oObscurance = 1.0;
    return;
  }
  ivec2 size = textureSize(uAO, 0);
  float centre = texelFetch(uAO, p, 0).r;
  float sum = 0.0;
  float weightSum = 0.0;
  for (int dy = -BLUR_RADIUS; dy <= BLUR_RADIUS; dy++) {
    for (int dx = -BLUR_RADIUS; dx <= BLUR_RADIUS; dx++) {
      ivec2 q = p + ivec2(dx, dy);
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
      float a = texelFetch(uAO, q, 0).r;
      float d = a - centre;
      float w = uWeights[abs(dx)] * uWeights[abs(dy)] * exp(-d * d * uRangeFactor);
      sum += w * a;
      weightSum += w;
    }
  }
  oObscurance = sum / weightSum;
}
