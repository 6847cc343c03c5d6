#version 300 es
#define SHADER_NAME gtao
// Ground-truth based ambient occlusion, horizon-based (Jimenez, Wu, Pesce, Jarabo, "Practical
// Realtime Strategies for Accurate Indirect Occlusion", SIGGRAPH 2016 course; Activision tech
// report ATVI-TR-16-01). It estimates the cosine-weighted visibility the study's ray tracer
// measures,
//
//   A(P) = 1/pi * integral over the hemisphere around n of V(P, w) (n . w) dw,
//
// in slices: half-planes through the view vector V = normalize(-P) (V = +z for an orthographic
// camera). The slice at azimuth phi about V holds V and the unit tangent T = cos phi e1 + sin phi
// e2 (e1, e2 orthonormal, normal to V); angles are measured from V, positive towards T. Taking phi
// uniform about V, not the screen direction uniform, keeps the estimate unbiased off the image's
// centre, where the two differ. With the normal projected into the slice, n_p, at signed angle
// gamma from V, and the horizon angles h0 <= 0 <= h1 (the highest occluder on either side), the
// visible arc has the closed-form cosine-weighted integral (the report's analytic inner integral:
// the visibility integral above in slice form, each slice's arc integrated exactly)
//
//   a(h) = (cos gamma + 2 h sin gamma - cos(2 h - gamma)) / 4,
//   A(P) ~= (1 / S) * sum over the S slices of |n_p| (a(h0) + a(h1)),
//
// each h within the hemisphere, gamma -+ pi/2. An open plane gives exactly 1, a point in a
// 90-degree crease 1/2.
//
// The horizons: the slice projects to the screen line through P's pixel along d = d st / d e of
// P + e T; the march reads depth along +d and -d. A sample Q, v = Q - P, rises above P's tangent
// plane by the elevation E within the slice, taken from the tangent line on its side and in
// [0, pi] (chunks/slice.glsl, slice_elevation): past pi/2 it overhangs P, standing between V and
// n_p (a table's edge over the floor, the far side of a sphere resting on it), and a horizon
// there hides the arc around the normal, where the cosine weight is highest. With E the highest
// elevation on each side, h1 = gamma + pi/2 - E1 and h0 = gamma - pi/2 + E0: signed angles from
// V, each within the hemisphere (Jimenez et al. 2016, section 4), and neither past V, which P is
// seen along. An unsigned sin E alone would put an overhang at its mirror image about n_p.
//
// Bounded like the truth (its rays stop at r): a sample at distance d lifts the horizon only by
// its range weight g(d) = clamp(a - b d, 0, 1) (schema.range; alchemy.frag.glsl), its elevation
// measure being scaled by it towards its side's low horizon, n_p -+ pi/2 (XeGTAO's falloff). d
// may be taken with the view-z offset stretched by 1 + c (uDepthStretch: XeGTAO's thin occluder
// compensation), so that a column far in front of P in depth fades before one beside it.
//
// Thickness. A depth buffer read as a height field is infinitely thick behind every visible
// surface: a column before an aisle hides the whole arc under it, and a thin shell overhanging P
// hides the arc around the normal. Each sample is instead a slab of thickness t r along its view
// ray (uThickness; the bitmask's model, Therrien et al. 2023), which hides only the arc between
// its front face and its back, [M(E_back), M(E_front)] with M(E) = 1 - cos E (the cosine-weighted
// share of the side's arc from its tangent line up to E, in the slice's plane). A horizon holds
// one angle, not a set of arcs, so each side keeps one arc: a sample's arc that meets it joins it
// (the steps up a wall, each a short slab, make one arc), one that does not replaces it when it
// hides more. The side's horizon is the elevation that hides as much from the tangent line,
// E = acos(1 - (M_front - M_back)). With t = 0 (a height field) every arc starts on the tangent
// plane, the arc is [0, the highest M], and this is the paper's horizon exactly. The report's
// thickness heuristic (a decay of the horizon, not XeGTAO's compensation): a sample below the
// current horizon pulls it back by uThinOccluder; 0 = plain maximum.
//
// Samples: SLICE_COUNT directions pi / S apart, at phi_i = pi (i + u) / S, and STEP_COUNT steps
// each way at distances ((j + u') / STEP_COUNT)^2 of the march's reach m r projected at P (uRadius),
// at least a pixel away. A side's horizon is the highest of its few steps, so with m = 1 the
// farthest, on average well inside r, sets it where the truth's rays reach r; m > 1 moves the last
// steps out towards r (the range weight and the slabs keep r).
// u and u' are strata of a 4 x 4 tile: u = (b + 1/2) / 16 with b the pixel's entry in the Bayer
// matrix, u' the same for 7 b mod 16, both shifted by the frame's jitter (mod 1) when frames
// accumulate. A slice's value depends on its angle to the normal's tilt
// (|n_p| and gamma change with phi), so S slices alone are a coarse quadrature of the integral over
// phi; stratified over the tile, the 16 pixels take 16 S evenly spaced directions, which the 4 x 4
// filter averages. A step off screen or on background leaves the horizon as it is.
//
// What counts as an occluder, and the estimate made of the slices, come from the chunk
// gtao_occluders (shaders/chunks/gtao_occluders.glsl), which alchemy-ao/raytraced replaces to
// estimate only the objects outside its BVH (shaders/raytraced/occluders.glsl).
//
// In:  uDepth, uNormal (G-buffer). Out: r = visibility, 1 = unoccluded (at or above 1 where nothing occludes: see the end),
// g = view z (as alchemy.frag.glsl). Background = (1, 0).
// Defines: SLICE_COUNT, STEP_COUNT, NOISE_SIZE (the tile's side, src/sampling/noise.ts).
precision highp float;
precision highp int;

#include <gbuffer>
#include <slice>

uniform float uRadius;       // m r, scene units: how far the march reaches (schema.reach)
uniform vec2 uRangeFade;     // (a, b) of the range weight g(d) = clamp(a - b d, 0, 1)
uniform float uThinOccluder; // the thickness heuristic's blend, [0, 1)
uniform float uDepthStretch; // 1 + c: a sample's view-z offset stretched before the range weight (XeGTAO's thin occluder compensation)
uniform vec2 uJitter;        // the frame's shift of both strata (0 for a still image; temporal accumulation: src/uniforms.ts)
uniform float uPower;        // the estimate's exponent (1 = the paper's; see the end)
uniform float uThickness;    // t r, scene units: how far behind its front face a sample occludes (0: a height field, infinitely thick)

#include <gtao_occluders>

out vec2 oObscurance;

// M(E) = 1 - cos E from slice_elevation's measure m of E (sin E, or 2 - sin E past the normal).
float gtao_measure(float m) {
  float c = m <= 1.0 ? sqrt(max(1.0 - m * m, 0.0)) : -sqrt(max(1.0 - (2.0 - m) * (2.0 - m), 0.0));
  return 1.0 - c;
}

// One step of the march: the side's occluded arc (above) after the sample at texture
// coordinate st, seen from the side whose tangent line is `tangent` (n is P's unit normal,
// 1 / invLength = |n_p|).
vec2 gtao_step(vec2 occluded, vec2 st, float pixels, vec2 size, vec3 P, vec3 n, float invLength, vec3 tangent) {
  vec2 q;
  float zq = slice_sample(st, pixels, size, q);
  vec3 Q = projection_viewPosition(q, zq);
  vec3 v = Q - P;
  float g = clamp(uRangeFade.x - uRangeFade.y * length(vec3(v.xy, v.z * uDepthStretch)), 0.0, 1.0);
  // The arc the sample hides, [back, front] in M: from the tangent plane for a height field.
  float front = gtao_measure(g * slice_elevation(v, n, invLength, tangent));
  float back = 0.0;
  if (uThickness > 0.0) {
    // The slab's back, along the view ray behind Q.
    back = min(gtao_measure(g * slice_elevation(v + uThickness * projection_awayFromEye(Q), n, invLength, tangent)), front);
  }
  vec2 next = occluded;
  if (back <= occluded.y && front >= occluded.x) next = vec2(min(occluded.x, back), max(occluded.y, front));
  else if (front - back > occluded.y - occluded.x) next = vec2(back, front);
  // The report's decay: a sample below the horizon pulls it back.
  if (front < occluded.y) next.y = mix(next.y, max(front, next.x), uThinOccluder);
  return gtao_occluders_visible(q, st, zq) ? next : occluded;
}

void main() {
  SlicePixel p;
  if (!slice_pixel(p, uRadius, uJitter)) {
    oObscurance = vec2(1.0, 0.0);
    return;
  }
  vec2 size = p.size;
  vec2 uv = p.uv;
  vec3 P = p.P;
  vec3 n = p.n;
  float u = p.strata.x;
  float uStep = p.strata.y;

  float visibility = 0.0;
  for (int i = 0; i < SLICE_COUNT; i++) {
    // The slice's tangent T at azimuth phi about V, and the screen direction P + e T moves along.
    float phi = PI * (float(i) + u) / float(SLICE_COUNT);
    Slice slice = slice_at(phi, p.e1, p.e2, P, n, p.V, p.w, size);
    float invLength = 1.0 / max(slice.npLength, 1e-12);
    vec2 occluded1 = vec2(0.0);
    vec2 occluded0 = vec2(0.0);
    // A plain loop, not unrolled: inside the slice loop, SwiftShader fails to build the program
    // once 16 steps are unrolled, and a GPU's compiler unrolls a constant bound itself.
    for (int j = 0; j < STEP_COUNT; j++) {
      float t = (float(j) + uStep) / float(STEP_COUNT);
      float pixels = max(t * t * p.radiusPixels, 1.0);
      vec2 offset = slice.d * pixels / size;
      occluded1 = gtao_step(occluded1, uv + offset, pixels, size, P, n, invLength, slice.tangent);
      occluded0 = gtao_step(occluded0, uv - offset, pixels, size, P, n, invLength, -slice.tangent);
    }
    // Each side's horizon hides its occluded measure; V itself is never occluded (P is seen along
    // it), so neither horizon passes it.
    float h1 = max(slice.gamma + HALF_PI - acos(clamp(1.0 - (occluded1.y - occluded1.x), -1.0, 1.0)), 0.0);
    float h0 = min(slice.gamma - HALF_PI + acos(clamp(1.0 - (occluded0.y - occluded0.x), -1.0, 1.0)), 0.0);
    visibility += slice.npLength * (slice_arc(h0, slice) + slice_arc(h1, slice));
    gtao_occluders_slice(slice);
  }
  // Raised to uPower (XeGTAO's final value power): each horizon is the highest of a few samples,
  // so the march misses part of it between steps and the estimate errs open; a power above 1
  // darkens in proportion to what is occluded already, leaving an open plane (1) as it is.
  float estimate = gtao_occluders_estimate(visibility);
  oObscurance = vec2(uPower == 1.0 ? estimate : pow(estimate, uPower), p.z);
}
