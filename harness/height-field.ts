/**
 * What the slice estimators estimate, computed another way: rays traced against the G-buffer.
 *
 * GTAO and the visibility bitmask read nothing but one depth layer, so the best either can do is
 * the cosine-weighted visibility of the hemisphere around n against that layer,
 *
 *   A(P) = 1/pi * integral over the hemisphere of (1 - o(P, w)) (n . w) dw,
 *
 * with each visible texel a surface that occludes what lies behind it: without end for GTAO
 * (a horizon hides everything under it, so the depth buffer is a height field of infinite
 * thickness), for a slab of thickness t along the view ray for the bitmask. o is the occlusion of
 * the ray w: 0 if it escapes, else the largest weight of the visible surface points S it passes
 * behind: GTAO's range weight g(|S - P|), which its shader applies to each sample's elevation (a
 * far wall in front of the ray counts for nothing however close the ray passes behind it), and
 * for the bitmask 1 where the ray's point lies in the ball of R r it cuts its slabs to. Both
 * marches reach r at P's depth on screen and no further, and so do the rays here.
 *
 * This is no horizon and no sector: rays on a stratified cosine grid (Malley's method), each
 * marched in 3D in steps of half a pixel, a step's point projected into the G-buffer and tested
 * against the plane of the texel it lands in (its point and normal: a ray grazing a sloped plane
 * is not cut by the plane's staircase of texel depths). A point off screen or on background
 * occludes nothing, as a step there adds nothing to either estimator. Dense slices and steps must
 * converge to this (tests/browser/horizons.test.ts).
 *
 * Pure: no GL, no DOM. The G-buffer is the estimator test's (src/techniques/reference.ts).
 */
import { toTexture, viewPosition, type Vec3 } from '../src/techniques/projection.js';
import type { GBuffer } from '../src/techniques/reference.js';

export interface HeightFieldOptions {
  /** The sampling radius r, scene units: a ray is traced while its point projects within r at P's depth of P on screen. */
  radius: number;
  /** How far from P a ray's point occludes, scene units (Infinity: wherever the march reaches). */
  bound: number;
  /** How far behind a visible surface, along its view ray, it occludes; Infinity: a height field. */
  thickness: number;
  /** The occlusion by a visible surface point at distance d from P, in [0, 1]. */
  weight: (d: number) => number;
  /** Rays per pixel: the side of the stratified grid, squared. */
  raysPerSide: number;
}

/**
 * The options that GTAO's dense limit is held to: hits weighed by the range weight g (schema.range)
 * out to R r, behind a height field (thickness 0) or slabs of thickness t r (schema.gtaoThickness).
 */
export function gtaoLimit(radius: number, range: number, raysPerSide = 16, thickness = 0): HeightFieldOptions {
  return { radius, bound: Infinity, thickness: thickness > 0 ? thickness * radius : Infinity, weight: (d) => (range > 0 ? Math.min(1, Math.max(0, 4 - (4 * d) / (range * radius))) : 1), raysPerSide };
}

/** The options that the bitmask's dense limit is held to: slabs of thickness t r, hits counted within R r (r where R = 0). */
export function bitmaskLimit(radius: number, range: number, thickness: number, raysPerSide = 16): HeightFieldOptions {
  return { radius, bound: range > 0 ? range * radius : Infinity, thickness: thickness * radius, weight: () => 1, raysPerSide };
}

/** The cosine-weighted visibility at pixel (x, y) against the G-buffer as `options` reads it, or 'background'. */
export function heightFieldVisibility(g: GBuffer, x: number, y: number, options: HeightFieldOptions): number | 'background' {
  const { width, height, projection: m } = g;
  const at = y * width + x;
  const z = g.depth[at]!;
  if (z >= 0) return 'background';
  const ortho = m[11] === 0;
  const P = viewPosition(m, [(x + 0.5) / width, (y + 0.5) / height], z);
  const n: Vec3 = [g.normal[at * 3]!, g.normal[at * 3 + 1]!, g.normal[at * 3 + 2]!];
  // A tangent frame about n.
  const helper: Vec3 = Math.abs(n[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
  const t1 = unit(crossOf(helper, n));
  const t2 = crossOf(n, t1);
  // Scene units per pixel at view depth z (the projection's x scale, m00 / 2 per unit of w).
  const pixelAt = (depth: number) => (ortho ? 2 / (m[0]! * width) : (2 * Math.abs(m[11]! * depth + m[15]!)) / (m[0]! * width));
  const k = options.raysPerSide;
  let occlusion = 0;
  for (let i = 0; i < k; i++) {
    for (let j = 0; j < k; j++) {
      // Malley: a uniform point of the unit disk lifted onto the hemisphere has pdf cos / pi.
      const u1 = (i + 0.5) / k;
      const u2 = (j + 0.5) / k;
      const r = Math.sqrt(u1);
      const phi = 2 * Math.PI * u2;
      const a = r * Math.cos(phi);
      const b = r * Math.sin(phi);
      const c = Math.sqrt(Math.max(0, 1 - u1));
      const w: Vec3 = [a * t1[0] + b * t2[0] + c * n[0], a * t1[1] + b * t2[1] + c * n[1], a * t1[2] + b * t2[2] + c * n[2]];
      occlusion += rayOcclusion(g, P, w, options, pixelAt, options.radius / pixelAt(P[2]));
    }
  }
  return 1 - occlusion / (k * k);
}

/**
 * The occlusion of the ray P + d w: the largest weight of the surfaces it passes behind while it
 * projects within `reach` pixels of P and lies within the bound, or 0.
 */
function rayOcclusion(g: GBuffer, P: Vec3, w: Vec3, options: HeightFieldOptions, pixelAt: (z: number) => number, reach: number): number {
  const ortho = g.projection[11] === 0;
  const here = toTexture(g.projection, P).st;
  let occlusion = 0;
  // The first step clears P's own texel: within it the G-buffer knows only P's plane.
  let d = 0.5 * pixelAt(P[2]);
  while (d <= options.bound && occlusion < 1) {
    const X: Vec3 = [P[0] + d * w[0], P[1] + d * w[1], P[2] + d * w[2]];
    const at = toTexture(g.projection, X);
    if (at.w <= 0 || Math.hypot((at.st[0] - here[0]) * g.width, (at.st[1] - here[1]) * g.height) > reach) break;
    const hit = behindSurface(g, X, ortho);
    if (hit && hit.behind > 1e-5 * (1 + Math.abs(X[2])) && hit.behind <= options.thickness) {
      occlusion = Math.max(occlusion, options.weight(Math.hypot(hit.S[0] - P[0], hit.S[1] - P[1], hit.S[2] - P[2])));
    }
    d += 0.5 * pixelAt(Math.min(X[2], -1e-6));
  }
  return occlusion;
}

/**
 * How far behind the visible surface X lies along its view ray (negative: in front), from the
 * plane of the texel X projects into, and that texel's point S; undefined off screen, on
 * background or behind the eye.
 */
function behindSurface(g: GBuffer, X: Vec3, ortho: boolean): { behind: number; S: Vec3 } | undefined {
  const { width, height, projection: m } = g;
  const { st, w } = toTexture(m, X);
  if (w <= 0 || st[0] < 0 || st[1] < 0 || st[0] >= 1 || st[1] >= 1) return undefined;
  const tx = Math.min(width - 1, Math.floor(st[0] * width));
  const ty = Math.min(height - 1, Math.floor(st[1] * height));
  const at = ty * width + tx;
  const zs = g.depth[at]!;
  if (zs >= 0) return undefined;
  const S = viewPosition(m, [(tx + 0.5) / width, (ty + 0.5) / height], zs);
  const N: Vec3 = [g.normal[at * 3]!, g.normal[at * 3 + 1]!, g.normal[at * 3 + 2]!];
  if (ortho) {
    // Along -z: the plane's depth under X.
    if (Math.abs(N[2]) < 1e-4) return { behind: zs - X[2], S };
    return { behind: S[2] - ((X[0] - S[0]) * N[0] + (X[1] - S[1]) * N[1]) / N[2] - X[2], S };
  }
  const length = Math.hypot(...X);
  const facing = (X[0] * N[0] + X[1] * N[1] + X[2] * N[2]) / length;
  // A plane seen exactly edge-on has no depth along the ray: its texel's point then stands in. A
  // plane seen at a grazing angle still does, where its texel centres step far in depth.
  if (Math.abs(facing) < 1e-4) return { behind: length - Math.hypot(...S), S };
  // X = lambda X on the plane: lambda = (S . N) / (X . N).
  const lambda = (S[0] * N[0] + S[1] * N[1] + S[2] * N[2]) / (facing * length);
  return { behind: length * (1 - lambda), S };
}

const crossOf = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a: Vec3): Vec3 => {
  const l = Math.hypot(...a);
  return [a[0] / l, a[1] / l, a[2] / l];
};
