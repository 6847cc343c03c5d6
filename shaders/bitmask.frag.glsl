#version 300 es
#define SHADER_NAME bitmask
// Visibility-bitmask ambient occlusion (Therrien, Levesque, Gilet, "Screen Space Indirect
// Lighting with Visibility Bitmask", 2023, arXiv 2301.11376), estimating the same cosine-weighted
// visibility as GTAO and the study's ray tracer,
//
//   A(P) = 1/pi * integral over the hemisphere around n of V(P, w) (n . w) dw,
//
// over the same slices (chunks/slice.glsl: half-planes through the view vector V at azimuths
// phi, the normal projected into each at signed angle gamma). Where GTAO keeps one horizon per
// side (the highest sample, so everything below it counts as occluded: every occluder is
// infinitely thick), each slice here keeps a mask of SECTORS sectors of the hemisphere
// alpha = theta - gamma in [-pi/2, pi/2] (alpha from n_p; -pi/2 and pi/2 the tangent plane on
// either side). A sample Q marks the sectors between its front face and its front face pushed
// back along its view ray by the thickness t (uThickness, scene units): the angles, from n_p, of
// Q and of Q + t ray_Q, each from its elevation E above P's tangent plane within the slice, in
// [0, pi] from the tangent line of the side it was marched on, as in GTAO (chunks/slice.glsl:
// past pi/2 it overhangs P; a neighbour on P's own plane marks nothing).
// Light passes behind an object thinner than t. Occlusion is the union of what the samples mark:
// like GTAO's maximum, not a mean over the steps, so a frame's short march misses what a long one
// finds however its steps turn from frame to frame (docs/temporal.md measures it).
//
// Each sector k, theta in [theta_k, theta_k+1] with theta_k = gamma - pi/2 + k pi / SECTORS,
// weighs its exact cosine-weighted share of the slice, w_k = A(theta_k+1) - A(theta_k), where
// A(theta) = sign(theta) a(theta) is the integral from V with the |sin theta| Jacobian (a(h) of
// chunks/slice.glsl), so the visible sectors sum to the same quantity GTAO integrates and an
// empty mask to exactly the open plane's value:
//
//   A(P) ~= (1 / S) * sum over the S slices of |n_p| * (sum over the unmarked sectors k of w_k).
//
// A sample's interval [x0, x1] (in sectors) marks sectors floor(x0 + o) to floor(x1 + o) - 1, o
// the pixel's third stratum (jittered per frame): rounding both ends at a random offset marks, on
// average, exactly the interval's length, where rounding outwards would always err towards
// occlusion. Bounded as the truth is (its rays stop at r): the slab is cut to the ball
// |X - P| <= rho, rho = R r (uBall; R the range setting, 1 the truth's own bound), and marks the
// angles of the part inside, nothing where none is. Along the view ray X = Q + s ray that is
//
//   s^2 + 2 s (ray . v) + |v|^2 - rho^2 <= 0,  v = Q - P,  s in [0, t],
//
// so a slab that passes P at more than rho marks nothing, and one that enters the ball behind
// its front face (a pole in front of the wall P lies on) marks only what lies within rho. GTAO
// cannot cut a horizon so and fades it (XeGTAO's falloff); the slab is the thing the ray hits.
// Steps, slices and strata are GTAO's (gtao.frag.glsl), the march reaching m r (uRadius; the
// ball keeps R r): a sector found by the few steps is missed between them as a horizon is.
//
//
// Refining a still view (REFINE: the pass keeps its masks, src/techniques/bitmask/pass.ts; uStill: nothing
// moved since the last frame): the slices keep their angles and the sectors their grid from frame
// to frame, only the steps move along each slice (the strata's second coordinate), and each
// slice's mask is ORed into the one the last frame left (uMaskHistory, this very pixel: nothing
// moved). Stillness is a uniform, not a #define, so a view that stops or starts moving rebuilds
// no program; while it moves the masks are this frame's alone. The union is
// then the union of every frame's steps, so the frames converge on the dense march's occlusion of
// these slices, which no mean of frames reaches (the union above is not a mean); the filter and
// the 4 x 4 tile of slice angles still average the slices.
//
// In:  uDepth, uNormal (G-buffer); uMaskHistory (REFINE). Out: r = visibility, 1 = unoccluded,
// g = view z (as alchemy.frag.glsl), background = (1, 0); with REFINE, oMasks: the slices' masks.
// Defines: SLICE_COUNT, STEP_COUNT, NOISE_SIZE, REFINE, REFINE_SLICES.
precision highp float;
precision highp int;

#include <gbuffer>
#include <slice>

uniform float uRadius;       // m r, scene units: how far the march reaches (schema.reach)
uniform float uBall;         // rho = R r, scene units: occluders count within it of P (0: no bound)
uniform float uThickness;    // t, scene units: how far behind its front face a sample occludes
uniform vec2 uJitter;        // the frame's shift of the strata (0 for a still image)

layout(location = 0) out vec2 oObscurance;

#if REFINE
#if SLICE_COUNT > REFINE_SLICES
#error "the masks keep one slice a channel: SLICE_COUNT must be at most REFINE_SLICES"
#endif
uniform highp usampler2D uMaskHistory;  // last frame's masks of this pixel's slices (r, g)
uniform float uHasMaskHistory;          // 0 unless this frame and the last were still: nothing to OR into
uniform float uStill;                   // 1: nothing moved since the last frame
layout(location = 1) out uvec2 oMasks;
#endif

const int SECTORS = 32;

// Sectors [first, last) as bits (first, last in 0..SECTORS).
uint bitmask_range(int first, int last) {
  uint below = last >= SECTORS ? 0xffffffffu : (1u << uint(last)) - 1u;
  uint under = first >= SECTORS ? 0xffffffffu : (1u << uint(first)) - 1u;
  return first >= last ? 0u : below & ~under;
}

// The elevation angle E of view-space point X above P's tangent plane within the slice of
// |n_p| = 1 / invLength, from the tangent line `tangent` of the side it was marched on, in [0, pi]
// (chunks/slice.glsl: past pi/2 it overhangs P).
float bitmask_elevation(vec3 X, vec3 P, vec3 n, float invLength, vec3 tangent) {
  return slice_elevationAngle(slice_elevation(X - P, n, invLength, tangent));
}

// The sectors sample at texture coordinate st marks, on the side `side` (+1: towards T, alpha
// from n_p towards the tangent at +pi/2; -1: the other), with sector offset o.
uint bitmask_sample(vec2 st, float pixels, vec2 size, vec3 P, vec3 n, float invLength, vec3 tangent, float side, float o) {
  vec2 q;
  float zq = slice_sample(st, pixels, size, q);
  if (!projection_onScreen(st) || depth_isBackground(zq)) return 0u;
  vec3 Q = projection_viewPosition(q, zq);
  // Back along the view ray: away from the eye at the origin, or along -z for an orthographic camera.
  vec3 ray = projection_awayFromEye(Q);
  // The slab [0, t] along it, cut to the ball of radius uBall about P.
  float s0 = 0.0;
  float s1 = uThickness;
  if (uBall > 0.0) {
    vec3 v = Q - P;
    float along = dot(ray, v);
    float disc = along * along - (dot(v, v) - uBall * uBall);
    if (disc <= 0.0) return 0u;
    float root = sqrt(disc);
    s0 = max(s0, -along - root);
    s1 = min(s1, -along + root);
    if (s0 >= s1) return 0u;
  }
  float front = bitmask_elevation(Q + s0 * ray, P, n, invLength, side * tangent);
  float back = bitmask_elevation(Q + s1 * ray, P, n, invLength, side * tangent);
  // Elevation E on side +1 is alpha = pi/2 - E; on side -1, alpha = E - pi/2. In sectors from alpha = -pi/2:
  float scale = float(SECTORS) / PI;
  float a = side > 0.0 ? (PI - min(front, back)) * scale : max(front, back) * scale;
  float b = side > 0.0 ? (PI - max(front, back)) * scale : min(front, back) * scale;
  float x0 = min(a, b);
  float x1 = max(a, b);
  return bitmask_range(int(floor(x0 + o)), int(floor(x1 + o)));
}

// The cosine-weighted visibility of the slice's unmarked sectors: sum of w_k over them.
float bitmask_visible(uint mask, Slice s) {
  float visible = 0.0;
  float width = PI / float(SECTORS);
  float theta = s.gamma - HALF_PI;
  float previous = sign(theta) * slice_arc(theta, s);
  for (int k = 0; k < SECTORS; k++) {
    float next = theta + width;
    float at = sign(next) * slice_arc(next, s);
    if ((mask & (1u << uint(k))) == 0u) visible += at - previous;
    previous = at;
    theta = next;
  }
  return visible;
}

void main() {
  SlicePixel p;
  vec2 jitter = uJitter;
#if REFINE
  // Still: the slices' angles and the sector grid stay; the steps move.
  if (uStill > 0.5) jitter.x = 0.0;
#endif
  if (!slice_pixel(p, uRadius, jitter)) {
    oObscurance = vec2(1.0, 0.0);
#if REFINE
    oMasks = uvec2(0u);
#endif
    return;
  }
#if REFINE
  if (uStill > 0.5) p.strata.z = slice_strata(vec2(0.0)).z;
  uvec2 history = uHasMaskHistory > 0.5 ? texelFetch(uMaskHistory, ivec2(gl_FragCoord.xy), 0).rg : uvec2(0u);
  uvec2 masks = uvec2(0u);
#endif
  float visibility = 0.0;
  for (int i = 0; i < SLICE_COUNT; i++) {
    float phi = PI * (float(i) + p.strata.x) / float(SLICE_COUNT);
    Slice slice = slice_at(phi, p.e1, p.e2, p.P, p.n, p.V, p.w, p.size);
    float invLength = 1.0 / max(slice.npLength, 1e-12);
    uint mask = 0u;
    for (int j = 0; j < STEP_COUNT; j++) {
      float t = (float(j) + p.strata.y) / float(STEP_COUNT);
      float pixels = max(t * t * p.radiusPixels, 1.0);
      vec2 offset = slice.d * pixels / p.size;
      mask |= bitmask_sample(p.uv + offset, pixels, p.size, p.P, p.n, invLength, slice.tangent, 1.0, p.strata.z);
      mask |= bitmask_sample(p.uv - offset, pixels, p.size, p.P, p.n, invLength, slice.tangent, -1.0, p.strata.z);
    }
#if REFINE
    mask |= history[i];
    masks[i] = mask;
#endif
    visibility += slice.npLength * bitmask_visible(mask, slice);
  }
#if REFINE
  oMasks = masks;
#endif
  // Not clamped at 1, for GTAO's reason (gtao.frag.glsl): the filter's average of the slices'
  // quadrature is what converges.
  oObscurance = vec2(max(visibility / float(SLICE_COUNT), 0.0), p.z);
}
