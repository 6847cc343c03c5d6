#version 300 es
#define SHADER_NAME gbuffer
// G-buffer pass, fragment stage (Rouabeh 2018, §4.3-4.4, pass 1): one MRT write per pixel.
//   location 0, R32F:         view-space z (negative in front of the camera; cleared to 0 = background)
//   location 1, RGBA8:        rgb unit view-space normal, facing the camera (chunks/normal.glsl);
//                             a Blinn-Phong exponent n (log scale, the same chunk)
//   location 2, SRGB8_ALPHA8: rgb albedo = Kd * diffuse map (linear; the target encodes sRGB), a = Ks
//   location 3, RGBA16F (MOTION 1 and 2 only): rg = this frame's texture coordinate minus last frame's
//                             for the surface point drawn here (the camera's motion and the
//                             object's), b = its view z last frame; what the temporal pass reads
//                             history with. This frame's coordinate is the pixel centre itself;
//                             last frame's clip position is interpolated and divided here, not at
//                             the vertices (the divide is not linear across a triangle), and its
//                             view z follows from its clip z (z_clip = m22 z + m32, any projection).
//                             MOTION 1: an object that moved, whose last clip position comes from
//                             the vertex stage; MOTION 2: one that stayed, whose last clip position
//                             is this view position through last frame's camera (one matrix here
//                             instead of a matrix and a varying per vertex). a = 1 for an object
//                             outside the ray tracer's BVH (uOnScreen): the occluders the screen
//                             estimates for it (shaders/raytraced/occluders.glsl).
// Faces seen from behind get their normal flipped, so open meshes (walls, a teapot) shade both sides.
// Defines: MOTION.
precision highp float;
precision highp int;

#include <normal>

in vec3 vViewPosition;
in vec3 vViewNormal;
in vec2 vUV;
#if MOTION == 1
in vec4 vPreviousClip;
#elif MOTION == 2
uniform mat4 uViewToPreviousClip;    // this frame's view space -> last frame's clip space
#endif
#if MOTION
uniform vec2 uInverseSize;           // 1 / the target's size
uniform vec2 uPreviousDepthRow;      // (m22, m32) of last frame's projection
uniform float uOnScreen;             // 1: an object the ray tracer's BVH does not hold
layout(location = 3) out vec4 oMotion;
#endif

uniform vec3 uDiffuse;
uniform sampler2D uDiffuseMap;
uniform float uSpecular;
uniform float uShininess;

layout(location = 0) out float oDepth;
layout(location = 1) out vec4 oNormal;
layout(location = 2) out vec4 oAlbedo;

void main() {
  vec3 n = normalize(vViewNormal);
  if (!gl_FrontFacing) n = -n;
  oDepth = vViewPosition.z;
  oNormal = vec4(normal_encode(n), normal_encodeShininess(uShininess));
  oAlbedo = vec4(uDiffuse * texture(uDiffuseMap, vUV).rgb, uSpecular);
#if MOTION
#if MOTION == 1
  vec4 previousClip = vPreviousClip;
#else
  vec4 previousClip = uViewToPreviousClip * vec4(vViewPosition, 1.0);
#endif
  vec2 previousUV = previousClip.xy / previousClip.w * 0.5 + 0.5;
  oMotion = vec4(gl_FragCoord.xy * uInverseSize - previousUV, (previousClip.z - uPreviousDepthRow.y) / uPreviousDepthRow.x, uOnScreen);
#endif
}
