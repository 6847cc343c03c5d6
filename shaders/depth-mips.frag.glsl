#version 300 es
#define SHADER_NAME depth-mips
// One level of the depth MIP chain the slice estimators' far steps read (shaders/chunks/slice.glsl).
// Each texel p of level k keeps one point of level k - 1's 2x2 block below it, on the rotated grid
// of Scalable Ambient Obscurance (McGuire, Mara, Luebke, HPG 2012, section 3.2),
//   q = 2 p + ((p.y & 1) ^ 1, (p.x & 1) ^ 1)
// (clamped to level k - 1), so neighbouring texels take alternating corners and level k samples
// the G-buffer evenly. It keeps the point itself, not an average: its view z (as bits) and its
// full-size pixel, x + 65536 y, so a far step finds a real surface at its real place.
//   FROM_DEPTH 1: level 1 from the G-buffer's view z (uDepth, R32F);
//   FROM_DEPTH 0: level k > 1 from the chain's level k - 1 (uChain, RG32UI, its base level set to
//   that level while this one is drawn, so lod 0 is it and the level drawn is never read).
precision highp float;
precision highp int;
precision highp usampler2D;

#if FROM_DEPTH
uniform sampler2D uDepth;
#else
uniform usampler2D uChain;
#endif

out uvec2 oPoint;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 corner = ivec2((p.y & 1) ^ 1, (p.x & 1) ^ 1);
#if FROM_DEPTH
  ivec2 q = min(2 * p + corner, textureSize(uDepth, 0) - 1);
  oPoint = uvec2(floatBitsToUint(texelFetch(uDepth, q, 0).r), uint(q.x) + 65536u * uint(q.y));
#else
  ivec2 q = min(2 * p + corner, textureSize(uChain, 0) - 1);
  oPoint = texelFetch(uChain, q, 0).rg;
#endif
}
