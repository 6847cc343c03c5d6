/**
 * One worker of the demo's "trace the truth": it builds the scene's BVH once, places the points of
 * each pass from the frame's depth and normals itself (so the page does none of that work), and
 * traces the ranges of points it is sent with the study's ray tracer (harness/truth/raytrace.ts).
 */
import { pointsAt } from '../harness/truth/points.js';
import { buildBvh, traceAO } from '../harness/truth/raytrace.js';
import { gridOf, type TruthMessage } from './truth-grid.js';

let bvh: ReturnType<typeof buildBvh> | undefined;
let points: { points: Float32Array; normals: Float32Array } | undefined;

self.onmessage = (event: MessageEvent<TruthMessage>) => {
  const message = event.data;
  if ('scene' in message) {
    bvh = buildBvh(message.scene.geometry);
  } else if ('frame' in message) {
    const { width, height, stride, depth, normal, projection } = message.frame;
    const { w, h, pixel } = gridOf(width, height, stride);
    const pixels = Array.from({ length: w * h }, (_, i) => pixel(i));
    const at = (i: number) => pixels[i]!.y * width + pixels[i]!.x;
    points = pointsAt(pixels, width, height, (i) => depth[at(i)]!, (i) => normal.subarray(at(i) * 3, at(i) * 3 + 3), projection);
  } else {
    const { id, options, start, end } = message.trace;
    const { ao } = traceAO(bvh!, points!.points, points!.normals, options, start, end);
    (self as unknown as Worker).postMessage({ id, start, ao }, [ao.buffer]);
  }
};
