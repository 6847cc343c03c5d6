/**
 * packBvh in a module worker, so that a large scene's BVH (a few hundred milliseconds for two
 * hundred thousand triangles) does not hold the page: the geometry is copied in, the packed
 * arrays transferred back. Where no worker can start (Node, a bundler that did not emit it) it
 * builds on the calling thread instead, as the scene entry's parsers do.
 */
import { packBvh, type PackedBvh, type RayGeometry } from './bvh.js';

export interface PackInWorkerOptions {
  /** Aborting terminates the worker and rejects with the signal's reason. */
  signal?: AbortSignal;
}

/** packBvh(geometry) off the page's thread; rejects with the same RangeError packBvh throws, by name. */
export function packBvhInWorker(geometry: RayGeometry | readonly RayGeometry[], options: PackInWorkerOptions = {}): Promise<PackedBvh> {
  const { signal } = options;
  const parts = Array.isArray(geometry) ? (geometry as readonly RayGeometry[]) : [geometry as RayGeometry];
  const reason = () => signal?.reason ?? new DOMException('the BVH build was aborted', 'AbortError');
  if (signal?.aborted) return Promise.reject(reason());
  let worker: Worker;
  try {
    worker = new Worker(new URL('./bvh-worker.ts', import.meta.url), { type: 'module', name: 'alchemy-ao BVH builder' });
  } catch {
    return Promise.resolve().then(() => packBvh(parts));
  }
  return new Promise<PackedBvh>((resolve, reject) => {
    const finish = () => {
      worker.terminate();
      signal?.removeEventListener('abort', onAbort);
    };
    const onAbort = () => {
      finish();
      reject(reason());
    };
    signal?.addEventListener('abort', onAbort, { once: true });
    worker.onmessage = (event: MessageEvent<{ bvh?: PackedBvh; error?: { name: string; message: string } }>) => {
      finish();
      const { bvh, error } = event.data;
      if (bvh) resolve(bvh);
      else reject(error!.name === 'RangeError' ? new RangeError(error!.message) : new Error(error!.message));
    };
    worker.onerror = (event) => {
      finish();
      // A worker that failed to start: build here instead.
      event.preventDefault();
      try {
        resolve(packBvh(parts));
      } catch (error) {
        reject(error);
      }
    };
    // Plain copies: the caller's arrays stay the caller's (a mesh still drawn, say).
    worker.postMessage(
      parts.map((p) => ({
        positions: Float32Array.from(p.positions),
        indices: Uint32Array.from(p.indices),
        ...(p.matrix ? { matrix: Array.from(p.matrix) } : {}),
      })),
    );
  });
}
