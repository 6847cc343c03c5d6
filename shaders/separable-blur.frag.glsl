#version 300 es
#define SHADER_NAME separable-blur
// Separable blur of the obscurance, one direction per run (horizontal, then vertical).
//
// EDGE_AWARE 0, the thesis' separable Gaussian (Rouabeh 2018, §2.6, §4.3.5):
//   B(p) = sum_q G(|p - q|; sigma) A(q)
// EDGE_AWARE 1, the depth-aware bilateral of the Alchemy paper (section 4) and SAO:
//   B(p) = sum_q G * Wz * Wn * A(q) / sum_q G * Wz * Wn
//   Wz = exp(-((z_q - z_p) / (tau * |z_p|))^2)   relative depth difference, tau = depth tolerance
//   Wn = max(n_p . n_q, 0)^m                      m = normal power; NORMAL_AWARE 0 when m = 0
// G is a normalised Gaussian table (src/sampling/gaussian.ts) folded into paired taps: taps i and
// i + 1 are one bilinear read between them (Rakos 2010), so radius R costs 1 + 2 ceil(R / 2)
// reads. The obscurance target carries view z in g, so one read gives a tap's AO and its depth
// (the pair's mean depth: a pair that straddles a silhouette gets a depth far from either side
// and drops out). Without LINEAR_TAPS (no OES_texture_float_linear) each paired read is done by
// hand from its two texels, with the same result. Taps past the edge repeat the edge texel.
// In:  uAO (RG32F: r obscurance, g view z), uNormal (G-buffer, NORMAL_AWARE only).
// Out: r blurred obscurance, g view z (for the next direction); background = (1, 0).
// Defines: TAP_COUNT (paired reads a side), EDGE_AWARE, NORMAL_AWARE, LINEAR_TAPS.
precision highp float;
precision highp int;

#include <depth>
#include <normal>

uniform sampler2D uAO;
uniform vec2 uStep;                 // one texel along the direction, in texture coordinates
uniform float uCentreWeight;        // G(0)
uniform vec2 uTaps[TAP_COUNT];      // (offset in texels, G weight of the pair)
#if EDGE_AWARE
uniform float uDepthTolerance;      // tau
#if NORMAL_AWARE
uniform sampler2D uNormal;
uniform float uNormalPower;         // m
#endif
#endif

out vec2 oObscurance;

// (obscurance, z) at `offset` texels from uv along the direction, bilinear between texels.
vec2 readTap(vec2 uv, float offset) {
#if LINEAR_TAPS
  return texture(uAO, uv + offset * uStep).rg;
#else
  float base = floor(offset);
  vec2 a = texture(uAO, uv + base * uStep).rg;
  vec2 b = texture(uAO, uv + (base + 1.0) * uStep).rg;
  return mix(a, b, offset - base);
#endif
}

void main() {
  vec2 uv = gl_FragCoord.xy / vec2(textureSize(uAO, 0));
  vec2 centre = texture(uAO, uv).rg;
  float z = centre.g;
  if (depth_isBackground(z)) {
    oObscurance = vec2(1.0, 0.0);
    return;
  }
#if EDGE_AWARE
  float invTolerance = 1.0 / (uDepthTolerance * abs(z));
#if NORMAL_AWARE
  vec3 n = normal_decode(texture(uNormal, uv).rgb);
#endif
#endif

  float sum = uCentreWeight * centre.r;
  float weightSum = uCentreWeight;
  #pragma unroll
  for (int i = 0; i < TAP_COUNT; i++) {
    vec2 t = uTaps[i];
    vec2 before = readTap(uv, -t.x);
    vec2 after = readTap(uv, t.x);
    vec2 w = vec2(t.y);
#if EDGE_AWARE
    vec2 dz = (vec2(before.g, after.g) - z) * invTolerance;
    w *= exp(-dz * dz);
#if NORMAL_AWARE
    // The nearest texel's normal to each paired read (uNormal is nearest-filtered).
    w *= pow(max(vec2(dot(n, normal_decode(texture(uNormal, uv - t.x * uStep).rgb)), dot(n, normal_decode(texture(uNormal, uv + t.x * uStep).rgb))), 1e-4), vec2(uNormalPower));
#endif
#endif
    sum += w.x * before.r + w.y * after.r;
    weightSum += w.x + w.y;
  }
  oObscurance = vec2(sum / weightSum, z);
}
