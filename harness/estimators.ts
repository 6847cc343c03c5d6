/**
 * The AO estimators (McGuire et al., HPG 2011; Mittring 2007; Jimenez et al. 2016; Therrien et al. 2023), evaluated on the CPU in double precision from a
 * G-buffer the GPU wrote, the kernel and the noise tile: an independent reading of the formulas,
 * to check the shaders against. It shares no code with the shaders' projection constants: it
 * projects with the matrix itself (harness/projection.ts).
 *
 *   Alchemy:  A = max(0, 1 - (2 sigma / N) sum_i w_i g(|v_i|) max(0, v_i . n + z_P beta) / (v_i . v_i + eps))^k
 *   Crytek:   A = clamp(1 - (1 / N) sum_i w_i [z(Q_i) >= z(S_i) + bias] smoothstep(0, 1, r / dz_i) g(dz_i), 0, 1)^p,  dz_i = |z_P - z(Q_i)|
 *   GTAO:     A = (1 / S) sum_slices |n_p| (a(h0) + a(h1)),  a(h) = (cos gamma + 2 h sin gamma - cos(2 h - gamma)) / 4,
 *             h1 = gamma + pi/2 - E1, h0 = gamma - pi/2 + E0, sin E = max over the march of g(|v|) (v . n) / (|v| |n_p|)
 *   bitmask:  A = (1 / S) sum_slices |n_p| sum over unmarked sectors k of (A(theta_k+1) - A(theta_k)),  A(theta) = sign(theta) a(theta),
 *             theta_k = gamma - pi/2 + k pi / 32; a sample marks the sectors between its front face's angle and that of
 *             its front face pushed back by t r along its view ray (Therrien et al. 2023)
 *
 * with g(d) the range weight: 1 up to 3/4 R r, falling linearly to 0 at R r (none when R = 0).
 * GTAO's horizons come from its march (shaders/gtao.frag.glsl): slice i at azimuth pi (i + u) / S
 * about V, marched along its screen direction,
 * steps at ((j + u') / M)^2 of the projected radius, u and u' strata of the 4 x 4 Bayer matrix,
 * each sample's elevation above P's tangent plane scaled by g.
 *
 * with v_i = Q_i - P, Q_i the G-buffer position at the texel sample i falls in, and samples off
 * screen, behind the camera or on background adding nothing. With `relativeToRadius`, sigma,
 * epsilon and the Crytek bias are multiples of r, r^2 and r.
 *
 * A sample that lands within a hair of a texel edge, or a Crytek sample within a hair of its
 * depth test's threshold, can go either way in single precision: the pixel is then reported as
 * ambiguous instead of scored, so a comparison never rests on rounding.
 */
import { SLICE_MAX_STEPS } from '../src/techniques/slice/layout.js';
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
  technique: 'alchemy' | 'crytek' | 'gtao' | 'bitmask';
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
  range: number;
  slices: number;
  thinOccluder: number;
  /** The bitmask's thickness, in units of r. */
  thickness: number;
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

/** The range weight g(d) (schema.range). */
const rangeWeight = (p: EstimatorSettings, d: number) => (p.range === 0 ? 1 : Math.min(1, Math.max(0, 4 - (4 * d) / (p.range * p.radius))));

const BAYER = [0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5];

/** The texel texture coordinate st falls in, or 'ambiguous' within a hair of an edge, or undefined off the target. */
function texelOf(st: readonly number[], width: number, height: number): [number, number] | 'ambiguous' | undefined {
  const texel = [st[0]! * width, st[1]! * height];
  if (texel.some((c) => Math.abs(c - Math.round(c)) < EDGE)) return 'ambiguous';
  if (st[0]! < 0 || st[1]! < 0 || st[0]! >= 1 || st[1]! >= 1) return undefined;
  return [Math.floor(texel[0]!), Math.floor(texel[1]!)];
}

/** One slice of pixel (x, y): its screen direction d, |n_p| and gamma (shaders/chunks/slice.glsl). */
interface SliceGeometry {
  d: readonly [number, number];
  npLength: number;
  gamma: number;
  cosGamma: number;
}

/** What the slice estimators (GTAO, bitmask) share at pixel (x, y): the strata, the layout and each slice's geometry. */
function slicesOf(g: GBuffer, p: EstimatorSettings, x: number, y: number, P: Vec3, n: Vec3) {
  const { width, projection: m } = g;
  const ortho = m[11] === 0;
  const V = ortho ? ([0, 0, 1] as Vec3) : normalize([-P[0], -P[1], -P[2]]);
  const w = m[11]! * P[2] + m[15]!;
  const radiusPixels = ((p.radius * m[0]!) / 2 / w) * width;
  const e1 = normalize(cross([0, 1, 0], V));
  const e2 = cross(V, e1);
  const b = BAYER[(y & 3) * 4 + (x & 3)]!;
  const strata = { u: (b + 0.5) / 16, uStep: (((7 * b) & 15) + 0.5) / 16, uThird: (((11 * b + 5) & 15) + 0.5) / 16 };
  const steps = Math.min(SLICE_MAX_STEPS, Math.max(1, Math.round(p.samples / (2 * p.slices))));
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
    return { d: [screen[0]! / length, screen[1]! / length], npLength, cosGamma, gamma: (dot(np, T) < 0 ? -1 : 1) * Math.acos(cosGamma) };
  };
  /** The sample `pixels` along side `sign` of the slice: its view position, or 'ambiguous', or undefined off screen or on background. */
  const sample = (s: SliceGeometry, pixels: number, sign: number): Vec3 | 'ambiguous' | undefined => {
    const st = [(x + 0.5) / width + (sign * s.d[0] * pixels) / width, (y + 0.5) / g.height + (sign * s.d[1] * pixels) / g.height];
    const texel = texelOf(st, width, g.height);
    if (texel === 'ambiguous' || !texel) return texel;
    const zq = g.depth[texel[1] * width + texel[0]]!;
    if (zq >= 0) return undefined;
    return viewPosition(m, [(texel[0] + 0.5) / width, (texel[1] + 0.5) / g.height], zq);
  };
  /** The step distances in pixels, nearest first. */
  const distances = Array.from({ length: steps }, (_, j) => Math.max(((j + strata.uStep) / steps) ** 2 * radiusPixels, 1));
  return { strata, slice, sample, distances, ortho };
}

/** a(h): the cosine-weighted integral of a slice's arc from V to angle h (chunks/slice.glsl). */
const arc = (h: number, s: SliceGeometry) => (s.cosGamma + 2 * h * Math.sin(s.gamma) - Math.cos(2 * h - s.gamma)) / 4;

/** GTAO at pixel (x, y) of a perspective or orthographic view. */
function evaluateGtao(g: GBuffer, p: EstimatorSettings, x: number, y: number, P: Vec3, n: Vec3): number | 'ambiguous' {
  const { slice, sample, distances } = slicesOf(g, p, x, y, P, n);
  let visibility = 0;
  for (let i = 0; i < p.slices; i++) {
    const s = slice(i);
    const horizon = [0, 0]; // the highest sin E (times |n_p|) on the -d and the +d side
    for (const pixels of distances) {
      for (const side of [0, 1]) {
        const Q = sample(s, pixels, side === 0 ? -1 : 1);
        if (Q === 'ambiguous') return 'ambiguous';
        if (!Q) continue;
        const v = sub(Q, P);
        const dist = Math.hypot(...v);
        const e = (rangeWeight(p, dist) * Math.max(0, dot(v, n))) / Math.max(dist, 1e-12);
        horizon[side] = e > horizon[side]! ? e : horizon[side]! + (e - horizon[side]!) * p.thinOccluder;
      }
    }
    const h1 = s.gamma + Math.PI / 2 - Math.asin(Math.min(horizon[1]! / s.npLength, 1));
    const h0 = s.gamma - Math.PI / 2 + Math.asin(Math.min(horizon[0]! / s.npLength, 1));
    visibility += s.npLength * (arc(h0, s) + arc(h1, s));
  }
  return Math.max(0, visibility / p.slices);
}

/** Sectors per slice of the visibility bitmask (shaders/bitmask.frag.glsl). */
const SECTORS = 32;

/**
 * The visibility bitmask at pixel (x, y): each slice's hemisphere alpha = theta - gamma in
 * [-pi/2, pi/2] as SECTORS sectors, each sample marking those between the angles of its front
 * face and of its front face pushed back by t along its view ray, both ends rounded at the
 * pixel's offset o; the unmarked sectors' exact cosine-weighted shares summed.
 */
function evaluateBitmask(g: GBuffer, p: EstimatorSettings, x: number, y: number, P: Vec3, n: Vec3): number | 'ambiguous' {
  const { strata, slice, sample, distances, ortho } = slicesOf(g, p, x, y, P, n);
  const thickness = p.thickness * p.radius;
  let visibility = 0;
  for (let i = 0; i < p.slices; i++) {
    const s = slice(i);
    const marked = new Array<boolean>(SECTORS).fill(false);
    // Elevation above P's tangent plane within the slice, the range weight applied to sin E.
    const elevation = (X: Vec3, weight: number) => {
      const v = sub(X, P);
      return Math.asin(Math.min((weight * Math.max(0, dot(v, n))) / Math.max(Math.hypot(...v), 1e-12) / s.npLength, 1));
    };
    for (const pixels of distances) {
      for (const side of [-1, 1]) {
        const Q = sample(s, pixels, side);
        if (Q === 'ambiguous') return 'ambiguous';
        if (!Q) continue;
        const weight = rangeWeight(p, Math.hypot(...sub(Q, P)));
        const ray = ortho ? ([0, 0, -1] as Vec3) : normalize(Q);
        const front = elevation(Q, weight);
        const back = elevation([Q[0] + thickness * ray[0], Q[1] + thickness * ray[1], Q[2] + thickness * ray[2]], weight);
        // In sectors from alpha = -pi/2: side +1 at alpha = pi/2 - E, side -1 at E - pi/2.
        const at = (E: number) => ((side > 0 ? Math.PI - E : E) * SECTORS) / Math.PI;
        const ends = [at(front), at(back)].sort((a, b) => a - b).map((e) => e + strata.uThird);
        // An end within a hair of a sector boundary rounds either way in single precision.
        if (ends.some((e) => Math.abs(e - Math.round(e)) < 1e-3) && ends[1]! - ends[0]! > 1e-6) return 'ambiguous';
        for (let k = Math.floor(ends[0]!); k < Math.min(SECTORS, Math.floor(ends[1]!)); k++) marked[k] = true;
      }
    }
    const A = (theta: number) => Math.sign(theta) * arc(theta, s);
    for (let k = 0; k < SECTORS; k++) {
      const theta = s.gamma - Math.PI / 2 + (k * Math.PI) / SECTORS;
      if (!marked[k]) visibility += s.npLength * (A(theta + Math.PI / SECTORS) - A(theta));
    }
  }
  return Math.max(0, visibility / p.slices);
}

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
  if (p.technique === 'gtao') return evaluateGtao(g, p, x, y, P, n);
  if (p.technique === 'bitmask') return evaluateBitmask(g, p, x, y, P, n);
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
      sum += (weight * rangeWeight(p, Math.hypot(...v)) * Math.max(0, dot(v, n) + z * p.bias)) / (dot(v, v) + Math.max(p.epsilon * unit * unit, 1e-12));
    } else {
      const threshold = S[2] + p.crytekBias * unit;
      if (Math.abs(zq - threshold) < 1e-4 * Math.abs(z)) return 'ambiguous';
      const ratio = p.radius / Math.max(Math.abs(z - zq), 1e-6);
      const r = Math.min(1, Math.max(0, ratio));
      sum += zq >= threshold ? weight * r * r * (3 - 2 * r) * rangeWeight(p, Math.abs(z - zq)) : 0;
    }
  }
  if (p.technique === 'alchemy') return Math.max(0, 1 - ((2 * p.intensity * unit) / p.samples) * sum) ** p.contrast;
  return Math.min(1, Math.max(0, 1 - sum / p.samples)) ** p.crytekPower;
}
