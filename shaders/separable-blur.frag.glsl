#version 300 es
#define SHADER_NAME separable-blur
// Separable blur of the obscurance, one direction per run (horizontal, then vertical).
//
// EDGE_AWARE 0, the thesis' separable Gaussian (SPEC section 5):
//   B(p) = sum_q G(|p - q|; sigma) A(q)
// EDGE_AWARE 1, the depth- and normal-aware bilateral of the Alchemy paper (section 4) and SAO:
//   B(p) = sum_q G * Wz * Wn * A(q) / sum_q G * Wz * Wn
//   Wz = exp(-((z_q - z_p) / (tau * |z_p|))^2)   relative depth difference, tau = depth tolerance
//   Wn = max(n_p . n_q, 0)^m                      m = normal power
// G is a normalised Gaussian table (src/sampling/gaussian.ts) uploaded as uWeights[0..R]. Taps
// off screen are dropped and the rest renormalised; the edge-aware form also drops background.
// In:  uAO (R8 obscurance), uDepth, uNormal (G-buffer). Out: blurred obscurance; background = 1.
// Defines: BLUR_RADIUS (R, taps either side), EDGE_AWARE (0 or 1).
precision highp float;
precision highp int;

#include <gbuffer>

uniform sampler2D uAO;
uniform ivec2 uDirection;            // (1, 0) or (0, 1)
uniform float uWeights[BLUR_RADIUS + 1];
#if EDGE_AWARE
uniform float uDepthTolerance;       // tau
uniform float uNormalPower;          // m
#endif

out float oObscurance;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float z = gbuffer_depth(p);
  if (gbuffer_isBackground(z)) {
    oObscurance = 1.0;
    return;
  }
  ivec2 size = textureSize(uAO, 0);
#if EDGE_AWARE
  vec3 n = gbuffer_normal(p);
  float invTolerance = 1.0 / (uDepthTolerance * abs(z));
#endif

  float sum = uWeights[0] * texelFetch(uAO, p, 0).r;
  float weightSum = uWeights[0];
  for (int i = 1; i <= BLUR_RADIUS; i++) {
    for (int side = -1; side <= 1; side += 2) {
      ivec2 q = p + uDirection * (i * side);
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
      float w = uWeights[i];
#if EDGE_AWARE
      float zq = gbuffer_depth(q);
      if (gbuffer_isBackground(zq)) continue;
      float dz = (zq - z) * invTolerance;
      w *= exp(-dz * dz) * pow(max(dot(n, gbuffer_normal(q)), 1e-4), uNormalPower);
#endif
      sum += w * texelFetch(uAO, q, 0).r;
      weightSum += w;
    }
  }
  oObscurance = sum / weightSum;
}
