/**
 * Sample kernels: N points in the tangent-space unit hemisphere around the shaded point, z along
 * the surface normal (SPEC section 2). The AO pass scales them by the world-space radius r and
 * rotates them into view space with a per-pixel TBN matrix.
 *
 * Layout handed to the GPU: RGBA per point, xyz = the point, w = the estimator weight of that
 * point relative to the uniform estimator (1 for every sampler that draws directions uniformly).
 */
import { createRandom, type Random } from './prng.js';

/** The sampling patterns this build offers. */
export type SamplerName = 'random';

/**
 * The radial scaling rule. A point's distance from the shaded point is
 * `RADIAL_MIN + (1 - RADIAL_MIN) * t^2` for t uniform in [0, 1): the t^2 puts more points near
 * the centre, where nearby occluders (creases, contact) matter most to the eye, and the floor of
 * RADIAL_MIN keeps a point off the surface it starts on. The median distance is therefore
 * RADIAL_MIN + (1 - RADIAL_MIN) / 4 = 0.325, against 0.79 for points uniform in the volume.
 */
export const RADIAL_MIN = 0.1;

/** Distance from the centre for a point whose radial variate is t in [0, 1). */
export function radialScale(t: number): number {
  return RADIAL_MIN + (1 - RADIAL_MIN) * t * t;
}

/**
 * A direction uniform over the upper unit hemisphere (z >= 0): the thesis' construction, a point
 * in the box x, y in [-1, 1], z in [0, 1], kept only inside the unit ball so that its direction
 * is uniform (the box corners would bias directions towards the diagonals), then normalised.
 */
export function uniformHemisphereDirection(random: Random): [number, number, number] {
  for (;;) {
    const x = random() * 2 - 1;
    const y = random() * 2 - 1;
    const z = random();
    const lengthSquared = x * x + y * y + z * z;
    if (lengthSquared > 1e-6 && lengthSquared <= 1) {
      const inv = 1 / Math.sqrt(lengthSquared);
      return [x * inv, y * inv, z * inv];
    }
  }
}

/**
 * The original Alchemy choice: N independent points, uniform directions, radial variate
 * independent and uniform (then scaled by {@link radialScale}).
 */
function randomKernel(n: number, random: Random): Float32Array {
  const out = new Float32Array(n * 4);
  for (let i = 0; i < n; i++) {
    const [x, y, z] = uniformHemisphereDirection(random);
    const s = radialScale(random());
    out.set([x * s, y * s, z * s, 1], i * 4);
  }
  return out;
}

/**
 * Builds the kernel of `n` points for `sampler`, fixed by `seed`.
 * @returns RGBA floats, 4 per point (xyz point, w weight), ready for an RGBA32F n x 1 texture.
 */
export function createKernel(sampler: SamplerName, n: number, seed: number): Float32Array {
  if (!Number.isInteger(n) || n < 1) throw new RangeError(`createKernel: n must be a positive integer, got ${n}`);
  const random = createRandom(seed);
  switch (sampler) {
    case 'random':
      return randomKernel(n, random);
    default:
      throw new RangeError(`createKernel: unknown sampler '${String(sampler)}'`);
  }
}
