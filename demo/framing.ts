/**
 * How the demo first shows a model it loads: an object from outside (orbitAround), a building
 * from within. A person who drops Sponza wants to stand in its atrium, not look at its roof.
 *
 * Whether the model's centre is inside it is read from the geometry: rays from the centre in 64
 * directions spread over the sphere. Inside a building nearly all of them hit a
 * wall, floor or vault that faces back towards the centre; at the centre of a solid object they
 * hit its inside, whose faces point away; from an open box (the Cornell box) a third of them
 * leave through the open side. Triangles are tested brute force, once, when the model arrives:
 * a few hundred milliseconds for a 200,000-triangle model, a small part of its load.
 */
import type { MeshData } from 'alchemy-ao';
import { aoRadiusFor, orbitAround, type OrbitState } from 'alchemy-ao/scene';

/**
 * Of the rays, at least this share must hit something (an open box, the Cornell box, loses a
 * sixth through its open side; a nave or an atrium open to the sky loses a few rays)...
 */
const HIT_SHARE = 0.9;
/** ...and of those, at least this share must meet a face turned towards the centre. */
const FACING_SHARE = 0.6;

/** 64 directions spread evenly over the sphere (a Fibonacci lattice): none lines up with a box's edges or corners. */
const DIRECTIONS: readonly (readonly [number, number, number])[] = Array.from({ length: 64 }, (_, i) => {
  const y = 1 - (2 * i + 1) / 64;
  const ring = Math.sqrt(1 - y * y);
  const phi = i * Math.PI * (3 - Math.sqrt(5));
  return [ring * Math.cos(phi), y, ring * Math.sin(phi)] as const;
});

/** The nearest hit along each ray from `origin` (Moller-Trumbore), and whether its face (by its vertex normals) faces the origin. */
function castRays(mesh: MeshData, origin: readonly number[], directions: readonly (readonly number[])[]): { t: number; facing: boolean }[] {
  const hits = directions.map(() => ({ t: Infinity, facing: false }));
  const p = mesh.positions;
  const n = mesh.normals;
  const [ox, oy, oz] = origin as [number, number, number];
  for (const group of mesh.groups) {
    const idx = group.indices;
    for (let k = 0; k + 2 < idx.length; k += 3) {
      const a = 3 * idx[k]!;
      const b = 3 * idx[k + 1]!;
      const c = 3 * idx[k + 2]!;
      const e1x = p[b]! - p[a]!, e1y = p[b + 1]! - p[a + 1]!, e1z = p[b + 2]! - p[a + 2]!;
      const e2x = p[c]! - p[a]!, e2y = p[c + 1]! - p[a + 1]!, e2z = p[c + 2]! - p[a + 2]!;
      const sx = ox - p[a]!, sy = oy - p[a + 1]!, sz = oz - p[a + 2]!;
      for (let r = 0; r < directions.length; r++) {
        const [dx, dy, dz] = directions[r] as [number, number, number];
        // P = d x e2; det = e1 . P
        const px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
        const det = e1x * px + e1y * py + e1z * pz;
        if (Math.abs(det) < 1e-12) continue;
        const inv = 1 / det;
        const u = (sx * px + sy * py + sz * pz) * inv;
        if (u < 0 || u > 1) continue;
        const qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
        const v = (dx * qx + dy * qy + dz * qz) * inv;
        if (v < 0 || u + v > 1) continue;
        const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
        const hit = hits[r]!;
        if (t <= 0 || t >= hit.t) continue;
        const nd = (n[a]! + n[b]! + n[c]!) * dx + (n[a + 1]! + n[b + 1]! + n[c + 1]!) * dy + (n[a + 2]! + n[b + 2]! + n[c + 2]!) * dz;
        hit.t = t;
        hit.facing = nd < 0;
      }
    }
  }
  return hits;
}

/** Whether `point` is inside the model as in a room (surfaces all round, facing it): see the module comment. */
export function isInterior(mesh: MeshData, point: readonly number[]): boolean {
  const hits = castRays(mesh, point, DIRECTIONS).filter((h) => h.t < Infinity);
  return hits.length >= HIT_SHARE * DIRECTIONS.length && hits.filter((h) => h.facing).length >= FACING_SHARE * hits.length;
}

/**
 * The orbit a loaded model is first shown from. An interior: from near its centre, level, looking
 * along its longer horizontal axis (a nave, an atrium), the eye and target kept short of the
 * nearest surface on either side. Anything else: orbitAround, from outside.
 */
export function frameModel(mesh: MeshData): OrbitState {
  const { min, max } = mesh.bounds;
  const centre = [0, 1, 2].map((c) => (min[c]! + max[c]!) / 2);
  if (!isInterior(mesh, centre)) return orbitAround(mesh.bounds);
  const alongX = max[0]! - min[0]! >= max[2]! - min[2]!;
  const half = (alongX ? max[0]! - min[0]! : max[2]! - min[2]!) / 2;
  const forward = alongX ? [1, 0, 0] : [0, 0, 1];
  const [ahead, behind] = castRays(mesh, centre, [forward, forward.map((x) => -x)]);
  const reach = (hit: { t: number }) => Math.min(0.35 * half, 0.6 * hit.t);
  const front = reach(ahead!);
  const back = reach(behind!);
  const target = centre.map((x, c) => x + forward[c]! * front) as [number, number, number];
  // The eye looks along +forward: orbitEye puts it at the target plus distance along
  // (cos el sin az, sin el, cos el cos az), which must point back along -forward.
  return { target, distance: front + back, azimuth: alongX ? -90 : 180, elevation: 8, fovY: 60 };
}

/** The AO radius a model starts with: the study's rule for its scenes (aoRadiusFor). */
export const radiusFor = (mesh: MeshData): number => aoRadiusFor(mesh.bounds);
