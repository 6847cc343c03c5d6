// GTAO beside the ray tracer (shaders/raytraced.frag.glsl): shaders/gtao.frag.glsl compiled with
// this in place of its chunk gtao_occluders (src/techniques/raytraced/occluders.ts). Only samples
// on the objects the ray tracer's BVH does not hold occlude (uOccluders' alpha, from the
// G-buffer's motion target), and the estimate is the visibility they leave over the visibility
// of the same slices with nothing in them, in [0, 1]: exactly 1 where none is near, so that it
// multiplies into the traced visibility and changes nothing else.
uniform sampler2D uOccluders; // a = 1 on what the ray tracer cannot see

bool gtao_occluders_saw = false; // whether any step landed on one: if none did, the estimate is exactly 1
float gtao_occluders_open = 0.0;   // the same slices' visibility with nothing in them

bool gtao_occluders_visible(vec2 q, vec2 st, float zq) {
  if (texture(uOccluders, q).a < 0.5) return false;
  bool visible = projection_onScreen(st) && !depth_isBackground(zq);
  gtao_occluders_saw = gtao_occluders_saw || visible;
  return visible;
}

// An open slice's horizons lie at the hemisphere's edge, n_p -+ pi/2, neither past V.
void gtao_occluders_slice(Slice slice) {
  gtao_occluders_open += slice.npLength * (slice_arc(min(slice.gamma - HALF_PI, 0.0), slice) + slice_arc(max(slice.gamma + HALF_PI, 0.0), slice));
}

float gtao_occluders_estimate(float visibility) {
  return gtao_occluders_saw && gtao_occluders_open > 1e-6 ? clamp(visibility / gtao_occluders_open, 0.0, 1.0) : 1.0;
}
