/**
 * What the estimators' CPU references share (each technique's reference.ts): an independent
 * reading of the formulas in double precision, from a G-buffer the GPU wrote, the kernel and the
 * noise tile, to check the shaders against (tests/browser/estimators.test.ts). It shares no code
 * with the shaders' projection constants: it projects with the matrix itself (projection.ts).
 * Never imported by the package's entries.
 *
 * A sample that lands within a hair of a texel edge, or a test within a hair of its threshold, can
 * go either way in single precision: the pixel is then 'ambiguous' instead of scored, so a
 * comparison never rests on rounding.
 */
import type { Params } from '../params.js';
import type { ScreenTechnique } from './names.js';
import type { Vec3 } from './projection.js';

export interface GBuffer {
  width: number;
  height: number;
  /** View z per pixel (rows bottom-up, GL order), 0 = background. */
  depth: ArrayLike<number>;
  /** View-space unit normal, 3 per pixel, same order. */
  normal: ArrayLike<number>;
  /** Column-major 4 x 4 projection. */
  projection: ArrayLike<number>;
}

/** The settings the references read: the schema's, with the technique a plain name. */
export type EstimatorSettings = Pick<
  Params,
  | 'sampleSpace'
  | 'samples'
  | 'radius'
  | 'relativeToRadius'
  | 'bias'
  | 'intensity'
  | 'contrast'
  | 'epsilon'
  | 'crytekBias'
  | 'crytekPower'
  | 'range'
  | 'slices'
  | 'depthMips'
  | 'thinOccluder'
  | 'gtaoThinCompensation'
  | 'gtaoPower'
  | 'gtaoThickness'
  | 'reach'
  | 'thickness'
> & { technique: ScreenTechnique };

/** xyz and w per kernel point (N x 4), and (cos, sin) per noise texel (4 x 4 x 2, row-major). */
export interface Samples {
  kernel: ArrayLike<number>;
  noise: ArrayLike<number>;
  noiseSize: number;
}

/** One foreground pixel as every reference starts from it. */
export interface PixelContext {
  g: GBuffer;
  s: Samples;
  p: EstimatorSettings;
  x: number;
  y: number;
  /** View z of the pixel. */
  z: number;
  /** Its view-space position and unit normal. */
  P: Vec3;
  n: Vec3;
}

/**
 * A technique's CPU reference: the obscurance at one pixel (or 'ambiguous'), and the changes to
 * the formula the estimator test must see fail (a sign, a factor, an exponent), for settings `p`.
 */
export interface TechniqueReference {
  evaluate(pixel: PixelContext): number | 'ambiguous';
  mutations(p: EstimatorSettings): [string, Partial<EstimatorSettings>][];
}

export const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const normalize = (a: Vec3): Vec3 => {
  const l = Math.hypot(...a);
  return [a[0] / l, a[1] / l, a[2] / l];
};
export const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/** How close (in texels) to a texel edge a sample may fall before its texel is uncertain: float32 texture coordinates at these sizes are good to about 2e-5 texels. */
export const EDGE = 1e-4;

/** The range weight g(d) (schema.range): 1 up to 3/4 R r, falling linearly to 0 at R r (none when R = 0). */
export const rangeWeight = (p: EstimatorSettings, d: number) => (p.range === 0 ? 1 : Math.min(1, Math.max(0, 4 - (4 * d) / (p.range * p.radius))));

/** The texel texture coordinate st falls in, or 'ambiguous' within a hair of an edge, or undefined off the target. */
export function texelOf(st: readonly number[], width: number, height: number): [number, number] | 'ambiguous' | undefined {
  const texel = [st[0]! * width, st[1]! * height];
  if (texel.some((c) => Math.abs(c - Math.round(c)) < EDGE)) return 'ambiguous';
  if (st[0]! < 0 || st[1]! < 0 || st[0]! >= 1 || st[1]! >= 1) return undefined;
  return [Math.floor(texel[0]!), Math.floor(texel[1]!)];
}
