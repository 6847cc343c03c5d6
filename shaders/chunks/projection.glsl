// The projection, inverted and applied, in texture coordinates: shared by every pass that turns
// a pixel's view z into a view-space position or a view-space point into a pixel.
//
// Valid for any projection whose w row is (0, 0, m23, m33) and whose x, y rows have no cross
// terms: perspective and orthographic (m_cr = column c, row r of the projection matrix). From
// clip = M (S, 1), texture coordinate st = ndc / 2 + 1/2 and w = m23 z + m33:
//   st   = (S.xy (m00, m11) / 2 + S.z (m20, m21) / 2 + (m30, m31) / 2) / w + 1/2
//   P.xy = w (2 uv - 1) / (m00, m11) - z (m20, m21) / (m00, m11) - (m30, m31) / (m00, m11)
// src/uniforms.ts (projectionConstants) folds them into two vec4 pairs, so neither direction
// divides by a matrix entry per sample:
//   uToTexture[0] = (m00/2, m11/2, m20/2, m21/2), uToTexture[1] = (m30/2, m31/2, m23, m33)
//   uToView[0] = (2/m00, 2/m11, -1/m00, -1/m11), uToView[1] = (-m20/m00, -m21/m11, -m30/m00, -m31/m11)

uniform vec4 uToTexture[2];
uniform vec4 uToView[2];

// The view-space position seen at texture coordinate uv, whose view z is z.
vec3 projection_viewPosition(vec2 uv, float z) {
  float w = uToTexture[1].z * z + uToTexture[1].w;
  return vec3(w * (uv * uToView[0].xy + uToView[0].zw) + z * uToView[1].xy + uToView[1].zw, z);
}

// The unit direction away from the eye through the view-space point X: its view ray, continued
// behind it (along -z for an orthographic projection, whose m23 is 0).
vec3 projection_awayFromEye(vec3 X) {
  return uToTexture[1].z != 0.0 ? normalize(X) : vec3(0.0, 0.0, -1.0);
}

// The centre of the texel that texture coordinate st falls in, in a target of `size` texels, so
// that a position rebuilt there (projection_viewPosition) is exactly the one whose depth a
// nearest-filtered read returns.
vec2 projection_texelCentre(vec2 st, vec2 size) {
  return (floor(st * size) + 0.5) / size;
}

// Whether texture coordinate st lies on the target.
bool projection_onScreen(vec2 st) {
  return all(greaterThanEqual(st, vec2(0.0))) && all(lessThan(st, vec2(1.0)));
}

// The texel a view-space point S projects to, as the texture coordinate of that texel's centre
// (so a nearest-filtered texture() reads exactly that texel). Returns false when S is behind the
// camera or off screen; uv is then still a valid coordinate, for a branch-free caller.
bool projection_project(vec3 S, vec2 size, out vec2 uv) {
  float w = uToTexture[1].z * S.z + uToTexture[1].w;
  vec2 st = (S.xy * uToTexture[0].xy + S.z * uToTexture[0].zw + uToTexture[1].xy) / w + 0.5;
  uv = projection_texelCentre(st, size);
  return w > 0.0 && projection_onScreen(st);
}
