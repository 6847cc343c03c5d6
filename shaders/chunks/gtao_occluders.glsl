// What GTAO's march counts as an occluder, and the estimate it makes of its slices
// (shaders/gtao.frag.glsl includes this after its uniforms). Here: every sample on screen that is
// not background, and the mean of the slices' visibility. alchemy-ao/raytraced compiles GTAO with
// this chunk replaced (shaders/raytraced/occluders.glsl: only the objects outside its BVH
// occlude), so that an app without the ray tracer carries none of that.

// Whether the sample at texture coordinate q (the step's position st) can lift a horizon.
bool gtao_occluders_visible(vec2 q, vec2 st, float zq) {
  return projection_onScreen(st) && !depth_isBackground(zq);
}

// Called once a slice's horizons are known.
void gtao_occluders_slice(Slice slice) {}

// The estimate from the slices' summed visibility (each |n_p| (a(h0) + a(h1))).
//
// Not clamped at 1: a pixel's few slices give a quadrature sample of the integral over phi that
// lies above or below it (at grazing angles by tens of percent), and the filter's average of
// them is what converges; clamping each first would bias the average low. The R8 target after
// the filter and the shading pass clamp.
float gtao_occluders_estimate(float visibility) {
  return max(visibility / float(SLICE_COUNT), 0.0);
}
