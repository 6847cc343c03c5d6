#version 300 es
#define SHADER_NAME bench-floor
// The benchmark's floor: the least an AO pass with FETCHES depth reads per pixel can cost. It
// reads the R32F view-z target FETCHES times with texelFetch at scattered offsets within a
// 32-pixel box and writes their mean, with none of the AO arithmetic in between.
// In: uDepth (R32F). Out: R8. Defines: FETCHES.
precision highp float;
precision highp int;

uniform sampler2D uDepth;

out float oValue;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uDepth, 0) - 1;
  float sum = 0.0;
  for (int i = 0; i < FETCHES; i++) {
    ivec2 offset = ivec2((i * 7) % 33 - 16, (i * 13) % 33 - 16);
    sum += texelFetch(uDepth, clamp(pixel + offset, ivec2(0), size), 0).r;
  }
  oValue = fract(sum / float(FETCHES));
}
