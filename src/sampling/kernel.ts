/**
 * Sample kernels: N points in the tangent-space unit hemisphere around the shaded point, z along
 * the surface normal (Rouabeh 2018, §4.3.3, §4.4.2.2). With sampleSpace 'hemisphere' the AO pass scales them by
 * the world-space radius r and rotates them into view space with a per-pixel TBN matrix; with
 * 'screen' (Alchemy only) it takes their xy as offsets on a disk of radius r facing the camera,
 * turned by the per-pixel rotation, and ignores z and w (the disk form has no weights).
 *
 * Layout handed to the GPU: RGBA per point, xyz = the point, w = the estimator weight of that
 * point relative to the uniform estimator (1 for every sampler that draws directions uniformly).
 */
import { createRandom, type Random } from './prng.js';

/** The sampling patterns (Rouabeh 2018, §4.3.3, §4.4.2.2, plus Hammersley). */
export const SAMPLER_NAMES = ['random', 'uniform', 'stratified', 'cosine', 'hammersley'] as const;
export type SamplerName = (typeof SAMPLER_NAMES)[number];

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

/** A direction from its (cos theta, phi) coordinates. */
function direction(cosTheta: number, phi: number): [number, number, number] {
  const sinTheta = Math.sqrt(Math.max(0, 1 - cosTheta * cosTheta));
  return [sinTheta * Math.cos(phi), sinTheta * Math.sin(phi), cosTheta];
}

/**
 * The strata: the hemisphere cut into rows x cols cells of equal solid angle, rows in
 * cos(theta) (equal steps of cos(theta) are equal areas, Archimedes) and cols in phi.
 * rows is the largest divisor of n not above sqrt(n), so every n has exactly n strata
 * (a prime n gives one row of n wedges).
 */
export function strataGrid(n: number): { rows: number; cols: number } {
  let rows = Math.floor(Math.sqrt(n));
  while (n % rows !== 0) rows--;
  return { rows, cols: n / rows };
}

/** The stratum (row-major cell index) a direction falls in. */
export function stratumOf(point: readonly number[], grid: { rows: number; cols: number }): number {
  const length = Math.hypot(point[0]!, point[1]!, point[2]!);
  const cosTheta = point[2]! / length;
  const phi = (Math.atan2(point[1]!, point[0]!) + 2 * Math.PI) % (2 * Math.PI);
  const row = Math.min(grid.rows - 1, Math.floor(cosTheta * grid.rows));
  const col = Math.min(grid.cols - 1, Math.floor((phi / (2 * Math.PI)) * grid.cols));
  return row * grid.cols + col;
}

/** Van der Corput radical inverse of i in `base`: the low-discrepancy sequence in [0, 1). */
export function radicalInverse(i: number, base: number): number {
  let inverse = 0;
  let scale = 1 / base;
  for (let k = i; k > 0; k = Math.floor(k / base)) {
    inverse += (k % base) * scale;
    scale /= base;
  }
  return inverse;
}

const GOLDEN = (Math.sqrt(5) - 1) / 2;

const gcd = (a: number, b: number): number => (b === 0 ? a : gcd(b, a % b));

/**
 * A deterministic permutation of 0..n-1 that scatters neighbours: i -> i * k mod n with k the
 * integer nearest n times the golden ratio that is coprime to n.
 */
export function goldenPermutation(n: number): number[] {
  let k = Math.max(1, Math.round(n * GOLDEN));
  while (gcd(k, n) !== 1) k++;
  return Array.from({ length: n }, (_, i) => (i * k) % n);
}

function shuffled(n: number, random: Random): number[] {
  const order = Array.from({ length: n }, (_, i) => i);
  for (let i = n - 1; i > 0; i--) {
    const j = Math.floor(random() * (i + 1));
    [order[i], order[j]] = [order[j]!, order[i]!];
  }
  return order;
}

/** A point of the kernel before packing: its direction, radial variate and weight. */
interface KernelPoint {
  dir: [number, number, number];
  t: number;
  weight: number;
}

/**
 * The original Alchemy choice: N independent points, uniform directions (the thesis' box
 * construction), radial variate independent and uniform.
 */
function randomPoints(n: number, random: Random): KernelPoint[] {
  return Array.from({ length: n }, () => ({ dir: uniformHemisphereDirection(random), t: random(), weight: 1 }));
}

/**
 * A regular lattice: the centre of each stratum, and radial variates at the centres of N equal
 * radial strata, in golden-ratio order so that neighbouring cells get unlike distances. No
 * randomness at all: the seed changes nothing, and the error shows as banding instead of noise.
 */
function uniformPoints(n: number): KernelPoint[] {
  const grid = strataGrid(n);
  const radial = goldenPermutation(n);
  return Array.from({ length: n }, (_, i) => {
    const row = Math.floor(i / grid.cols);
    const col = i % grid.cols;
    return { dir: direction((row + 0.5) / grid.rows, ((col + 0.5) / grid.cols) * 2 * Math.PI), t: (radial[i]! + 0.5) / n, weight: 1 };
  });
}

/** One jittered point in each stratum; radial variates stratified too, in a shuffled order. */
function stratifiedPoints(n: number, random: Random): KernelPoint[] {
  const grid = strataGrid(n);
  const radial = shuffled(n, random);
  return Array.from({ length: n }, (_, i) => {
    const row = Math.floor(i / grid.cols);
    const col = i % grid.cols;
    const cosTheta = (row + random()) / grid.rows;
    const phi = ((col + random()) / grid.cols) * 2 * Math.PI;
    return { dir: direction(cosTheta, phi), t: (radial[i]! + random()) / n, weight: 1 };
  });
}

/** Smallest cos(theta) a cosine sample may have: keeps its weight 1 / (2 cos theta) finite. */
export const COSINE_MIN = 1e-3;

/**
 * Cosine-weighted importance sampling by Malley's method: a point uniform in the unit disk,
 * lifted onto the hemisphere, has pdf cos(theta) / pi over directions. Each point's weight is
 * the ratio of the uniform pdf 1 / (2 pi) to that pdf, w = 1 / (2 cos theta), so the weighted
 * sum has the uniform estimator's expectation (E[w] = 1). The rejection of cos(theta) below
 * COSINE_MIN drops a 1e-6 share of the disk and bounds w by 500.
 */
function cosinePoints(n: number, random: Random): KernelPoint[] {
  const out: KernelPoint[] = [];
  while (out.length < n) {
    const x = random() * 2 - 1;
    const y = random() * 2 - 1;
    const r2 = x * x + y * y;
    if (r2 >= 1) continue;
    const z = Math.sqrt(1 - r2);
    if (z < COSINE_MIN) continue;
    out.push({ dir: [x, y, z], t: random(), weight: 1 / (2 * z) });
  }
  return out;
}

/**
 * The Hammersley set: point i has cos(theta) = (i + 0.5) / N and phi = 2 pi * radicalInverse(i, 2),
 * uniform over directions with far lower discrepancy than random points; its radial variate is
 * radicalInverse(i, 3). Deterministic, like the lattice, but without its regular rows.
 */
function hammersleyPoints(n: number): KernelPoint[] {
  return Array.from({ length: n }, (_, i) => ({ dir: direction((i + 0.5) / n, radicalInverse(i, 2) * 2 * Math.PI), t: radicalInverse(i + 1, 3), weight: 1 }));
}

/** Whether a sampler's points depend on the seed (the lattice and Hammersley do not). */
export function samplerIsRandom(sampler: SamplerName): boolean {
  return sampler !== 'uniform' && sampler !== 'hammersley';
}

/**
 * Builds the kernel of `n` points for `sampler`, fixed by `seed`.
 * @returns RGBA floats, 4 per point (xyz point, w weight), ready for an RGBA32F n x 1 texture.
 */
export function createKernel(sampler: SamplerName, n: number, seed: number): Float32Array {
  if (!Number.isInteger(n) || n < 1) throw new RangeError(`createKernel: n must be a positive integer, got ${n}`);
  const random = createRandom(seed);
  let points: KernelPoint[];
  switch (sampler) {
    case 'random':
      points = randomPoints(n, random);
      break;
    case 'uniform':
      points = uniformPoints(n);
      break;
    case 'stratified':
      points = stratifiedPoints(n, random);
      break;
    case 'cosine':
      points = cosinePoints(n, random);
      break;
    case 'hammersley':
      points = hammersleyPoints(n);
      break;
    default:
      throw new RangeError(`createKernel: unknown sampler '${String(sampler)}'`);
  }
  const out = new Float32Array(n * 4);
  points.forEach(({ dir, t, weight }, i) => {
    const s = radialScale(t);
    out.set([dir[0] * s, dir[1] * s, dir[2] * s, weight], i * 4);
  });
  return out;
}
