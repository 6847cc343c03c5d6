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
import { repoRoot } from '../paths.js';
import { gbufferPoints, viewSpaceGeometry, type FrameBuffers } from './points.js';
import { buildBvh, traceBoth, type BothReferences, type ReferenceOptions, type ReferenceResult } from './raytrace.js';

export { gbufferPoints, pointsAt, viewSpaceGeometry, type FrameBuffers } from './points.js';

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
