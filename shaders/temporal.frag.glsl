#version 300 es
#define SHADER_NAME temporal
// Temporal accumulation of the obscurance: reverse reprojection (Nehab, Sander, Lawrence,
// Tatarchuk, Isidoro, "Accelerating Real-Time Shading with Reverse Reprojection Caching", Graphics
// Hardware 2007) with an exponential history (their eq. 4, the running mean
// h_t = alpha s_t + (1 - alpha) h_(t-1)) and a neighbourhood clamp of the history (Karis,
// "High-Quality Temporal Supersampling", SIGGRAPH 2014).
//
// Each frame the AO passes turn their pattern (src/uniforms.ts temporalJitter), so successive
// frames are independent estimates of the same surface point's obscurance; their mean converges
// to the estimator's expectation, which one frame's tile and blur only approximate.
//
// For this pixel's surface point, where it was on screen one frame ago: from the G-buffer's motion
// vector (HAS_MOTION 1: the camera's motion and the object's), or else through this frame's depth
// and last frame's camera (a static scene). The history is read there with four bilinear taps,
// each kept only if it saw the same surface:
//   its view z within tolerance of the point's view z last frame (1% of it, plus twice the depth
//   step one pixel makes on the surface's own plane, f tan(angle of n to the view ray) with f a
//   pixel's footprint at P's depth, so a grazing floor passes while a silhouette's jump does not), and
//   its world-space normal within about 25 degrees of the point's (cos > 0.9).
// The kept taps' weights are renormalised. The history's frame count (the kept taps' own, also
// renormalised) is weighed by the weight of the taps that saw this surface at all, whichever face:
// a partly disoccluded pixel restarts partly, while a pixel beside a crease, whose taps on the
// other face are the same surface seen at another angle, keeps its count. Weighing it by the
// kept weight k instead holds such a pixel at n = k (n + 1), 1 / (1 - k) - 1 frames however long
// the camera moves: beside every crease the obscurance never settled. The history is then clamped to the range
// of this frame's raw obscurance over the pixel and its four neighbours, widened by half (the
// unfiltered, noisy estimate: the range a value of this frame could take; five draws see less of
// it than nine, and nine cost half as much again for no steadier a frame), which removes what no surface here can
// hold (a moving object's trail), and blended with this frame's filtered obscurance:
//
//   alpha = max(uBlend, 1 / (n + 1)),  ao = mix(clamp(history, lo, hi), current, alpha),
//
// a running mean over the first 1 / uBlend frames, exponential after.
//
// In:  uAO (filtered obscurance, r), uAORaw (raw obscurance r, view z g; any size), uDepth, uNormal
//      (G-buffer), uHistory (last frame's output), uMotion (HAS_MOTION).
// Out: r = obscurance, g = frames accumulated (0 = none: background), b = view z, a = world-space
//      normal packed (8-bit octahedral, 256 y + x): what the next frame's rejection reads.
// Defines: HAS_MOTION.
precision highp float;
precision highp int;

#include <gbuffer>

uniform sampler2D uAO;
uniform sampler2D uAORaw;
uniform highp sampler2D uHistory;
#if HAS_MOTION
uniform highp sampler2D uMotion;
#else
uniform mat4 uReproject;     // this frame's view space -> last frame's clip space
uniform vec4 uPreviousViewZ; // this frame's view space -> last frame's view z (a row)
#endif
uniform mat3 uViewToWorld;
uniform float uBlend;        // alpha, the weight of the newest frame once the history has filled
uniform float uHasHistory;   // 0 on the first frame after a reset: nothing to read
uniform float uConverge;     // 1: a still view of the ray tracer (see the end)
uniform float uFrameCap;     // the most frames the history counts

out vec4 oHistory;

float temporal_packNormal(vec3 n) {
  vec2 p = n.xy / (abs(n.x) + abs(n.y) + abs(n.z));
  if (n.z < 0.0) p = (1.0 - abs(p.yx)) * normal_signNotZero(p);
  vec2 q = round(clamp(p * 0.5 + 0.5, 0.0, 1.0) * 255.0);
  return q.x + 256.0 * q.y;
}

vec3 temporal_unpackNormal(float packed) {
  float y = floor(packed / 256.0);
  vec2 p = vec2(packed - 256.0 * y, y) * (2.0 / 255.0) - 1.0;
  vec3 n = vec3(p, 1.0 - abs(p.x) - abs(p.y));
  n.xy -= max(-n.z, 0.0) * normal_signNotZero(n.xy);
  return normalize(n);
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float z = texelFetch(uDepth, pixel, 0).r;
  if (depth_isBackground(z)) {
    oHistory = vec4(1.0, 0.0, 0.0, 0.0);
    return;
  }
  ivec2 sizeI = textureSize(uDepth, 0);
  vec2 size = vec2(sizeI);
  vec2 uv = (vec2(pixel) + 0.5) / size;
  float current = texelFetch(uAO, pixel, 0).r;
  vec3 viewNormal = gbuffer_normalAt(uv);
  vec3 n = normalize(uViewToWorld * viewNormal);
  float packedNormal = temporal_packNormal(n);

  // The clamp's range: this frame's raw estimates at the pixel and its four neighbours (at the
  // AO's own resolution), and the filtered value itself.
  ivec2 rawSize = textureSize(uAORaw, 0);
  ivec2 rawPixel = ivec2(uv * vec2(rawSize));
  float lo = current;
  float hi = current;
  for (int k = 0; k < 5; k++) {
    ivec2 offset = k == 0 ? ivec2(0) : k == 1 ? ivec2(1, 0) : k == 2 ? ivec2(-1, 0) : k == 3 ? ivec2(0, 1) : ivec2(0, -1);
    vec2 raw = texelFetch(uAORaw, clamp(rawPixel + offset, ivec2(0), rawSize - 1), 0).rg;
    if (depth_isBackground(raw.g)) continue;
    lo = min(lo, raw.r);
    hi = max(hi, raw.r);
  }
  // Five draws span less of the noise's range than the 4 x 4 tile's sixteen: widened by half.
  float spread = 0.25 * (hi - lo);
  lo -= spread;
  hi += spread;

  vec4 P = vec4(projection_viewPosition(uv, z), 1.0);
#if HAS_MOTION
  vec4 motion = texelFetch(uMotion, pixel, 0);
  vec2 previousUV = uv - motion.xy;
  float previousZ = motion.z;
#else
  vec4 clip = uReproject * P;
  vec2 previousUV = clip.xy / clip.w * 0.5 + 0.5;
  float previousZ = dot(uPreviousViewZ, P);
#endif
  ivec2 last = sizeI - 1;
  // A pixel's footprint at P (w / (m00 / 2) / width: perspective and orthographic alike), and the
  // depth it spans on the surface's plane, from the angle between the normal and the view ray.
  float w = uToTexture[1].z * z + uToTexture[1].w;
  float footprint = w / (uToTexture[0].x * size.x);
  vec3 ray = projection_awayFromEye(P.xyz);
  float c = max(abs(dot(viewNormal, ray)), 0.05);
  float tolerance = 0.01 * abs(previousZ) + 2.0 * footprint * sqrt(max(1.0 - c * c, 0.0)) / c;

  vec2 texel = previousUV * size - 0.5;
  vec2 base = floor(texel);
  vec2 f = texel - base;
  vec2 kept = vec2(0.0); // (obscurance, frames), weighted
  float weight = 0.0;
  float seen = 0.0;      // the weight of the taps at the surface's depth, whichever face
  for (int i = 0; i < 4; i++) {
    ivec2 o = ivec2(i & 1, i >> 1);
    ivec2 q = ivec2(base) + o;
    if (uHasHistory == 0.0 || any(lessThan(q, ivec2(0))) || any(greaterThan(q, last))) continue;
    vec4 h = texelFetch(uHistory, q, 0);
    float w = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y);
    bool visible = h.g > 0.0 && abs(h.b - previousZ) <= tolerance;
    if (visible) seen += w;
    if (visible && dot(temporal_unpackNormal(h.a), n) > 0.9) {
      kept += w * h.rg;
      weight += w;
    }
  }
  float frames = weight > 1e-3 ? kept.y / weight * seen : 0.0;
  float history = weight > 1e-3 ? clamp(kept.x / weight, lo, hi) : current;
  float alpha = weight > 1e-3 ? max(uBlend, 1.0 / (frames + 1.0)) : 1.0;
  // The ray tracer in a still view: each frame's raw estimate is unbiased, so the history is their
  // plain running mean (alpha = 1 / (n + 1)), neither clamped nor filtered, and converges to the
  // truth itself as the frames grow; what it held from a moving view (at most 1 / uBlend frames:
  // uFrameCap) fades as 1 / n. Nothing moved, so the history is this pixel's own texel: read
  // through the four taps, the rounding of the reprojected position would blur it a little every
  // frame, and over hundreds of frames that blur, not the rays, would set the error.
  if (uConverge > 0.5) {
    current = texelFetch(uAORaw, clamp(rawPixel, ivec2(0), rawSize - 1), 0).r;
    vec4 own = texelFetch(uHistory, pixel, 0);
    bool same = uHasHistory > 0.0 && own.g > 0.0 && abs(own.b - z) <= tolerance;
    frames = same ? own.g : 0.0;
    history = same ? own.r : current;
    alpha = 1.0 / (frames + 1.0);
  }
  oHistory = vec4(mix(history, current, alpha), min(frames + 1.0, uFrameCap), z, packedNormal);
}
