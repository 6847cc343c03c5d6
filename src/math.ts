/**
 * The few matrix and vector operations the AO path runs each frame, in gl-matrix's conventions
 * (column-major Float32Array, `out` first, `out` may alias an input) so that gl-matrix values pass
 * straight in. The package's types stay gl-matrix's; its code does not import gl-matrix, whose
 * namespace objects (`mat4`, `mat3`) bundlers cannot shake, so an app that never touches a matrix
 * paid for every gl-matrix function. tests/unit/math.test.ts holds each to gl-matrix's.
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
 * The twelve 2 x 2 minors of a's first two and last two columns (element k of column c is
 * a[4 c + k]) that the Laplace expansion by complementary minors builds det a and a^-1 from.
 */
const minor = new Float64Array(12);
function minorsOf(a: ReadonlyMat4): Float64Array {
  const pairs = [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]] as const;
  for (const [k, [i, j]] of pairs.entries()) {
    minor[k] = a[i]! * a[4 + j]! - a[j]! * a[4 + i]!;
    minor[6 + k] = a[8 + i]! * a[12 + j]! - a[8 + j]! * a[12 + i]!;
  }
  return minor;
}

/** det a. */
export function mat4Determinant(a: ReadonlyMat4): number {
  const m = minorsOf(a);
  return m[0]! * m[11]! - m[1]! * m[10]! + m[2]! * m[9]! + m[3]! * m[8]! - m[4]! * m[7]! + m[5]! * m[6]!;
}

/** out = a^-1, or null (out untouched) where a is singular. */
export function mat4Invert(out: mat4, a: ReadonlyMat4): mat4 | null {
  const m = minorsOf(a);
  const det = m[0]! * m[11]! - m[1]! * m[10]! + m[2]! * m[9]! + m[3]! * m[8]! - m[4]! * m[7]! + m[5]! * m[6]!;
  if (!det) return null;
  const d = 1 / det;
  const [b0, b1, b2, b3, b4, b5, b6, b7, b8, b9, b10, b11] = [m[0]!, m[1]!, m[2]!, m[3]!, m[4]!, m[5]!, m[6]!, m[7]!, m[8]!, m[9]!, m[10]!, m[11]!];
  // Each entry of the adjugate is a column's element times a complementary minor, summed.
  const e = (i: number) => a[i]!;
  const r0 = (e(5) * b11 - e(6) * b10 + e(7) * b9) * d;
  const r1 = (e(2) * b10 - e(1) * b11 - e(3) * b9) * d;
  const r2 = (e(13) * b5 - e(14) * b4 + e(15) * b3) * d;
  const r3 = (e(10) * b4 - e(9) * b5 - e(11) * b3) * d;
  const r4 = (e(6) * b8 - e(4) * b11 - e(7) * b7) * d;
  const r5 = (e(0) * b11 - e(2) * b8 + e(3) * b7) * d;
  const r6 = (e(14) * b2 - e(12) * b5 - e(15) * b1) * d;
  const r7 = (e(8) * b5 - e(10) * b2 + e(11) * b1) * d;
  const r8 = (e(4) * b10 - e(5) * b8 + e(7) * b6) * d;
  const r9 = (e(1) * b8 - e(0) * b10 - e(3) * b6) * d;
  const r10 = (e(12) * b4 - e(13) * b2 + e(15) * b0) * d;
  const r11 = (e(9) * b2 - e(8) * b4 - e(11) * b0) * d;
  const r12 = (e(5) * b7 - e(4) * b9 - e(6) * b6) * d;
  const r13 = (e(0) * b9 - e(1) * b7 + e(2) * b6) * d;
  const r14 = (e(13) * b1 - e(12) * b3 - e(14) * b0) * d;
  const r15 = (e(8) * b3 - e(9) * b1 + e(10) * b0) * d;
  out[0] = r0; out[1] = r1; out[2] = r2; out[3] = r3; out[4] = r4; out[5] = r5; out[6] = r6; out[7] = r7;
  out[8] = r8; out[9] = r9; out[10] = r10; out[11] = r11; out[12] = r12; out[13] = r13; out[14] = r14; out[15] = r15;
  return out;
}

/** out = the upper-left 3 x 3 of a. */
export function mat3FromMat4(out: mat3, a: ReadonlyMat4): mat3 {
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) out[c * 3 + r] = a[c * 4 + r]!;
  return out;
}

/** out = a^T (3 x 3, in place when out is a). */
export function mat3Transpose(out: mat3, a: mat3): mat3 {
  const [a1, a2, a3, a5, a6, a7] = [a[1]!, a[2]!, a[3]!, a[5]!, a[6]!, a[7]!];
  out[0] = a[0]!; out[4] = a[4]!; out[8] = a[8]!;
  out[1] = a3; out[3] = a1;
  out[2] = a6; out[6] = a2;
  out[5] = a7; out[7] = a5;
  return out;
}

/**
 * out = the normal matrix of a: the inverse transpose of its upper-left 3 x 3, which carries
 * normals so that they stay normal to surfaces a scaled or sheared; the upper-left 3 x 3 of out
 * unchanged (and false) where that block is singular.
 */
export function mat3NormalFromMat4(out: mat3, a: ReadonlyMat4): mat3 | null {
  const [a00, a01, a02, a10, a11, a12, a20, a21, a22] = [a[0]!, a[1]!, a[2]!, a[4]!, a[5]!, a[6]!, a[8]!, a[9]!, a[10]!];
  // Cofactors of the 3 x 3: the inverse transpose is the cofactor matrix over the determinant.
  const c00 = a11 * a22 - a12 * a21;
  const c01 = a12 * a20 - a10 * a22;
  const c02 = a10 * a21 - a11 * a20;
  const det = a00 * c00 + a01 * c01 + a02 * c02;
  if (!det) return null;
  const d = 1 / det;
  out[0] = c00 * d;
  out[1] = (a02 * a21 - a01 * a22) * d;
  out[2] = (a01 * a12 - a02 * a11) * d;
  out[3] = c01 * d;
  out[4] = (a00 * a22 - a02 * a20) * d;
  out[5] = (a02 * a10 - a00 * a12) * d;
  out[6] = c02 * d;
  out[7] = (a01 * a20 - a00 * a21) * d;
  out[8] = (a00 * a11 - a01 * a10) * d;
  return mat3Transpose(out, out);
}

/** out = m v (3 x 3, column-major). */
export function vec3TransformMat3(out: vec3, v: Readonly<vec3>, m: mat3): vec3 {
  const [x, y, z] = [v[0]!, v[1]!, v[2]!];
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
