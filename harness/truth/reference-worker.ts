/** One worker thread of the ray-traced reference: it builds the BVH and traces its range of points (both truths). */
import { parentPort, workerData } from 'node:worker_threads';
import { buildBvh, traceBoth, type Geometry, type ReferenceOptions } from './raytrace.js';

const { geometry, points, normals, options, start, end } = workerData as { geometry: Geometry; points: Float32Array; normals: Float32Array; options: ReferenceOptions; start: number; end: number };
const result = traceBoth(buildBvh(geometry), points, normals, options, start, end);
parentPort!.postMessage(result, [result.none.ao.buffer as ArrayBuffer, result.alchemy.ao.buffer as ArrayBuffer]);
