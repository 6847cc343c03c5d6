/**
 * The few matrix and vector operations the AO path runs each frame, in gl-matrix's conventions
 * (column-major Float32Array, `out` first, `out` may alias an input) so that gl-matrix values pass
 * straight in. The package's types stay gl-matrix's; its code does not import gl-matrix: esbuild
 * keeps the whole of a namespace object (`mat4`, `mat3`) that code reads a member of, so an app
 * bundled with it paid for every gl-matrix function (Rollup, and so Vite, shakes them). Nothing
 * here allocates: the passes call these every frame. tests/unit/math.test.ts holds each to
 * gl-matrix's.
 */
import type { mat3, mat4, ReadonlyMat4, vec3 } from 'gl-matrix';

/** A new identity 4 x 4 matrix. */
export function mat4Create(): mat4 {
  const out = new Float32Array(16);
  out[0] = out[5] = out[10] = out[15] = 1;
  return out;
}

/** A new 3 x 3 identity matrix. */
export function mat3Create(): mat3 {
  const out = new Float32Array(9);
  out[0] = out[4] = out[8] = 1;
  return out;
}

/** out = a, element by element. */
export function mat4Copy(out: mat4, a: ReadonlyMat4): mat4 {
  for (let i = 0; i < 16; i++) out[i] = a[i]!;
  return out;
}

/** A new matrix equal to a. */
export const mat4Clone = (a: ReadonlyMat4): mat4 => mat4Copy(new Float32Array(16), a);

/** Whether a and b hold the same 16 numbers, exactly. */
export function mat4ExactEquals(a: ReadonlyMat4, b: ReadonlyMat4): boolean {
  for (let i = 0; i < 16; i++) if (a[i] !== b[i]) return false;
  return true;
}

/** The product's 16 numbers before they are written: out may be a or b, and a frame allocates nothing. */
const product = new Float64Array(16);

/** out = a b (column-major: b applied first). */
export function mat4Multiply(out: mat4, a: ReadonlyMat4, b: ReadonlyMat4): mat4 {
  for (let c = 0; c < 4; c++) {
    for (let r = 0; r < 4; r++) product[c * 4 + r] = a[r]! * b[c * 4]! + a[4 + r]! * b[c * 4 + 1]! + a[8 + r]! * b[c * 4 + 2]! + a[12 + r]! * b[c * 4 + 3]!;
  }
  for (let i = 0; i < 16; i++) out[i] = product[i]!;
  return out;
}

/**
 * The twelve 2 x 2 minors of a's first two columns (0-5) and last two (6-11), rows (0,1), (0,2),
 * (0,3), (1,2), (1,3), (2,3) (element r of column c is a[4 c + r]), that the Laplace expansion by
 * complementary minors builds det a and a^-1 from; written into `minor`.
 */
const minor = new Float64Array(12);
function minorsOf(a: ReadonlyMat4): Float64Array {
  let k = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = i + 1; j < 4; j++, k++) {
      minor[k] = a[i]! * a[4 + j]! - a[j]! * a[4 + i]!;
      minor[6 + k] = a[8 + i]! * a[12 + j]! - a[8 + j]! * a[12 + i]!;
    }
  }
  return minor;
}

/** det a from its minors. */
const determinantOf = (m: Float64Array) => m[0]! * m[11]! - m[1]! * m[10]! + m[2]! * m[9]! + m[3]! * m[8]! - m[4]! * m[7]! + m[5]! * m[6]!;

/** det a. */
export const mat4Determinant = (a: ReadonlyMat4): number => determinantOf(minorsOf(a));

/** The inverse's 16 numbers before they are written: out may be a. */
const inverse = new Float64Array(16);

/** out = a^-1, or null (out untouched) where a is singular. */
export function mat4Invert(out: mat4, a: ReadonlyMat4): mat4 | null {
  const m = minorsOf(a);
  const det = determinantOf(m);
  if (!det) return null;
  const d = 1 / det;
  // Each entry of the adjugate: three elements of a, each times a complementary minor.
  inverse[0] = a[5]! * m[11]! - a[6]! * m[10]! + a[7]! * m[9]!;
  inverse[1] = a[2]! * m[10]! - a[1]! * m[11]! - a[3]! * m[9]!;
  inverse[2] = a[13]! * m[5]! - a[14]! * m[4]! + a[15]! * m[3]!;
  inverse[3] = a[10]! * m[4]! - a[9]! * m[5]! - a[11]! * m[3]!;
  inverse[4] = a[6]! * m[8]! - a[4]! * m[11]! - a[7]! * m[7]!;
  inverse[5] = a[0]! * m[11]! - a[2]! * m[8]! + a[3]! * m[7]!;
  inverse[6] = a[14]! * m[2]! - a[12]! * m[5]! - a[15]! * m[1]!;
  inverse[7] = a[8]! * m[5]! - a[10]! * m[2]! + a[11]! * m[1]!;
  inverse[8] = a[4]! * m[10]! - a[5]! * m[8]! + a[7]! * m[6]!;
  inverse[9] = a[1]! * m[8]! - a[0]! * m[10]! - a[3]! * m[6]!;
  inverse[10] = a[12]! * m[4]! - a[13]! * m[2]! + a[15]! * m[0]!;
  inverse[11] = a[9]! * m[2]! - a[8]! * m[4]! - a[11]! * m[0]!;
  inverse[12] = a[5]! * m[7]! - a[4]! * m[9]! - a[6]! * m[6]!;
  inverse[13] = a[0]! * m[9]! - a[1]! * m[7]! + a[2]! * m[6]!;
  inverse[14] = a[13]! * m[1]! - a[12]! * m[3]! - a[14]! * m[0]!;
  inverse[15] = a[8]! * m[3]! - a[9]! * m[1]! + a[10]! * m[0]!;
  for (let i = 0; i < 16; i++) out[i] = inverse[i]! * d;
  return out;
}

/** out = the upper-left 3 x 3 of a. */
export function mat3FromMat4(out: mat3, a: ReadonlyMat4): mat3 {
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) out[c * 3 + r] = a[c * 4 + r]!;
  return out;
}

/** out = a^T (3 x 3, in place when out is a). */
export function mat3Transpose(out: mat3, a: mat3): mat3 {
  const a1 = a[1]!;
  const a2 = a[2]!;
  const a5 = a[5]!;
  out[0] = a[0]!;
  out[4] = a[4]!;
  out[8] = a[8]!;
  out[1] = a[3]!;
  out[3] = a1;
  out[2] = a[6]!;
  out[6] = a2;
  out[5] = a[7]!;
  out[7] = a5;
  return out;
}

/**
 * out = the normal matrix of a: the inverse transpose of its upper-left 3 x 3, which carries
 * normals so that they stay normal to surfaces a scales or shears; null (out untouched) where
 * that block is singular.
 */
export function mat3NormalFromMat4(out: mat3, a: ReadonlyMat4): mat3 | null {
  const a00 = a[0]!,
    a01 = a[1]!,
    a02 = a[2]!;
  const a10 = a[4]!,
    a11 = a[5]!,
    a12 = a[6]!;
  const a20 = a[8]!,
    a21 = a[9]!,
    a22 = a[10]!;
  // The inverse transpose is the cofactor matrix over the determinant.
  const c00 = a11 * a22 - a12 * a21;
  const c01 = a12 * a20 - a10 * a22;
  const c02 = a10 * a21 - a11 * a20;
  const det = a00 * c00 + a01 * c01 + a02 * c02;
  if (!det) return null;
  const d = 1 / det;
  out[0] = c00 * d;
  out[1] = c01 * d;
  out[2] = c02 * d;
  out[3] = (a02 * a21 - a01 * a22) * d;
  out[4] = (a00 * a22 - a02 * a20) * d;
  out[5] = (a01 * a20 - a00 * a21) * d;
  out[6] = (a01 * a12 - a02 * a11) * d;
  out[7] = (a02 * a10 - a00 * a12) * d;
  out[8] = (a00 * a11 - a01 * a10) * d;
  return out;
}

/** out = m v (3 x 3, column-major). */
export function vec3TransformMat3(out: vec3, v: Readonly<vec3>, m: mat3): vec3 {
  const x = v[0]!;
  const y = v[1]!;
  const z = v[2]!;
  out[0] = m[0]! * x + m[3]! * y + m[6]! * z;
  out[1] = m[1]! * x + m[4]! * y + m[7]! * z;
  out[2] = m[2]! * x + m[5]! * y + m[8]! * z;
  return out;
}

/** out = v / |v| (zero stays zero). */
export function vec3Normalize(out: vec3, v: Readonly<vec3>): vec3 {
  const length = Math.hypot(v[0]!, v[1]!, v[2]!);
  const s = length > 0 ? 1 / length : 0;
  out[0] = v[0]! * s;
  out[1] = v[1]! * s;
  out[2] = v[2]! * s;
  return out;
}
