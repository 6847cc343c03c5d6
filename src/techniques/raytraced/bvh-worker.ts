/** The BVH build off the page's thread (worker.ts): geometry in, the packed BVH out, its arrays transferred. */
import { packBvh, type PackedBvh, type RayGeometry } from './bvh.js';

self.onmessage = (event: MessageEvent<RayGeometry[]>) => {
  let bvh: PackedBvh;
  try {
    bvh = packBvh(event.data);
  } catch (error) {
    self.postMessage({ error: { name: (error as Error).name, message: (error as Error).message } });
    return;
  }
  self.postMessage({ bvh }, { transfer: [bvh.nodes.buffer, bvh.triangles.buffer] });
};
