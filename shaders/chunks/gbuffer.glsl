// G-buffer access, shared by every full-screen pass that reads the G-buffer.
//
// uDepth (R32F) holds view z (chunks/depth.glsl: negative in front of the camera, 0 =
// background). uNormal (RGBA8) holds the unit view-space normal, packed (chunks/normal.glsl),
// and the Blinn-Phong exponent. View-space positions are not stored: projection_viewPosition
// (chunks/projection.glsl) reconstructs them exactly from z and the projection.
//
// The reads take a texel centre's texture coordinate. The targets are nearest-filtered and
// clamped, so texture() returns exactly that texel; on SwiftShader it is cheaper than a
// texelFetch, which checks bounds on every read, and the hot loops read this way.

#include <depth>
#include <projection>
#include <normal>

uniform sampler2D uDepth;
uniform sampler2D uNormal;

// View z at `pixel`, by texelFetch (the filters that walk whole texel neighbourhoods).
float gbuffer_depth(ivec2 pixel) {
  return texelFetch(uDepth, pixel, 0).r;
}

float gbuffer_depthAt(vec2 uv) {
  return texture(uDepth, uv).r;
}

vec3 gbuffer_normalAt(vec2 uv) {
  return normal_decode(texture(uNormal, uv).rgb);
}

// The pixel a full-screen pass over the G-buffer shades: the target's size, the pixel's texture
// coordinate and its view z. False on background (the AO passes write obscurance 1 there).
bool gbuffer_pixel(out vec2 size, out vec2 uv, out float z) {
  size = vec2(textureSize(uDepth, 0));
  uv = gl_FragCoord.xy / size;
  z = gbuffer_depthAt(uv);
  return !depth_isBackground(z);
}

