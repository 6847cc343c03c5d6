#version 300 es
#define SHADER_NAME box-blur
// The thesis' 4x4 box filter (Rouabeh 2018, §2.6, §4.3.5): the mean over the NOISE_SIZE x NOISE_SIZE block
// around the pixel (offsets -NOISE_SIZE/2 .. NOISE_SIZE/2 - 1), the size of the noise tile, so
// every rotation of the kernel is averaged exactly once:
//
//   B(p) = 1 / |W| * sum_{q in W(p)} A(q)
//
// Taps off screen are dropped and the mean taken over the rest.
// In: uAO, uDepth (for the background mask). Out: filtered obscurance; background = 1.
// Defines: NOISE_SIZE.
precision highp float;
precision highp int;

#include <gbuffer>

uniform sampler2D uAO;

out float oObscurance;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  if (depth_isBackground(gbuffer_depth(p))) {
    oObscurance = 1.0;
    return;
  }
  ivec2 size = textureSize(uAO, 0);
  float sum = 0.0;
  float count = 0.0;
  for (int dy = -NOISE_SIZE / 2; dy < NOISE_SIZE / 2; dy++) {
    for (int dx = -NOISE_SIZE / 2; dx < NOISE_SIZE / 2; dx++) {
      ivec2 q = p + ivec2(dx, dy);
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
      sum += texelFetch(uAO, q, 0).r;
      count += 1.0;
    }
  }
  oObscurance = sum / count;
}
