/**
 * What the slice estimators' references (GTAO, bitmask) share at a pixel, as shaders/chunks/slice.glsl
 * does it: slice i at azimuth pi (i + u) / S about V, marched along its screen direction, steps at
 * ((j + u') / M)^2 of the march's reach m r projected, u and u' strata of the 4 x 4 Bayer matrix.
 */
import { cross, dot, normalize, sub, texelOf, type EstimatorSettings, type PixelContext } from '../reference.js';
import { toTexture, viewPosition, type Vec3 } from '../projection.js';
import { DEPTH_MIP_OFFSET, depthMipLevel, depthMipSizes, sliceLayout } from './layout.js';

const BAYER = [0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5];

/** One slice of pixel (x, y): its screen direction d, |n_p| and gamma (shaders/chunks/slice.glsl). */
export interface SliceGeometry {
  d: readonly [number, number];
  npLength: number;
  gamma: number;
  cosGamma: number;
  /** The tangent plane's line in the slice on T's side: n_p turned by pi/2 towards T. */
  tangent: Vec3;
}

/** What the slice estimators (GTAO, bitmask) share at pixel (x, y): the strata, the layout and each slice's geometry, the march reaching m r on screen (schema.reach). */
export function slicesOf({ g, p, x, y, P, n }: PixelContext) {
  const { width, projection: m } = g;
  const ortho = m[11] === 0;
  const V = ortho ? ([0, 0, 1] as Vec3) : normalize([-P[0], -P[1], -P[2]]);
  const w = m[11]! * P[2] + m[15]!;
  const radiusPixels = ((p.reach * p.radius * m[0]!) / 2 / w) * width;
  const e1 = normalize(cross([0, 1, 0], V));
  const e2 = cross(V, e1);
  const b = BAYER[(y & 3) * 4 + (x & 3)]!;
  const strata = { u: (b + 0.5) / 16, uStep: (((7 * b) & 15) + 0.5) / 16, uThird: (((11 * b + 5) & 15) + 0.5) / 16 };
  const { steps } = sliceLayout(p);
  const slice = (i: number): SliceGeometry => {
    const phi = (Math.PI * (i + strata.u)) / p.slices;
    const T: Vec3 = [0, 1, 2].map((c) => Math.cos(phi) * e1[c]! + Math.sin(phi) * e2[c]!) as Vec3;
    // The screen direction of P + e T, from the projection matrix itself (harness/projection.ts).
    // A step small against P (the projection bends at second order), large against rounding.
    const e = 1e-7 * (1 + Math.hypot(...P));
    const ahead = toTexture(m, [P[0] + e * T[0], P[1] + e * T[1], P[2] + e * T[2]]).st;
    const here = toTexture(m, P).st;
    const screen = [(ahead[0] - here[0]) * width, (ahead[1] - here[1]) * g.height];
    const length = Math.hypot(screen[0]!, screen[1]!);
    const axis = cross(T, V);
    const np = sub(n, axis.map((c) => c * dot(n, axis)) as Vec3);
    const npLength = Math.hypot(...np);
    const cosGamma = Math.min(1, Math.max(-1, dot(np, V) / npLength));
    const gamma = (dot(np, T) < 0 ? -1 : 1) * Math.acos(cosGamma);
    const tangent = [0, 1, 2].map((c) => cosGamma * T[c]! - Math.sin(gamma) * V[c]!) as Vec3;
    return { d: [screen[0]! / length, screen[1]! / length], npLength, cosGamma, gamma, tangent };
  };
  /** The sample `pixels` along side `sign` of the slice: its view position, or 'ambiguous', or undefined off screen or on background. */
  const sample = (s: SliceGeometry, pixels: number, sign: number): Vec3 | 'ambiguous' | undefined => {
    const st = [(x + 0.5) / width + (sign * s.d[0] * pixels) / width, (y + 0.5) / g.height + (sign * s.d[1] * pixels) / g.height];
    let texel = texelOf(st, width, g.height);
    if (texel === 'ambiguous' || !texel) return texel;
    if (p.depthMips) {
      // A step length within a hair of a level's threshold reads either level in single precision.
      const exponent = Math.log2(pixels) - DEPTH_MIP_OFFSET;
      if (exponent > -0.5 && exponent < mipSizes.length - 0.5 && Math.abs(exponent - Math.round(exponent)) < 1e-4) return 'ambiguous';
      texel = mipPoint(texel, depthMipLevel(pixels, mipSizes.length - 1));
    }
    const zq = g.depth[texel[1] * width + texel[0]]!;
    if (zq >= 0) return undefined;
    return viewPosition(m, [(texel[0] + 0.5) / width, (texel[1] + 0.5) / g.height], zq);
  };
  /**
   * The G-buffer pixel level `level` of the depth MIP chain keeps for the texel `pixel` falls in
   * (shaders/depth-mips.frag.glsl): down the chain, each texel's corner of its 2x2 block on the
   * rotated grid, clamped to the level below.
   */
  const mipSizes = [{ width, height: g.height }, ...depthMipSizes(width, g.height)];
  const mipPoint = (pixel: [number, number], level: number): [number, number] => {
    const size = mipSizes[level]!;
    let t: [number, number] = [Math.min(pixel[0] >> level, size.width - 1), Math.min(pixel[1] >> level, size.height - 1)];
    for (let k = level; k > 0; k--) {
      const below = mipSizes[k - 1]!;
      t = [Math.min(2 * t[0] + ((t[1] & 1) ^ 1), below.width - 1), Math.min(2 * t[1] + ((t[0] & 1) ^ 1), below.height - 1)];
    }
    return t;
  };
  /** The step distances in pixels, nearest first. */
  const distances = Array.from({ length: steps }, (_, j) => Math.max(((j + strata.uStep) / steps) ** 2 * radiusPixels, 1));
  return { strata, slice, sample, distances, ortho };
}

/** The unit direction away from the eye through X: its view ray continued behind it (-z when orthographic; chunks/projection.glsl projection_awayFromEye). */
export const awayFromEye = (X: Vec3, ortho: boolean): Vec3 => (ortho ? [0, 0, -1] : normalize(X));

/** sin E below which a sample counts as on P's plane (chunks/slice.glsl SLICE_PLANE). */
const SLICE_PLANE = 0.01;

/**
 * The elevation E in [0, pi] of v = Q - P above P's tangent plane within slice s, from the tangent
 * line on side `side` (+1: towards T): sin E = (v . n) / (|v| |n_p|), and past the normal (v on the
 * far side of n_p from that line, an overhang) E = pi - asin; on, within a hair of, or under the plane E = 0. Returned as the shader's measure,
 * sin E or 2 - sin E (chunks/slice.glsl).
 */
export function elevationMeasure(v: Vec3, n: Vec3, s: SliceGeometry, side: number): number {
  const sinE = Math.min(Math.max(0, dot(v, n)) / Math.max(Math.hypot(...v), 1e-12) / s.npLength, 1);
  return sinE > SLICE_PLANE && side * dot(v, s.tangent) < 0 ? 2 - sinE : sinE;
}

/** E from elevationMeasure's measure m. */
export const elevationAngle = (m: number) => (m <= 1 ? Math.asin(m) : Math.PI - Math.asin(2 - m));

/** a(h): the cosine-weighted integral of a slice's arc from V to angle h (chunks/slice.glsl). */
export const arc = (h: number, s: SliceGeometry) => (s.cosGamma + 2 * h * Math.sin(s.gamma) - Math.cos(2 * h - s.gamma)) / 4;

/** With the depth MIP chain on, the formula change that reads every step at full resolution instead. */
export const withoutChain = (p: EstimatorSettings): [string, Partial<EstimatorSettings>][] =>
  p.depthMips ? [['the chain not read (every step at full resolution)', { depthMips: false }]] : [];

/** With a reach other than r, the mutation a reference must tell apart: the march reaching r. */
export const reachMutation = (p: EstimatorSettings): [string, Partial<EstimatorSettings>][] => (p.reach !== 1 ? [['the march reaching r', { reach: 1 }]] : []);
