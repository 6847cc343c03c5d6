/**
 * src/math.ts against gl-matrix, whose conventions it keeps: random matrices (general, rigid,
 * projective), aliased outputs, singular inputs.
 */
import { mat3, mat4, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { mat3FromMat4, mat3NormalFromMat4, mat3Transpose, mat4Clone, mat4Copy, mat4Create, mat4Determinant, mat4ExactEquals, mat4Invert, mat4Multiply, vec3Normalize, vec3TransformMat3 } from '../../src/math.js';
import { createRandom } from '../../src/sampling/prng.js';

const random = createRandom(7);
const general = () => mat4.fromValues(...(Array.from({ length: 16 }, () => random() * 4 - 2) as Parameters<typeof mat4.fromValues>));
const rigid = () => mat4.lookAt(mat4.create(), [random() * 10, random() * 10, random() * 10], [random(), random(), random()], [0, 1, 0]);
const perspective = () => mat4.perspective(mat4.create(), 0.5 + random(), 0.5 + random(), 0.1, 100);
const close = (a: ArrayLike<number>, b: ArrayLike<number>, tolerance = 1e-5) => {
  expect(a.length).toBe(b.length);
  const scale = Math.max(1, ...Array.from(b, Math.abs));
  for (let i = 0; i < a.length; i++) expect(Math.abs(a[i]! - b[i]!), `element ${i}`).toBeLessThan(tolerance * scale);
};

describe('the AO path\'s matrix operations (src/math.ts)', () => {
  it('multiply, invert and the determinant agree with gl-matrix on general, rigid and projective matrices', () => {
    for (let k = 0; k < 200; k++) {
      const a = [general, rigid, perspective][k % 3]!();
      const b = [general, rigid, perspective][(k + 1) % 3]!();
      close(mat4Multiply(mat4Create(), a, b), mat4.multiply(mat4.create(), a, b));
      expect(mat4Determinant(a)).toBeCloseTo(mat4.determinant(a), 4);
      close(mat4Invert(mat4Create(), a)!, mat4.invert(mat4.create(), a)!, 1e-4);
      // The inverse is an inverse.
      close(mat4Multiply(mat4Create(), a, mat4Invert(mat4Create(), a)!), mat4.create(), 1e-4);
    }
  });

  it('write into an output that is one of the inputs', () => {
    const a = general();
    const b = general();
    const expected = mat4.multiply(mat4.create(), a, b);
    close(mat4Multiply(mat4Clone(a), mat4Clone(a), b), expected);
    const left = mat4Clone(a);
    close(mat4Multiply(left, left, b), expected);
    const right = mat4Clone(b);
    close(mat4Multiply(right, a, right), expected);
    const self = mat4Clone(a);
    close(mat4Invert(self, self)!, mat4.invert(mat4.create(), a)!, 1e-4);
  });

  it('answer null for a singular matrix and leave the output as it was', () => {
    const singular = mat4.fromValues(1, 2, 3, 4, 2, 4, 6, 8, 0, 1, 0, 1, 3, 1, 4, 1);
    const out = mat4Create();
    expect(mat4Invert(out, singular)).toBeNull();
    expect(mat4ExactEquals(out, mat4.create())).toBe(true);
    expect(mat4Determinant(singular)).toBe(0);
  });

  it('copy, clone, compare, and the 3 x 3 block, its transpose and the normal matrix agree with gl-matrix', () => {
    for (let k = 0; k < 50; k++) {
      const a = k % 2 ? general() : mat4.scale(mat4.create(), rigid(), [1 + random(), 0.5 + random(), 2 * random() + 0.1]);
      const copy = mat4Copy(mat4Create(), a);
      expect(mat4ExactEquals(copy, a)).toBe(true);
      copy[7] = copy[7]! + 1;
      expect(mat4ExactEquals(copy, a)).toBe(false);
      close(mat3FromMat4(mat3.create(), a), mat3.fromMat4(mat3.create(), a));
      close(mat3Transpose(mat3.create(), mat3FromMat4(mat3.create(), a)), mat3.transpose(mat3.create(), mat3.fromMat4(mat3.create(), a)));
      // For an affine matrix (as a model-view is: gl-matrix inverts the whole 4 x 4, which agrees only there).
      const affine = mat4Clone(a);
      [affine[3], affine[7], affine[11], affine[15]] = [0, 0, 0, 1];
      close(mat3NormalFromMat4(mat3.create(), affine)!, mat3.normalFromMat4(mat3.create(), affine)!, 1e-4);
      const v = vec3.fromValues(random() - 0.5, random() - 0.5, random() - 0.5);
      const m = mat3.fromMat4(mat3.create(), a);
      close(vec3TransformMat3(vec3.create(), v, m), vec3.transformMat3(vec3.create(), v, m));
      close(vec3Normalize(vec3.create(), v), vec3.normalize(vec3.create(), v));
    }
    expect(Array.from(vec3Normalize(vec3.create(), [0, 0, 0]))).toEqual([0, 0, 0]);
  });
});
