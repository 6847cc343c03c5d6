/**
 * One worker of the demo's "trace the truth": it builds the scene's BVH once, then traces the
 * ranges of points it is sent with the study's ray tracer (harness/truth/raytrace.ts), so the
 * page keeps drawing while the truth is traced.
 */
import { buildBvh, traceAO, type Geometry, type ReferenceOptions } from '../harness/truth/raytrace.js';

type Message = { init: { geometry: Geometry; points: Float32Array; normals: Float32Array } } | { trace: { id: number; options: ReferenceOptions; start: number; end: number } };

let scene: { bvh: ReturnType<typeof buildBvh>; points: Float32Array; normals: Float32Array } | undefined;

self.onmessage = (event: MessageEvent<Message>) => {
  const message = event.data;
  if ('init' in message) {
    scene = { bvh: buildBvh(message.init.geometry), points: message.init.points, normals: message.init.normals };
    return;
  }
  const { id, options, start, end } = message.trace;
  const { ao } = traceAO(scene!.bvh, scene!.points, scene!.normals, options, start, end);
  (self as unknown as Worker).postMessage({ id, start, ao }, [ao.buffer]);
};
