/**
 * The ray-traced pass in double precision on the CPU, for its tests: the same rays (the R2 points
 * of the frame, shifted by the pixel's hash, lifted by Malley's method onto the hemisphere) walked
 * through the same packed BVH (bvh.ts). What it checks is the packing and the pass's arithmetic;
 * what the technique estimates is checked against the study's own tracer (harness/truth), which
 * shares neither the BVH nor the rays.
 */
import type { PackedBvh } from './bvh.js';

type Vec3 = [number, number, number];

/** pcg2d (Jarzynski and Olano, JCGT 2020) as the shader computes it, in uint32 arithmetic. */
export function pixelShift(x: number, y: number): [number, number] {
  const m = (a: number, b: number) => Math.imul(a, b) >>> 0;
  let vx = (m(x, 1664525) + 1013904223) >>> 0;
  let vy = (m(y, 1664525) + 1013904223) >>> 0;
  vx = (vx + m(vy, 1664525)) >>> 0;
  vy = (vy + m(vx, 1664525)) >>> 0;
  vx = (vx ^ (vx >>> 16)) >>> 0;
  vy = (vy ^ (vy >>> 16)) >>> 0;
  vx = (vx + m(vy, 1664525)) >>> 0;
  vy = (vy + m(vx, 1664525)) >>> 0;
  vx = (vx ^ (vx >>> 16)) >>> 0;
  vy = (vy ^ (vy >>> 16)) >>> 0;
  return [vx, vy];
}

/** The unit-square point of ray `index` (f k + j) at a pixel with `shift`, as the shader's 24-bit fixed point. */
export function rayPoint(shift: [number, number], index: number): [number, number] {
  const qx = (shift[0] + Math.imul(index, 3242174889 | 0)) >>> 0;
  const qy = (shift[1] + Math.imul(index, 2447445414 | 0)) >>> 0;
  return [(qx >>> 8) / 16777216, (qy >>> 8) / 16777216];
}

/** The direction a unit-square point gives about unit normal n: Malley's method in Duff et al.'s basis. */
export function cosineDirection(n: Vec3, u: [number, number]): Vec3 {
  const s = n[2] >= 0 ? 1 : -1;
  const a = -1 / (s + n[2]);
  const b = n[0] * n[1] * a;
  const t1: Vec3 = [1 + s * n[0] * n[0] * a, s * b, -s * n[0]];
  const t2: Vec3 = [b, s + n[1] * n[1] * a, -n[1]];
  const r = Math.sqrt(u[0]);
  const phi = 2 * Math.PI * u[1];
  const up = Math.sqrt(Math.max(0, 1 - u[0]));
  const c = r * Math.cos(phi);
  const d = r * Math.sin(phi);
  return [t1[0] * c + t2[0] * d + n[0] * up, t1[1] * c + t2[1] * d + n[1] * up, t1[2] * c + t2[2] * d + n[2] * up];
}

/** Whether the ray o + t d meets a triangle of `bvh` at 0 < t < tMax (either face): the shader's walk. */
export function occluded(bvh: PackedBvh, o: Vec3, d: Vec3, tMax: number): boolean {
  const { nodes, triangles } = bvh;
  const stack: number[] = [0];
  while (stack.length) {
    const node = stack.pop()!;
    const at = node * 8;
    let enter = 0;
    let leave = tMax;
    for (let c = 0; c < 3; c++) {
      const inverse = 1 / d[c]!;
      const t0 = (nodes[at + c]! - o[c]!) * inverse;
      const t1 = (nodes[at + 4 + c]! - o[c]!) * inverse;
      enter = Math.max(enter, Math.min(t0, t1));
      leave = Math.min(leave, Math.max(t0, t1));
    }
    if (!(enter <= leave)) continue;
    const a = nodes[at + 3]!;
    if (a >= 0) {
      stack.push(a, node + 1);
      continue;
    }
    const first = nodes[at + 7]!;
    for (let i = first; i < first - a; i++) if (hitsTriangle(triangles, i, o, d, tMax)) return true;
  }
  return false;
}

function hitsTriangle(triangles: Float32Array, i: number, o: Vec3, d: Vec3, tMax: number): boolean {
  const k = i * 12;
  const a: Vec3 = [triangles[k]!, triangles[k + 1]!, triangles[k + 2]!];
  const e1: Vec3 = [triangles[k + 4]!, triangles[k + 5]!, triangles[k + 6]!];
  const e2: Vec3 = [triangles[k + 8]!, triangles[k + 9]!, triangles[k + 10]!];
  const p = cross(d, e2);
  const det = dot(e1, p);
  if (Math.abs(det) < 1e-12) return false;
  const s: Vec3 = [o[0] - a[0], o[1] - a[1], o[2] - a[2]];
  const u = dot(s, p) / det;
  const q = cross(s, e1);
  const v = dot(d, q) / det;
  const t = dot(e2, q) / det;
  return u >= 0 && v >= 0 && u + v <= 1 && t > 0 && t < tMax;
}

const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/**
 * The pass's output at one pixel: the unoccluded fraction of frame `frame`'s `rays` rays from
 * world point P (already pushed off its surface) about unit normal n, bounded at `radius`.
 */
export function raytracedReference(bvh: PackedBvh, P: Vec3, n: Vec3, pixel: [number, number], frame: number, rays: number, radius: number): number {
  const shift = pixelShift(pixel[0], pixel[1]);
  let open = 0;
  for (let j = 0; j < rays; j++) if (!occluded(bvh, P, cosineDirection(n, rayPoint(shift, frame * rays + j)), radius)) open++;
  return open / rays;
}
