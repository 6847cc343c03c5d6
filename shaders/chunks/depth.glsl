// The view-z convention every target that holds depth follows (the G-buffer's depth, the
// obscurance targets' g channel, the AO-only mode's prepared depth).
//
// Right-handed view space, the camera looks down -z, so a visible point has view z < 0. Where
// nothing was drawn the target holds 0: no geometry is at z = 0, which is behind the near plane.

bool depth_isBackground(float z) {
  return z >= 0.0;
}
