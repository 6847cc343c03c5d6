/**
 * Which pixels of a frame lie on the room's mover (buildMover, placed by moverModel at a time):
 * what the temporal tests and the temporal study both need to tell the mover's pixels, and its
 * trail, from the room's. Points come from the frame's view z through its projection
 * (src/techniques/projection.ts) and back to the mover's own space.
 */
import { mat4, vec4 } from 'gl-matrix';
import { moverModel } from '../src/scene/builtin.js';
import type { FloatImage } from './demo-page.js';
import { viewPosition } from '../src/techniques/projection.js';

/** The world position of pixel i of a frame (view z in `depth`, GL rows) through its camera, or undefined on background. */
export function worldAt(depth: FloatImage, camera: { view: ArrayLike<number>; projection: ArrayLike<number> }, i: number, inverseView = mat4.invert(mat4.create(), camera.view as mat4)!): vec4 | undefined {
  const z = depth.data[4 * i]!;
  if (z >= 0) return undefined;
  const st = [((i % depth.width) + 0.5) / depth.width, (Math.floor(i / depth.width) + 0.5) / depth.height] as const;
  const [x, y] = viewPosition(camera.projection, st, z);
  return vec4.transformMat4(vec4.create(), [x, y, z, 1], inverseView);
}

/** Whether world point `w` lies on the mover at `seconds` (its unit cube, within 2 cm). */
export function onMover(w: vec4, seconds: number): boolean {
  const o = vec4.transformMat4(vec4.create(), w, mat4.invert(mat4.create(), moverModel(seconds, mat4.create()))!);
  const e = 0.02;
  return Math.abs(o[0]) <= 0.5 + e && o[1] >= -e && o[1] <= 1 + e && Math.abs(o[2]) <= 0.5 + e;
}

/** 1 where a pixel of the frame lies on the mover at `seconds`, 0 elsewhere. */
export function moverMask(depth: FloatImage, camera: { view: ArrayLike<number>; projection: ArrayLike<number> }, seconds: number): Uint8Array {
  const inverseView = mat4.invert(mat4.create(), camera.view as mat4)!;
  return Uint8Array.from({ length: depth.width * depth.height }, (_, i) => {
    const w = worldAt(depth, camera, i, inverseView);
    return w && onMover(w, seconds) ? 1 : 0;
  });
}
