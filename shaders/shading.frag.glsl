#version 300 es
#define SHADER_NAME shading
// Deferred Blinn-Phong with obscurance on the ambient term (SPEC section 1, pass 4):
//
//   I = AO * Ka + Id * Kd * max(N.L, 0) + Is * Ks * max(H.N, 0)^n
//
// with Ka = ambient colour * albedo, Kd = albedo (Kd * diffuse map, from the G-buffer), Ks the
// specular intensity, Id = Is = the light colour, L the unit direction towards the light and
// H = normalize(L + V), all in view space. Output is sRGB-encoded for the canvas.
// uView selects a debug view (VIEW_* defines, generated from the schema's DEBUG_VIEWS).
// In: G-buffer (uDepth, uNormal, uAlbedo), uAO (after the blur), uAORaw (before it).
precision highp float;
precision highp int;

#include <gbuffer>
#include <color>

uniform sampler2D uAlbedo;
uniform sampler2D uAO;
uniform sampler2D uAORaw;
uniform int uView;
uniform float uAOEnabled;   // 1: AO multiplies the ambient term; 0: ambient is unoccluded
uniform vec3 uAmbient;
uniform vec3 uLightColor;
uniform vec3 uLightDirection; // view space, unit, towards the light
uniform vec3 uBackground;     // linear RGB
uniform float uFar;           // the camera's far distance, to scale the depth and position views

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
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float z = gbuffer_depth(pixel);
  if (gbuffer_isBackground(z)) {
    oColor = vec4(uView == VIEW_FINAL || uView == VIEW_ALBEDO ? color_linearToSrgb(uBackground) : vec3(0.0), 1.0);
    return;
  }
  vec3 P = gbuffer_viewPosition(pixel, z);
  vec4 normal = texelFetch(uNormal, pixel, 0);
  vec4 albedo = texelFetch(uAlbedo, pixel, 0);
  float aoBlurred = texelFetch(uAO, pixel, 0).r;
  float aoRaw = texelFetch(uAORaw, pixel, 0).r;
  float ao = mix(1.0, aoBlurred, uAOEnabled);

  vec3 color;
  if (uView == VIEW_AO_BLURRED) color = vec3(aoBlurred);
  else if (uView == VIEW_AO_RAW) color = vec3(aoRaw);
  else if (uView == VIEW_AO_ONLY) color = color_linearToSrgb(blinnPhong(P, normal.xyz, vec3(0.8), 0.0, 1.0, ao));
  else if (uView == VIEW_POSITIONS) color = clamp(0.5 + P / uFar, 0.0, 1.0);
  else if (uView == VIEW_NORMALS) color = normal.xyz * 0.5 + 0.5;
  else if (uView == VIEW_ALBEDO) color = color_linearToSrgb(albedo.rgb);
  else if (uView == VIEW_DEPTH) color = vec3(1.0 - clamp(-z / uFar, 0.0, 1.0));
  else color = color_linearToSrgb(blinnPhong(P, normal.xyz, albedo.rgb, albedo.a, normal.w, ao));
  oColor = vec4(color, 1.0);
}
