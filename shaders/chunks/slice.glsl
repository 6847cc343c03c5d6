// The slices the horizon-family estimators (GTAO, the visibility bitmask) integrate over: the
// half-planes through the view vector V, their angles and strata, and the cosine-weighted
// integral of an arc within one. shaders/gtao.frag.glsl derives them; this chunk holds them once.
//
// Angles in a slice are measured from V, positive towards its tangent T; gamma is the signed
// angle of the normal projected into the slice, n_p. The cosine-weighted visibility of the arc
// from V to angle h (the slice's share of A(P) = 1/pi integral V (n . w) dw, with the |sin|
// Jacobian of slicing about V) has the closed form
//
//   a(h) = integral over [0, h] of cos(theta - gamma) sin(theta) d theta
//        = (cos gamma + 2 h sin gamma - cos(2 h - gamma)) / 4,
//
// and the arc [h0, h1] (h0 <= 0 <= h1) integrates to a(h0) + a(h1) (Jimenez et al. 2016).
//
// Needs: chunks/gbuffer.glsl and uToTexture (chunks/projection.glsl); NOISE_SIZE (the tile's
// side, src/sampling/noise.ts); DEPTH_MIPS (0 or 1) and, with it, DEPTH_MIP_OFFSET
// (src/techniques/slice/layout.ts).

const float PI = 3.14159265358979;
const float HALF_PI = 1.57079632679490;

// The 4 x 4 ordered-dither (Bayer) matrix: 16 strata, one per pixel of the noise tile, whose
// side the kernel estimators, the box filter and the guard band's rounding share.
#if NOISE_SIZE != 4
#error "the Bayer matrix below is 4 x 4: NOISE_SIZE must be 4"
#endif
const int TILE_PIXELS = NOISE_SIZE * NOISE_SIZE;
const int BAYER[TILE_PIXELS] = int[TILE_PIXELS](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);

// The pixel's strata: u for the slice angles, u' for the step distances, u'' for a third pattern
// (the bitmask's sector grid). Each is (b + 1/2) / 16 for a permutation of the pixel's Bayer entry
// b, shifted by the frame's jitter (mod 1) when frames accumulate.
vec3 slice_strata(vec2 jitter) {
  ivec2 pixel = ivec2(gl_FragCoord.xy) % NOISE_SIZE;
  int b = BAYER[pixel.y * NOISE_SIZE + pixel.x];
  float u = fract((float(b) + 0.5) / float(TILE_PIXELS) + jitter.x);
  float uStep = fract((float((7 * b) % TILE_PIXELS) + 0.5) / float(TILE_PIXELS) + jitter.y);
  float uThird = fract((float((11 * b + 5) % TILE_PIXELS) + 0.5) / float(TILE_PIXELS) + jitter.x + jitter.y);
  return vec3(u, uStep, uThird);
}

// One slice of P (view position, normal n, view vector V, w = P's clip w, size in pixels).
struct Slice {
  vec3 T;          // the slice's unit tangent, normal to V
  vec2 d;          // the unit screen direction (pixels) that P + e T moves along
  float npLength;  // |n_p|
  float gamma;     // n_p's signed angle from V
  float cosGamma;
  float sinGamma;
  vec3 tangent;    // the tangent plane's line in the slice on T's side: n_p turned by pi/2 towards T
};

// The slice at azimuth phi about V, in the orthonormal basis (e1, e2) of the plane normal to V.
Slice slice_at(float phi, vec3 e1, vec3 e2, vec3 P, vec3 n, vec3 V, float w, vec2 size) {
  Slice s;
  s.T = cos(phi) * e1 + sin(phi) * e2;
  vec3 T = s.T;
  vec2 dst = (T.xy * uToTexture[0].xy + T.z * uToTexture[0].zw) * w - (P.xy * uToTexture[0].xy + P.z * uToTexture[0].zw + uToTexture[1].xy) * (uToTexture[1].z * T.z);
  s.d = normalize(dst * size);
  vec3 axis = cross(T, V);
  vec3 np = n - axis * dot(n, axis);
  s.npLength = length(np);
  s.cosGamma = clamp(dot(np, V) / max(s.npLength, 1e-12), -1.0, 1.0);
  s.gamma = (dot(np, T) < 0.0 ? -1.0 : 1.0) * acos(s.cosGamma);
  s.sinGamma = sin(s.gamma);
  s.tangent = s.cosGamma * T - s.sinGamma * V;
  return s;
}

// sin E below which a sample counts as on P's plane, whatever side of the normal it reads.
const float SLICE_PLANE = 0.01;

// A sample's elevation E above P's tangent plane within the slice, seen from one side of n_p: E
// from that side's tangent line (`tangent`: +-Slice.tangent), in [0, pi]: below pi/2 it lies in
// front of the normal, past pi/2 it overhangs P (between n_p and V, or beyond n_p from that side:
// a table's edge over the floor, the far side of a sphere resting on it). sin E alone cannot tell
// the two apart (sin E = sin(pi - E)), so the side of the normal is read from v . tangent. As a
// horizon angle from V that is h = gamma +- (pi/2 - E), what Jimenez et al. 2016 and Therrien et
// al. 2023 integrate. Returned as a measure that rises with E and costs no inverse sine: sin E in
// front of the normal, 2 - sin E past it (slice_elevationAngle turns it back), so the highest
// sample is still a maximum and a range weight scales it towards the side's low horizon (0).
// sin E = (v . n) / (|v| |n_p|) is measured from the tangent plane rather than from V, so that a
// neighbour on P's own plane has E = 0 exactly though the texel centre it is read at lies beside
// the slice (an angle from V would count that offset as occlusion, largest a pixel or two away,
// where every march starts).
float slice_elevation(vec3 v, vec3 n, float invLength, vec3 tangent) {
  float sinE = min(max(0.0, dot(v, n)) / max(length(v), 1e-12) * invLength, 1.0);
  // On or under the plane it is under the tangent line of the side it was marched on (E = 0), where
  // v . tangent says nothing: a slab's far end can lie beyond n_p from that line, under P. So it is
  // within a hair of the plane (SLICE_PLANE: a neighbour on P's own plane read at a texel centre
  // beside the slice, its depth rounded), where a sample marched on one side cannot lie beyond
  // n_p unless the surface is seen edge-on.
  return sinE > SLICE_PLANE && dot(v, tangent) < 0.0 ? 2.0 - sinE : sinE;
}

// E in [0, pi] from slice_elevation's measure m in [0, 2].
float slice_elevationAngle(float m) {
  return m <= 1.0 ? asin(m) : PI - asin(2.0 - m);
}

// a(h) above: the cosine-weighted integral of the arc from V to horizon angle h.
float slice_arc(float h, Slice s) {
  return 0.25 * (s.cosGamma + 2.0 * h * s.sinGamma - cos(2.0 * h - s.gamma));
}

// What both estimators know of the pixel they shade before the slices: its G-buffer point, the
// view vector, r in pixels, the basis the slices turn in, and the strata.
struct SlicePixel {
  vec2 size;
  vec2 uv;
  float z;
  vec3 P;
  vec3 n;
  vec3 V;
  float w;           // P's clip w
  float radiusPixels;
  vec3 e1;           // e1, e2: an orthonormal basis of the plane normal to V
  vec3 e2;
  vec3 strata;       // slice_strata
};

// The pixel's setup for radius r (scene units); false on background.
bool slice_pixel(out SlicePixel p, float radius, vec2 jitter) {
  if (!gbuffer_pixel(p.size, p.uv, p.z)) return false;
  p.P = projection_viewPosition(p.uv, p.z);
  p.n = gbuffer_normalAt(p.uv);
  // Towards the eye along P's view ray (+z for an orthographic projection).
  p.V = -projection_awayFromEye(p.P);
  // r in pixels at P's depth: d st / d x = (m00 / 2) / w (chunks/projection.glsl).
  p.w = uToTexture[1].z * p.z + uToTexture[1].w;
  p.radiusPixels = radius * uToTexture[0].x / p.w * p.size.x;
  // V is never far from +z inside a frustum, so y is never parallel to it.
  p.e1 = normalize(cross(vec3(0.0, 1.0, 0.0), p.V));
  p.e2 = cross(p.V, p.e1);
  p.strata = slice_strata(jitter);
  return true;
}

#if DEPTH_MIPS
// The depth MIP chain (src/techniques/slice/depth-mips.ts, shaders/depth-mips.frag.glsl): level k
// texel t holds one G-buffer point of the 2^k x 2^k block it covers, chosen on the rotated grid of
// Scalable Ambient Obscurance (McGuire, Mara, Luebke, HPG 2012, section 3.2), as its view z's
// bits and its pixel (x + 65536 y). A far step reads a small level, so its reads stay in cache,
// and still a real surface point at its own pixel: no average invents a surface across a
// silhouette, and a plane stays a plane. uDepthMips' level k - 1 is the chain's level k.
uniform highp usampler2D uDepthMips;
uniform int uDepthMipLevels;  // its levels: DEPTH_MIP_LEVELS (src/techniques/slice/layout.ts), fewer for a tiny frame
#endif

// The G-buffer point a step `pixels` from P reads at texture coordinate st: its view z, and its
// pixel's centre in q. Without the chain, the texel st falls in.
float slice_sample(vec2 st, float pixels, vec2 size, out vec2 q) {
#if DEPTH_MIPS
  // A step 2^(k + DEPTH_MIP_OFFSET) pixels long or longer reads level k (XeGTAO's DepthMIPSamplingOffset).
  int level = int(clamp(floor(log2(pixels) - float(DEPTH_MIP_OFFSET)), 0.0, float(uDepthMipLevels)));
  if (level > 0) {
    ivec2 texel = clamp(ivec2(floor(st * size)) >> level, ivec2(0), textureSize(uDepthMips, level - 1) - 1);
    uvec2 point = texelFetch(uDepthMips, texel, level - 1).rg;
    q = (vec2(float(point.y & 0xffffu), float(point.y >> 16u)) + 0.5) / size;
    return uintBitsToFloat(point.x);
  }
#endif
  q = projection_texelCentre(st, size);
  return gbuffer_depthAt(q);
}
