/**
 * The projection in double precision, from the matrix itself (never the shaders' folded
 * constants): the independent side of every check that reconstructs view-space positions
 * (the ray-traced truth's points, the estimators' CPU references beside this file). Valid for projections
 * whose w row is (0, 0, m23, m33): perspective and orthographic. `m` is column-major.
 */
export type Vec3 = [number, number, number];

/** Texture coordinate and clip w of view-space point S (clip = M (S, 1)). */
export function toTexture(m: ArrayLike<number>, S: readonly [number, number, number]): { st: [number, number]; w: number } {
  const x = m[0]! * S[0] + m[4]! * S[1] + m[8]! * S[2] + m[12]!;
  const y = m[1]! * S[0] + m[5]! * S[1] + m[9]! * S[2] + m[13]!;
  const w = m[3]! * S[0] + m[7]! * S[1] + m[11]! * S[2] + m[15]!;
  return { st: [(x / w) * 0.5 + 0.5, (y / w) * 0.5 + 0.5], w };
}

/** The view-space position whose projection is texture coordinate st, at view depth z. */
export function viewPosition(m: ArrayLike<number>, st: readonly [number, number], z: number): Vec3 {
  const w = m[11]! * z + m[15]!;
  const ndcX = st[0] * 2 - 1;
  const ndcY = st[1] * 2 - 1;
  return [(ndcX * w - m[8]! * z - m[12]!) / m[0]!, (ndcY * w - m[9]! * z - m[13]!) / m[5]!, z];
}
