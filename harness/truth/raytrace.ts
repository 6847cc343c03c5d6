/**
 * Ground-truth ambient occlusion, ray-traced against the scene's real triangles (three-mesh-bvh):
 * for each G-buffer pixel (position P and normal n, view space), S cosine-weighted rays from P
 * around n, each bounded at the radius r. With directions drawn with pdf cos(theta) / pi, the
 * cosine-weighted visibility integral
 *
 *   AO(P) = 1/pi * integral over the hemisphere of V(P, w) cos(theta) dw,   V = 0 if a hit within r
 *
 * is estimated by the unoccluded fraction of the rays: the definition GTAO and XeGTAO compare
 * against (Jimenez et al. 2016). Rays are stratified over a sqrt(S) x sqrt(S) grid of the unit
 * square before Malley's lift, so the estimate converges faster than with independent rays; its
 * standard error is reported beside it. Pure Node: no GL, no DOM.
 */
import { BufferAttribute, BufferGeometry, DoubleSide, Ray, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { createRandom } from '../../src/sampling/prng.js';

export interface Geometry {
  /** xyz per vertex, in the same space as the points (view space). */
  positions: Float32Array;
  indices: Uint32Array;
}

export interface ReferenceOptions {
  /** Ray length bound r, scene units. */
  radius: number;
  /** Rays per pixel; rounded up to a square for stratification. */
  rays: number;
  seed: number;
  /**
   * How a ray that hits within r occludes. 'none' (default): fully, the cosine-weighted ambient
   * occlusion XeGTAO and GTAO compare against. 'alchemy': by the Alchemy paper's falloff
   * rho(t) = u t / max(u, t)^2 of the hit distance t (McGuire et al., HPG 2011), with u = r / 10 (the
   * spec gives no u; a tenth of the radius puts the peak of rho near contact).
   */
  falloff?: 'none' | 'alchemy';
}

export interface ReferenceResult {
  /** AO per point, 1 = unoccluded; NaN where the point is background. */
  ao: Float32Array;
  /** Mean standard error of the per-point estimates (binomial, over the foreground). */
  standardError: number;
}

export function buildBvh(geometry: Geometry): MeshBVH {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(geometry.positions, 3));
  g.setIndex(new BufferAttribute(geometry.indices, 1));
  return new MeshBVH(g);
}

/** Both truths of a set of points, from the same rays: plain cosine AO, and weighed by the Alchemy falloff. */
export interface BothReferences {
  none: ReferenceResult;
  alchemy: ReferenceResult;
}

/**
 * AO at `points` (xyz each, NaN x = background) with unit `normals`, for the points in
 * [start, end), as `options.falloff` asks (traceBoth gives both from the same rays).
 */
export function traceAO(bvh: MeshBVH, points: Float32Array, normals: Float32Array, options: ReferenceOptions, start = 0, end = points.length / 3, offset = 1e-3): ReferenceResult {
  return traceBoth(bvh, points, normals, options, start, end, offset)[options.falloff ?? 'none'];
}

/**
 * Both truths at `points` from one set of rays (a ray's hit distance gives its occlusion under
 * either definition; `options.falloff` is ignored). The origin is pushed off the surface along n
 * by `offset` times (1 + |z|): points reconstructed from a float depth buffer sit up to about
 * 1e-4 |z| off their surface, more at grazing angles, and one that lands behind it would see
 * every ray hit.
 */
export function traceBoth(bvh: MeshBVH, points: Float32Array, normals: Float32Array, options: ReferenceOptions, start = 0, end = points.length / 3, offset = 1e-3): BothReferences {
  const side = Math.max(1, Math.ceil(Math.sqrt(options.rays)));
  const rays = side * side;
  const estimates = { none: new Float32Array(end - start), alchemy: new Float32Array(end - start) };
  const errorSums = { none: 0, alchemy: 0 };
  const ray = new Ray();
  const t = new Vector3();
  const b = new Vector3();
  const n = new Vector3();
  let counted = 0;
  const u = options.radius / 10;
  for (let i = start; i < end; i++) {
    const px = points[i * 3]!;
    if (Number.isNaN(px)) {
      estimates.none[i - start] = NaN;
      estimates.alchemy[i - start] = NaN;
      continue;
    }
    // Each pixel its own stream, so a result does not depend on how rows are split among workers.
    const random = createRandom((options.seed * 73856093) ^ (i * 19349663));
    n.set(normals[i * 3]!, normals[i * 3 + 1]!, normals[i * 3 + 2]!).normalize();
    // Any tangent basis; the stratified grid is rotated by a random angle per pixel.
    t.set(Math.abs(n.x) < 0.9 ? 1 : 0, Math.abs(n.x) < 0.9 ? 0 : 1, 0).addScaledVector(n, -(Math.abs(n.x) < 0.9 ? n.x : n.y)).normalize();
    b.crossVectors(n, t);
    const rotation = random() * 2 * Math.PI;
    const lift = offset * (1 + Math.abs(points[i * 3 + 2]!));
    ray.origin.set(px + n.x * lift, points[i * 3 + 1]! + n.y * lift, points[i * 3 + 2]! + n.z * lift);
    // Per ray, the occlusion o in [0, 1] (1 on a hit within r; rho(t) under the falloff);
    // AO = 1 - mean(o), its standard error from o's variance.
    let hits = 0;
    let falloff = 0;
    let falloffSquared = 0;
    for (let k = 0; k < rays; k++) {
      const u1 = ((k % side) + random()) / side;
      const u2 = (Math.floor(k / side) + random()) / side;
      // Malley: a point uniform in the unit disk, lifted onto the hemisphere (pdf cos / pi).
      const r = Math.sqrt(u1);
      const phi = 2 * Math.PI * u2 + rotation;
      const x = r * Math.cos(phi);
      const y = r * Math.sin(phi);
      const z = Math.sqrt(Math.max(0, 1 - u1));
      ray.direction.set(t.x * x + b.x * y + n.x * z, t.y * x + b.y * y + n.y * z, t.z * x + b.z * y + n.z * z);
      const hit = bvh.raycastFirst(ray, DoubleSide, 0, options.radius);
      if (!hit) continue;
      const o = (u * hit.distance) / Math.max(u, hit.distance) ** 2;
      hits++;
      falloff += o;
      falloffSquared += o * o;
    }
    const plain = hits / rays;
    const weighed = falloff / rays;
    estimates.none[i - start] = 1 - plain;
    estimates.alchemy[i - start] = 1 - weighed;
    // o is 0 or 1 without the falloff, so its mean square is its mean.
    errorSums.none += Math.sqrt(Math.max(0, plain - plain * plain) / rays);
    errorSums.alchemy += Math.sqrt(Math.max(0, falloffSquared / rays - weighed * weighed) / rays);
    counted++;
  }
  const result = (k: 'none' | 'alchemy') => ({ ao: estimates[k], standardError: counted ? errorSums[k] / counted : 0 });
  return { none: result('none'), alchemy: result('alchemy') };
}
