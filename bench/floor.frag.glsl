#version 300 es
#define SHADER_NAME bench-floor
// The benchmark's floor: the least an AO pass with FETCHES depth reads per pixel can cost. It
// reads the R32F view-z target FETCHES times at scattered offsets within a 32-pixel box and
// writes their mean, with none of the AO arithmetic in between.
// UNROLLED 0: a texelFetch loop, the floor as the speed issue measured it (81 ms for 16 reads
// at 1280x720 on SwiftShader). UNROLLED 1: the same reads written out, with texture() at texel
// centres, the form the AO passes use: the least the reads themselves cost.
// In: uDepth (R32F). Out: R8. Defines: FETCHES, UNROLLED.
precision highp float;
precision highp int;

uniform sampler2D uDepth;

out float oValue;

void main() {
  float sum = 0.0;
#if UNROLLED
  vec2 size = vec2(textureSize(uDepth, 0));
  vec2 uv = gl_FragCoord.xy / size;
  #pragma unroll
  for (int i = 0; i < FETCHES; i++) {
    vec2 offset = vec2(float((i * 7) % 33 - 16), float((i * 13) % 33 - 16));
    sum += texture(uDepth, uv + offset / size).r;
  }
#else
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uDepth, 0) - 1;
  for (int i = 0; i < FETCHES; i++) {
    ivec2 offset = ivec2((i * 7) % 33 - 16, (i * 13) % 33 - 16);
    sum += texelFetch(uDepth, clamp(pixel + offset, ivec2(0), size), 0).r;
  }
#endif
  oValue = fract(sum / float(FETCHES));
}
