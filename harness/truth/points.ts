/**
 * The points a ray-traced truth is traced at, from a frame's G-buffer, and the scene's triangles
 * in the same (view) space. No Node and no DOM: the study (harness/truth/reference.ts) and the
 * demo's "trace the truth" (demo/truth.ts) both build on it.
 */
import { meshIndices, type MeshData } from '../../src/scene/mesh.js';
import type { FloatImage } from '../demo-page.js';
import { viewPosition } from '../../src/techniques/projection.js';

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
 * itself in double precision (src/techniques/projection.ts).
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
  return { positions, indices: meshIndices(mesh) };
}

