/**
 * What the kernel estimators' references (Alchemy, Crytek) share at a pixel, as
 * shaders/chunks/kernel.glsl places the samples: the noise tile's rotation, the tangent basis it
 * turns (Gram-Schmidt from n and the noise vector), and each kernel point as a view-space sample S
 * on the camera-facing disk or in the normal-oriented hemisphere, with the G-buffer texel Q it
 * falls in. Samples off screen, behind the camera or on background add nothing.
 */
import { toTexture, type Vec3 } from '../projection.js';
import { cross, dot, EDGE, normalize, sub, type PixelContext } from '../reference.js';

export interface KernelSample {
  /** The sample's view-space position. */
  S: Vec3;
  /** The kernel point's weight (1 on the screen-space disk). */
  weight: number;
  /** The texel it falls in, and the view z stored there. */
  qx: number;
  qy: number;
  zq: number;
}

/**
 * Visits the pixel's kernel samples in order; 'ambiguous' when one falls within a hair of a texel
 * edge, or when `visit` says so.
 */
export function forEachKernelSample(
  { g, s, p, x, y, P, n }: PixelContext,
  onScreenDisk: boolean,
  visit: (sample: KernelSample) => 'ambiguous' | void,
): 'ambiguous' | void {
  const { width, height, projection: m } = g;
  const noiseAt = ((y % s.noiseSize) * s.noiseSize + (x % s.noiseSize)) * 2;
  const rotation = [s.noise[noiseAt]!, s.noise[noiseAt + 1]!] as const;
  let t = sub([rotation[0], rotation[1], 0], n.map((c) => c * dot([rotation[0], rotation[1], 0], n)) as Vec3);
  if (dot(t, t) < 1e-6) t = Math.abs(n[0]) < 0.9 ? sub([1, 0, 0], n.map((c) => c * n[0]) as Vec3) : sub([0, 1, 0], n.map((c) => c * n[1]) as Vec3);
  t = normalize(t);
  const b = cross(n, t);
  for (let i = 0; i < p.samples; i++) {
    const k = [s.kernel[i * 4]!, s.kernel[i * 4 + 1]!, s.kernel[i * 4 + 2]!, s.kernel[i * 4 + 3]!] as const;
    const offset: Vec3 = onScreenDisk
      ? [p.radius * (rotation[0] * k[0] - rotation[1] * k[1]), p.radius * (rotation[1] * k[0] + rotation[0] * k[1]), 0]
      : ([0, 1, 2].map((c) => p.radius * (t[c]! * k[0] + b[c]! * k[1] + n[c]! * k[2])) as Vec3);
    const S: Vec3 = [P[0] + offset[0], P[1] + offset[1], P[2] + offset[2]];
    const { st, w } = toTexture(m, S);
    const texel = [st[0] * width, st[1] * height];
    if (texel.some((c) => Math.abs(c - Math.round(c)) < EDGE)) return 'ambiguous';
    if (!(w > 0) || st[0] < 0 || st[1] < 0 || st[0] >= 1 || st[1] >= 1) continue;
    const qx = Math.floor(texel[0]!);
    const qy = Math.floor(texel[1]!);
    const zq = g.depth[qy * width + qx]!;
    if (zq >= 0) continue;
    if (visit({ S, weight: onScreenDisk ? 1 : k[3], qx, qy, zq }) === 'ambiguous') return 'ambiguous';
  }
}

/** The unit the kernel estimators' lengths are in: r relative to r, else 1 scene unit. */
export const unitOf = (p: PixelContext['p']) => (p.relativeToRadius ? p.radius : 1);
