#version 300 es
#define SHADER_NAME shading
// Deferred Blinn-Phong with obscurance on the ambient term (Rouabeh 2018, §4.3-4.4, pass 4):
//
//   I = AO * Ka + Id * Kd * max(N.L, 0) + Is * Ks * max(H.N, 0)^n
//
// with Ka = ambient colour * albedo, Kd = albedo (Kd * diffuse map, from the G-buffer), Ks the
// specular intensity, Id = Is = the light colour, L the unit direction towards the light and
// H = normalize(L + V), all in view space. Output is sRGB-encoded for the canvas.
// VIEW selects a debug view at compile time (VIEW_* defines, generated from the schema's
// DEBUG_VIEWS): a CPU renderer such as SwiftShader pays for every branch a uniform could take,
// so the final image's program holds only the final image's code and reads. VIEW_SPLIT is the
// final image with the AO left of the output's centre and none right of it, a dark line between.
// In: G-buffer (uDepth, uNormal, uAlbedo), uAO (after the blur), uAORaw (before it; aoRaw view),
// all the G-buffer's size; the output is smaller by the guard band uGuard on every side
// (src/guard-band.ts), so output pixel p reads texel p + uGuard.
// Unfiltered GTAO can exceed 1 by its quadrature noise (gtao.frag.glsl); the AO is read clamped.
precision highp float;
precision highp int;

#include <gbuffer>
#include <color>

uniform sampler2D uAlbedo;
uniform sampler2D uAO;
#if VIEW == VIEW_AO_RAW
uniform sampler2D uAORaw;
#endif
uniform float uAOEnabled;   // 1: AO multiplies the ambient term; 0: ambient is unoccluded
uniform vec3 uAmbient;
uniform vec3 uLightColor;
uniform vec3 uLightDirection; // view space, unit, towards the light
uniform vec3 uBackground;     // linear RGB
uniform float uFar;           // the camera's far distance, to scale the depth and position views
uniform float uGuard;         // pixels the G-buffer reaches past the output on every side

out vec4 oColor;

vec3 blinnPhong(vec3 P, vec3 n, vec3 albedo, float ks, float shininess, float ao) {
  vec3 V = normalize(-P);
  vec3 H = normalize(uLightDirection + V);
  vec3 ambient = ao * uAmbient * albedo;
  vec3 diffuse = uLightColor * albedo * max(dot(n, uLightDirection), 0.0);
  vec3 specular = uLightColor * ks * pow(max(dot(H, n), 0.0), max(shininess, 1.0));
  return ambient + diffuse + specular;
}

void main() {
  vec2 uv = (gl_FragCoord.xy + uGuard) / vec2(textureSize(uDepth, 0));
  float z = gbuffer_depthAt(uv);
  if (depth_isBackground(z)) {
#if VIEW == VIEW_FINAL || VIEW == VIEW_SPLIT || VIEW == VIEW_ALBEDO
    oColor = vec4(color_linearToSrgb(uBackground), 1.0);
#else
    oColor = vec4(0.0, 0.0, 0.0, 1.0);
#endif
    return;
  }
  vec3 P = projection_viewPosition(uv, z);

  vec3 color;
#if VIEW == VIEW_AO_BLURRED
  color = vec3(texture(uAO, uv).r);
#elif VIEW == VIEW_AO_RAW
  color = vec3(texture(uAORaw, uv).r);
#elif VIEW == VIEW_CLAY
  float ao = mix(1.0, min(texture(uAO, uv).r, 1.0), uAOEnabled);
  color = color_linearToSrgb(blinnPhong(P, gbuffer_normalAt(uv), vec3(0.8), 0.0, 1.0, ao));
#elif VIEW == VIEW_POSITIONS
  color = clamp(0.5 + P / uFar, 0.0, 1.0);
#elif VIEW == VIEW_NORMALS
  color = gbuffer_normalAt(uv) * 0.5 + 0.5;
#elif VIEW == VIEW_ALBEDO
  color = color_linearToSrgb(texture(uAlbedo, uv).rgb);
#elif VIEW == VIEW_DEPTH
  color = vec3(1.0 - clamp(-z / uFar, 0.0, 1.0));
#else
  vec4 normal = texture(uNormal, uv);
  vec4 albedo = texture(uAlbedo, uv);
  float ao = mix(1.0, min(texture(uAO, uv).r, 1.0), uAOEnabled);
#if VIEW == VIEW_SPLIT
  // The output's centre: the G-buffer is larger by the guard band on each side.
  float centre = 0.5 * (float(textureSize(uDepth, 0).x) - 2.0 * uGuard);
  if (gl_FragCoord.x >= centre) ao = 1.0;
#endif
  color = color_linearToSrgb(blinnPhong(P, normal_decode(normal.rgb), albedo.rgb, albedo.a, normal_decodeShininess(normal.a), ao));
#if VIEW == VIEW_SPLIT
  if (abs(gl_FragCoord.x - centre) < 1.0) color = vec3(0.1);
#endif
#endif
  oColor = vec4(color, 1.0);
}
