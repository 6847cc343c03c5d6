/**
 * The ray-traced references of the study and the bench, from a frame the demo rendered headless:
 * - groundTruth: ray-traced cosine-weighted AO (harness/truth/raytrace.ts) at every G-buffer pixel,
 *   on worker threads (one per core), cached on disk by everything that determines it.
 * Points come from the G-buffer exactly as the AO passes see them: view z and the projection
 * give the view-space position, the normal target gives n; the scene's triangles are moved into
 * view space with the same view matrix.
 */
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { join } from 'node:path';
import { Worker } from 'node:worker_threads';
import type { MeshData } from '../../src/scene/mesh.js';
import type { FloatImage } from '../demo-page.js';
import { repoRoot } from '../paths.js';
import { viewPosition } from '../projection.js';
import { buildBvh, traceBoth, type BothReferences, type ReferenceOptions, type ReferenceResult } from './raytrace.js';

export interface FrameBuffers {
  depth: FloatImage;
  normal: FloatImage;
  /** Column-major 4x4s, as the demo's test API returns them. */
  view: ArrayLike<number>;
  projection: ArrayLike<number>;
}

/** View-space positions (NaN x for background) and normals per pixel, GL row order. */
export function gbufferPoints({ depth, normal, projection }: FrameBuffers): { points: Float32Array; normals: Float32Array } {
  const { width, height } = depth;
  const pixels = Array.from({ length: width * height }, (_, i) => ({ x: i % width, y: Math.floor(i / width) }));
  return pointsAt(pixels, width, height, (i) => depth.data[i * 4]!, (i) => normal.data.subarray(i * 4, i * 4 + 3), projection);
}

/**
 * View-space positions (NaN x for background) and normals at chosen pixels of a width x height
 * frame: the i-th point is pixels[i], with view z z(i) and normal n(i), placed by the matrix
 * itself in double precision (harness/projection.ts).
 */
export function pointsAt(
  pixels: readonly { x: number; y: number }[],
  width: number,
  height: number,
  z: (i: number) => number,
  n: (i: number) => ArrayLike<number>,
  m: ArrayLike<number>,
): { points: Float32Array; normals: Float32Array } {
  const points = new Float32Array(pixels.length * 3);
  const normals = new Float32Array(pixels.length * 3);
  pixels.forEach(({ x, y }, i) => {
    const depth = z(i);
    if (!(depth < 0)) {
      points[i * 3] = NaN;
      return;
    }
    points.set(viewPosition(m, [(x + 0.5) / width, (y + 0.5) / height], depth), i * 3);
    normals.set(n(i), i * 3);
  });
  return { points, normals };
}

/** The mesh's triangles in view space, one index list. */
export function viewSpaceGeometry(mesh: MeshData, view: ArrayLike<number>): { positions: Float32Array; indices: Uint32Array } {
  const positions = new Float32Array(mesh.positions.length);
  for (let i = 0; i < mesh.positions.length; i += 3) {
    const [x, y, z] = [mesh.positions[i]!, mesh.positions[i + 1]!, mesh.positions[i + 2]!];
    for (let r = 0; r < 3; r++) positions[i + r] = view[r]! * x + view[4 + r]! * y + view[8 + r]! * z + view[12 + r]!;
  }
  const total = mesh.groups.reduce((s, g) => s + g.indices.length, 0);
  const indices = new Uint32Array(total);
  let at = 0;
  for (const g of mesh.groups) {
    indices.set(g.indices, at);
    at += g.indices.length;
  }
  return { positions, indices };
}

/** The traced truths, keyed by everything that determines them (git-ignored). */
export const CACHE_DIR = join(repoRoot, '.cache/truth');

/**
 * Ray-traced ground truth for one frame: AO per pixel (NaN on background), GL row order, and its
 * mean standard error. Traced on `workers` threads; cached under `cacheKey` (give the scene,
 * camera, size and options in it) when one is given. `workers` 0 traces on this thread.
 */
export async function groundTruth(frame: FrameBuffers, mesh: MeshData, options: ReferenceOptions, cacheKey?: string, workers = Math.min(2, availableParallelism())): Promise<ReferenceResult> {
  const key = cacheKey ? { cacheKey, projection: Array.from(frame.projection), size: [frame.depth.width, frame.depth.height] } : undefined;
  return groundTruthAt(() => gbufferPoints(frame), mesh, frame.view, options, key, workers);
}

/**
 * Ray-traced ground truth at given view-space points (`points()` is called only when the cache
 * misses): AO per point, NaN on background, and its mean standard error. `cacheKey`, when given,
 * must hold everything besides the mesh's view and the options that determines the points.
 * Both truths (with and without the Alchemy falloff) are traced from the same rays and cached
 * together, so asking for the other one next costs nothing.
 */
export async function groundTruthAt(
  points: () => { points: Float32Array; normals: Float32Array },
  mesh: MeshData,
  view: ArrayLike<number>,
  options: ReferenceOptions,
  cacheKey?: unknown,
  workers = Math.min(2, availableParallelism()),
): Promise<ReferenceResult> {
  const { falloff = 'none', ...traced } = options;
  const file = cacheKey ? join(CACHE_DIR, `${createHash('sha1').update(JSON.stringify({ format: 2, cacheKey, options: traced, view: Array.from(view) })).digest('hex')}.json`) : undefined;
  if (file && existsSync(file)) {
    const cached = JSON.parse(readFileSync(file, 'utf8')) as Record<'none' | 'alchemy', { ao: (number | null)[]; standardError: number }>;
    return { ao: Float32Array.from(cached[falloff].ao, (v) => (v === null ? NaN : v)), standardError: cached[falloff].standardError };
  }
  return (await traceAndCache(points(), mesh, view, traced, file, workers))[falloff];
}

async function traceAndCache({ points, normals }: { points: Float32Array; normals: Float32Array }, mesh: MeshData, view: ArrayLike<number>, options: ReferenceOptions, file: string | undefined, workers: number): Promise<BothReferences> {
  const geometry = viewSpaceGeometry(mesh, view);
  const count = points.length / 3;
  const result =
    workers === 0
      ? traceBoth(buildBvh(geometry), points, normals, options)
      : merge(
          count,
          await Promise.all(
            Array.from({ length: workers }, (_, w) => {
              const chunk = Math.ceil(count / workers);
              const start = w * chunk;
              const end = Math.min(count, start + chunk);
              return new Promise<BothReferences>((resolve, reject) => {
                const worker = new Worker(new URL('./reference-worker.mjs', import.meta.url), { workerData: { geometry, points, normals, options, start, end } });
                worker.once('message', resolve);
                worker.once('error', reject);
              });
            }),
          ),
        );
  if (file) {
    mkdirSync(CACHE_DIR, { recursive: true });
    const stored = (r: ReferenceResult) => ({ ao: Array.from(r.ao, (v) => (Number.isNaN(v) ? null : v)), standardError: r.standardError });
    writeFileSync(file, JSON.stringify({ none: stored(result.none), alchemy: stored(result.alchemy) }));
  }
  return result;
}

/** The workers' consecutive ranges as one result per truth; standard errors weighed by range length. */
function merge(count: number, parts: BothReferences[]): BothReferences {
  const one = (k: keyof BothReferences): ReferenceResult => {
    const ao = new Float32Array(count);
    let at = 0;
    for (const part of parts) {
      ao.set(part[k].ao, at);
      at += part[k].ao.length;
    }
    return { ao, standardError: parts.reduce((s, p) => s + p[k].standardError * p[k].ao.length, 0) / count };
  };
  return { none: one('none'), alchemy: one('alchemy') };
}
