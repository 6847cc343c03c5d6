/**
 * The AO estimators of SPEC sections 3 and 4, evaluated on the CPU in double precision from a
 * G-buffer the GPU wrote, the kernel and the noise tile: an independent reading of the formulas,
 * to check the shaders against. It shares no code with the shaders' projection constants: it
 * projects with the matrix itself (harness/projection.ts).
 *
 *   Alchemy:  A = max(0, 1 - (2 sigma / N) sum_i w_i max(0, v_i . n + z_P beta) / (v_i . v_i + eps))^k
 *   Crytek:   A = clamp(1 - (1 / N) sum_i w_i [z(Q_i) >= z(S_i) + bias] smoothstep(0, 1, r / |z_P - z(Q_i)|), 0, 1)^p
 *
 * with v_i = Q_i - P, Q_i the G-buffer position at the texel sample i falls in, and samples off
 * screen, behind the camera or on background adding nothing. With `relativeToRadius`, sigma,
 * epsilon and the Crytek bias are multiples of r, r^2 and r.
 *
 * A sample that lands within a hair of a texel edge, or a Crytek sample within a hair of its
 * depth test's threshold, can go either way in single precision: the pixel is then reported as
 * ambiguous instead of scored, so a comparison never rests on rounding.
 */
import { toTexture, viewPosition, type Vec3 } from './projection.js';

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

export interface EstimatorSettings {
  technique: 'alchemy' | 'crytek';
  sampleSpace: 'screen' | 'hemisphere';
  samples: number;
  radius: number;
  relativeToRadius: boolean;
  bias: number;
  intensity: number;
  contrast: number;
  epsilon: number;
  crytekBias: number;
  crytekPower: number;
}

/** xyz and w per kernel point (N x 4), and (cos, sin) per noise texel (4 x 4 x 2, row-major). */
export interface Samples {
  kernel: ArrayLike<number>;
  noise: ArrayLike<number>;
  noiseSize: number;
}


const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const normalize = (a: Vec3): Vec3 => {
  const l = Math.hypot(...a);
  return [a[0] / l, a[1] / l, a[2] / l];
};
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/** How close (in texels) to a texel edge a sample may fall before its texel is uncertain: float32 texture coordinates at these sizes are good to about 2e-5 texels. */
const EDGE = 1e-4;

/** Obscurance at pixel (x, y), or 'ambiguous' when a sample's texel or test rests on rounding, or 'background'. */
export function evaluate(g: GBuffer, s: Samples, p: EstimatorSettings, x: number, y: number): number | 'ambiguous' | 'background' {
  const { width, height, projection: m } = g;
  const at = (px: number, py: number) => py * width + px;
  const z = g.depth[at(x, y)]!;
  if (z >= 0) return 'background';
  const uv: [number, number] = [(x + 0.5) / width, (y + 0.5) / height];
  const P = viewPosition(m, uv, z);
  const n: Vec3 = [g.normal[at(x, y) * 3]!, g.normal[at(x, y) * 3 + 1]!, g.normal[at(x, y) * 3 + 2]!];
  const noiseAt = ((y % s.noiseSize) * s.noiseSize + (x % s.noiseSize)) * 2;
  const rotation = [s.noise[noiseAt]!, s.noise[noiseAt + 1]!] as const;
  const unit = p.relativeToRadius ? p.radius : 1;
  // The tangent basis the hemisphere turns by: Gram-Schmidt from n and the noise vector.
  let t = sub([rotation[0], rotation[1], 0], n.map((c) => c * dot([rotation[0], rotation[1], 0], n)) as Vec3);
  if (dot(t, t) < 1e-6) t = Math.abs(n[0]) < 0.9 ? sub([1, 0, 0], n.map((c) => c * n[0]) as Vec3) : sub([0, 1, 0], n.map((c) => c * n[1]) as Vec3);
  t = normalize(t);
  const b = cross(n, t);
  let sum = 0;
  for (let i = 0; i < p.samples; i++) {
    const k = [s.kernel[i * 4]!, s.kernel[i * 4 + 1]!, s.kernel[i * 4 + 2]!, s.kernel[i * 4 + 3]!] as const;
    // Where the sample lies in view space: on the camera-facing disk, or in the hemisphere.
    const offset: Vec3 =
      p.technique === 'alchemy' && p.sampleSpace === 'screen'
        ? [p.radius * (rotation[0] * k[0] - rotation[1] * k[1]), p.radius * (rotation[1] * k[0] + rotation[0] * k[1]), 0]
        : [0, 1, 2].map((c) => p.radius * (t[c]! * k[0] + b[c]! * k[1] + n[c]! * k[2])) as Vec3;
    const S: Vec3 = [P[0] + offset[0], P[1] + offset[1], P[2] + offset[2]];
    const { st, w } = toTexture(m, S);
    const weight = p.technique === 'alchemy' && p.sampleSpace === 'screen' ? 1 : k[3];
    const texel = [st[0] * width, st[1] * height];
    if (texel.some((c) => Math.abs(c - Math.round(c)) < EDGE)) return 'ambiguous';
    if (!(w > 0) || st[0] < 0 || st[1] < 0 || st[0] >= 1 || st[1] >= 1) continue;
    const qx = Math.floor(texel[0]!);
    const qy = Math.floor(texel[1]!);
    const zq = g.depth[at(qx, qy)]!;
    if (zq >= 0) continue;
    if (p.technique === 'alchemy') {
      const v = sub(viewPosition(m, [(qx + 0.5) / width, (qy + 0.5) / height], zq), P);
      sum += (weight * Math.max(0, dot(v, n) + z * p.bias)) / (dot(v, v) + Math.max(p.epsilon * unit * unit, 1e-12));
    } else {
      const threshold = S[2] + p.crytekBias * unit;
      if (Math.abs(zq - threshold) < 1e-4 * Math.abs(z)) return 'ambiguous';
      const ratio = p.radius / Math.max(Math.abs(z - zq), 1e-6);
      const r = Math.min(1, Math.max(0, ratio));
      sum += zq >= threshold ? weight * r * r * (3 - 2 * r) : 0;
    }
  }
  if (p.technique === 'alchemy') return Math.max(0, 1 - ((2 * p.intensity * unit) / p.samples) * sum) ** p.contrast;
  return Math.min(1, Math.max(0, 1 - sum / p.samples)) ** p.crytekPower;
}
