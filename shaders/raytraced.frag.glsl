#version 300 es
#define SHADER_NAME raytraced
// Ray-traced ambient occlusion: the definition itself, estimated with a few rays a pixel against
// the scene's real triangles. The cosine-weighted visibility bounded at r,
//
//   A(P) = 1/pi * integral over the hemisphere around n of V(P, w) (n . w) dw,
//   V(P, w) = 0 where the ray from P along w meets a triangle within r, else 1,
//
// is the quantity the slice estimators approximate and the study's ray tracer measures (Jimenez
// et al., "Practical Realtime Strategies for Accurate Indirect Occlusion", SIGGRAPH 2016, eq. 1).
// With directions drawn with pdf (n . w) / pi (Malley's method: a point uniform in the unit disk
// lifted onto the hemisphere; Pharr, Jakob, Humphreys, "Physically Based Rendering", 3rd ed.,
// section 13.6.3) the cosine cancels and A is the expected unoccluded fraction of the rays: each
// frame's k rays give an unbiased estimate, and frames accumulated give the mean of k n rays.
//
// The k rays of frame f at a pixel are the points f k + j (j < k) of the R2 sequence (Roberts,
// "The Unreasonable Effectiveness of Quasirandom Sequences", 2018), shifted by the pixel's own
// offset (a hash of its coordinates; Cranley and Patterson, 1976): low-discrepancy over the
// frames a still view accumulates, and decorrelated between neighbouring pixels, so that one
// frame's error is noise a depth-aware filter removes, not a pattern.
//
// The triangles are held in a bounding volume hierarchy (three-mesh-bvh builds it:
// src/techniques/raytraced/bvh.ts packs it), in world space: uNodes holds two texels a node,
// (min.xyz, a) and (max.xyz, b); a leaf has a = -count and b = its first triangle, an inner node
// a = its second child (its first is the node after it). uTriangles holds three texels a
// triangle, its first vertex and its two edges from it (Moller and Trumbore, "Fast, Minimum
// Storage Ray/Triangle Intersection", JGT 1997). An occlusion ray needs any hit within r, not
// the nearest: the traversal stops at the first.
//
// A ray starts at P pushed off its surface along n by uOffset (1 + |z|): a point reconstructed
// from a float depth buffer sits up to about 1e-4 |z| off its triangle, and one that lands behind
// it would see every ray hit (the study's tracer pushes its rays off by the same rule).
//
// SCREEN_OCCLUSION: the objects the BVH does not hold (moving, added later) occlude through the
// screen instead: uScreen holds the visibility GTAO finds with them as its only occluders,
// relative to none (raytraced/occluders.glsl), and multiplies the traced visibility, as if
// the two were independent. Away from such objects it is exactly 1.
//
// In:  uDepth, uNormal (G-buffer, view space), uNodes, uTriangles (the BVH, world space).
// Out: r = visibility, 1 = unoccluded; g = view z (as the other estimators). Background = (1, 0).
// Defines: STACK_DEPTH (the BVH's depth bound, from its packing), TEXTURE_WIDTH (texels a row of
// both textures), SCREEN_OCCLUSION.
precision highp float;
precision highp int;
precision highp sampler2D;

#include <gbuffer>

uniform sampler2D uNodes;
uniform sampler2D uTriangles;
uniform mat4 uViewToWorld;
uniform float uRadius;    // r, scene units
uniform float uOffset;    // the push off the surface, per unit of 1 + |z|
uniform int uRays;        // k, rays this frame
uniform int uFrame;       // f, the frame's index in the sequence
#if SCREEN_OCCLUSION
uniform sampler2D uScreen;
#endif

out vec4 oAO;

const float PI = 3.14159265358979;

// Texel `index` of a texture filled row by row, TEXTURE_WIDTH texels a row (a constant: no
// size query on every fetch of the walk).
vec4 raytraced_fetch(sampler2D tex, int index) {
  return texelFetch(tex, ivec2(index % TEXTURE_WIDTH, index / TEXTURE_WIDTH), 0);
}

// The slab test: whether the ray o + t d, t in [0, tMax], meets the box (inverse direction given).
bool raytraced_box(vec3 o, vec3 inverse, vec3 lo, vec3 hi, float tMax) {
  vec3 t0 = (lo - o) * inverse;
  vec3 t1 = (hi - o) * inverse;
  vec3 near = min(t0, t1);
  vec3 far = max(t0, t1);
  float enter = max(max(near.x, near.y), max(near.z, 0.0));
  float leave = min(min(far.x, far.y), min(far.z, tMax));
  return enter <= leave;
}

// Moller-Trumbore, either face: whether o + t d meets the triangle (a, a + e1, a + e2) at 0 < t < tMax.
bool raytraced_triangle(vec3 o, vec3 d, vec3 a, vec3 e1, vec3 e2, float tMax) {
  vec3 p = cross(d, e2);
  float det = dot(e1, p);
  if (abs(det) < 1e-12) return false;
  float inv = 1.0 / det;
  vec3 s = o - a;
  float u = dot(s, p) * inv;
  vec3 q = cross(s, e1);
  float v = dot(d, q) * inv;
  float t = dot(e2, q) * inv;
  return u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 0.0 && t < tMax;
}

// Whether any triangle lies on the ray within tMax: a depth-first walk, the second child of each
// node crossed kept on a stack.
bool raytraced_occluded(vec3 o, vec3 d, float tMax) {
  vec3 inverse = 1.0 / d;
  int stack[STACK_DEPTH];
  int top = 0;
  int node = 0;
  for (;;) {
    vec4 lo = raytraced_fetch(uNodes, 2 * node);
    vec4 hi = raytraced_fetch(uNodes, 2 * node + 1);
    if (raytraced_box(o, inverse, lo.xyz, hi.xyz, tMax)) {
      if (lo.w < 0.0) {
        int first = int(hi.w);
        int last = first + int(-lo.w);
        for (int i = first; i < last; i++) {
          vec3 a = raytraced_fetch(uTriangles, 3 * i).xyz;
          vec3 e1 = raytraced_fetch(uTriangles, 3 * i + 1).xyz;
          vec3 e2 = raytraced_fetch(uTriangles, 3 * i + 2).xyz;
          if (raytraced_triangle(o, d, a, e1, e2, tMax)) return true;
        }
      } else {
        // The packing bounds the tree's depth by STACK_DEPTH, so the stack never overflows.
        stack[top++] = int(lo.w);
        node = node + 1;
        continue;
      }
    }
    if (top == 0) return false;
    node = stack[--top];
  }
  return false;
}

// A pixel's own offset of the sequence, in 32-bit fixed point (an integer hash: Jarzynski and
// Olano, "Hash Functions for GPU Rendering", JCGT 2020, pcg2d).
uvec2 raytraced_pixelShift(uvec2 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * 1664525u;
  v.y += v.x * 1664525u;
  v ^= v >> 16u;
  v.x += v.y * 1664525u;
  v.y += v.x * 1664525u;
  v ^= v >> 16u;
  return v;
}

void main() {
  vec2 size;
  vec2 uv;
  float z;
  if (!gbuffer_pixel(size, uv, z)) {
    oAO = vec4(1.0, 0.0, 0.0, 1.0);
    return;
  }
  vec3 P = (uViewToWorld * vec4(projection_viewPosition(uv, z), 1.0)).xyz;
  vec3 n = normalize(mat3(uViewToWorld) * gbuffer_normalAt(uv));
  // Any tangent frame about n (Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 2017).
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float b = n.x * n.y * a;
  vec3 t1 = vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
  vec3 t2 = vec3(b, s + n.y * n.y * a, -n.y);
  vec3 origin = P + n * uOffset * (1.0 + abs(z));
  uvec2 shift = raytraced_pixelShift(uvec2(gl_FragCoord.xy));
  int open = 0;
  for (int j = 0; j < uRays; j++) {
    // R2 in 32-bit fixed point (its two constants times 2^32), exact however many frames have run.
    uvec2 q = shift + uint(uFrame * uRays + j) * uvec2(3242174889u, 2447445414u);
    vec2 u = vec2(q >> 8u) * (1.0 / 16777216.0);
    float radius = sqrt(u.x);
    float phi = 2.0 * PI * u.y;
    vec3 w = t1 * (radius * cos(phi)) + t2 * (radius * sin(phi)) + n * sqrt(max(0.0, 1.0 - u.x));
    if (!raytraced_occluded(origin, w, uRadius)) open++;
  }
  float visibility = float(open) / float(uRays);
#if SCREEN_OCCLUSION
  visibility *= texelFetch(uScreen, ivec2(gl_FragCoord.xy), 0).r;
#endif
  oAO = vec4(visibility, z, 0.0, 1.0);
}
