/**
 * The ray-traced technique's triangles as the GPU walks them: a bounding volume hierarchy built by
 * three-mesh-bvh (SAH splits), read through its documented packing (MeshBVHUniformStruct) and
 * repacked into two float arrays that upload as RGBA32F textures (shaders/raytraced.frag.glsl
 * says the layout): nodes two texels each, triangles three (a vertex and two edges).
 *
 * Plain data in and out, no GL: it runs in a worker as well as on the page, and what it returns
 * transfers without a copy. This file is the only one that imports three and three-mesh-bvh, and
 * only the `alchemy-ao/raytraced` entry imports it, so an app without the technique carries
 * neither.
 */
import { BufferAttribute, BufferGeometry } from 'three';
import { MeshBVH, MeshBVHUniformStruct, SAH } from 'three-mesh-bvh';
import { meshIndices, type Bounds, type MeshData } from '../../scene/mesh.js';

/** Triangles to trace: xyz per vertex (world space, or `matrix` takes them there) and three indices each. */
export interface RayGeometry {
  positions: ArrayLike<number>;
  indices: ArrayLike<number>;
  /** Column-major 4x4 that takes `positions` to world space (default: they are in it). */
  matrix?: ArrayLike<number>;
}

/** A packed BVH: what createRayScene uploads. */
export interface PackedBvh {
  /** 8 floats a node: min xyz, a; max xyz, b (a leaf: a = -count, b = first triangle; an inner node: a = second child). */
  nodes: Float32Array;
  /** 12 floats a triangle: vertex a, edge b - a, edge c - a, each padded to 4. */
  triangles: Float32Array;
  nodeCount: number;
  triangleCount: number;
  /** The most inner nodes on a path from the root to a leaf: the traversal's stack depth. */
  depth: number;
  /** The triangles' world-space bounds. */
  bounds: Bounds;
}

/** The tree's depth bound: three-mesh-bvh's default, and the shader's stack. */
export const MAX_BVH_DEPTH = 40;
/** Float32 holds every integer up to 2^24 exactly: the packing's node and triangle indices. */
const MAX_INDEX = 2 ** 24;

/** The triangles of a mesh (all its material groups), as packBvh takes them. */
export function meshGeometry(mesh: MeshData, matrix?: ArrayLike<number>): RayGeometry {
  return { positions: mesh.positions, indices: meshIndices(mesh), ...(matrix ? { matrix } : {}) };
}

/**
 * Builds and packs the BVH of `geometry` (one or several parts, each moved to world space by its
 * matrix). Throws RangeError for an index past its part's vertices, a non-finite position, no
 * triangles at all, or more than 2^24 triangles.
 */
export function packBvh(geometry: RayGeometry | readonly RayGeometry[]): PackedBvh {
  const parts = Array.isArray(geometry) ? (geometry as readonly RayGeometry[]) : [geometry as RayGeometry];
  let vertexCount = 0;
  let indexCount = 0;
  parts.forEach((part, p) => {
    if (part.positions.length % 3 !== 0)
      throw new RangeError(`alchemy-ao: packBvh: part ${p} has ${part.positions.length} position values, not a multiple of 3`);
    if (part.indices.length % 3 !== 0) throw new RangeError(`alchemy-ao: packBvh: part ${p} has ${part.indices.length} indices, not a multiple of 3`);
    if (part.matrix && part.matrix.length !== 16) throw new RangeError(`alchemy-ao: packBvh: part ${p}'s matrix has ${part.matrix.length} entries, not 16`);
    vertexCount += part.positions.length / 3;
    indexCount += part.indices.length;
  });
  if (indexCount === 0) throw new RangeError('alchemy-ao: packBvh: the geometry holds no triangles');
  if (indexCount / 3 > MAX_INDEX) throw new RangeError(`alchemy-ao: packBvh: ${indexCount / 3} triangles is more than the ${MAX_INDEX} a packed BVH indexes`);
  const positions = new Float32Array(vertexCount * 3);
  const indices = new Uint32Array(indexCount);
  let base = 0;
  let at = 0;
  parts.forEach((part, p) => {
    const count = part.positions.length / 3;
    const m = part.matrix;
    for (let v = 0; v < count; v++) {
      const x = part.positions[v * 3]!;
      const y = part.positions[v * 3 + 1]!;
      const z = part.positions[v * 3 + 2]!;
      const o = (base + v) * 3;
      if (m) {
        positions[o] = m[0]! * x + m[4]! * y + m[8]! * z + m[12]!;
        positions[o + 1] = m[1]! * x + m[5]! * y + m[9]! * z + m[13]!;
        positions[o + 2] = m[2]! * x + m[6]! * y + m[10]! * z + m[14]!;
      } else {
        positions[o] = x;
        positions[o + 1] = y;
        positions[o + 2] = z;
      }
      if (!Number.isFinite(positions[o]!) || !Number.isFinite(positions[o + 1]!) || !Number.isFinite(positions[o + 2]!))
        throw new RangeError(`alchemy-ao: packBvh: part ${p}, vertex ${v} is not finite (${x}, ${y}, ${z})`);
    }
    for (let i = 0; i < part.indices.length; i++) {
      const index = part.indices[i]!;
      if (!Number.isInteger(index) || index < 0 || index >= count)
        throw new RangeError(`alchemy-ao: packBvh: part ${p}, index ${i} is ${index}, outside its ${count} vertices`);
      indices[at++] = base + index;
    }
    base += count;
  });

  const buffer = new BufferGeometry();
  buffer.setAttribute('position', new BufferAttribute(positions, 3));
  buffer.setIndex(new BufferAttribute(indices, 1));
  // Not indirect: the build reorders the index so that each leaf's triangles are consecutive.
  const bvh = new MeshBVH(buffer, { strategy: SAH, maxDepth: MAX_BVH_DEPTH, indirect: false });
  const packing = new MeshBVHUniformStruct();
  try {
    packing.updateFrom(bvh);
    // Documented members (three-mesh-bvh's "Shader and Texture Packing API") its types leave out.
    const { bvhBounds, bvhContents } = packing as unknown as Record<'bvhBounds' | 'bvhContents', { image: { data: unknown } }>;
    const bounds = bvhBounds.image.data as Float32Array;
    const contents = bvhContents.image.data as Uint32Array;
    const order = buffer.index!.array as Uint32Array;
    return repack(bounds, contents, order, positions);
  } finally {
    packing.dispose();
  }
}

/**
 * three-mesh-bvh's packing (bounds: 8 floats a node; contents: 2 uints a node, a leaf's first
 * with the high half set, 0xffff0000 | count, and its first triangle; an inner node's its split
 * axis and its second child's offset from it) into ours, with the triangles in leaf order.
 */
function repack(bounds: Float32Array, contents: Uint32Array, order: Uint32Array, positions: Float32Array): PackedBvh {
  // The packing pads its arrays to square textures: the nodes are those the tree reaches.
  const nodeCount = countNodes(contents);
  if (nodeCount > MAX_INDEX) throw new RangeError(`alchemy-ao: packBvh: ${nodeCount} nodes is more than the ${MAX_INDEX} a packed BVH indexes`);
  const nodes = new Float32Array(nodeCount * 8);
  let depth = 0;
  // (node, inner nodes above it), depth first.
  const stack: [number, number][] = [[0, 0]];
  while (stack.length) {
    const [i, above] = stack.pop()!;
    for (let c = 0; c < 3; c++) {
      nodes[i * 8 + c] = bounds[i * 8 + c]!;
      nodes[i * 8 + 4 + c] = bounds[i * 8 + 4 + c]!;
    }
    const info = contents[i * 2]!;
    if (info >>> 16 === 0xffff) {
      nodes[i * 8 + 3] = -(info & 0xffff);
      nodes[i * 8 + 7] = contents[i * 2 + 1]!;
      depth = Math.max(depth, above);
    } else {
      const second = i + contents[i * 2 + 1]!;
      nodes[i * 8 + 3] = second;
      nodes[i * 8 + 7] = 0;
      stack.push([second, above + 1], [i + 1, above + 1]);
    }
  }
  const triangleCount = order.length / 3;
  const triangles = new Float32Array(triangleCount * 12);
  for (let t = 0; t < triangleCount; t++) {
    const a = order[t * 3]! * 3;
    const b = order[t * 3 + 1]! * 3;
    const c = order[t * 3 + 2]! * 3;
    for (let k = 0; k < 3; k++) {
      triangles[t * 12 + k] = positions[a + k]!;
      triangles[t * 12 + 4 + k] = positions[b + k]! - positions[a + k]!;
      triangles[t * 12 + 8 + k] = positions[c + k]! - positions[a + k]!;
    }
  }
  const min: [number, number, number] = [nodes[0]!, nodes[1]!, nodes[2]!];
  const max: [number, number, number] = [nodes[4]!, nodes[5]!, nodes[6]!];
  return { nodes, triangles, nodeCount, triangleCount, depth: Math.max(1, depth), bounds: { min, max } };
}

/** The nodes reachable from the root (the packing's arrays are padded past them). */
function countNodes(contents: Uint32Array): number {
  let count = 0;
  const stack = [0];
  while (stack.length) {
    const i = stack.pop()!;
    count = Math.max(count, i + 1);
    const info = contents[i * 2]!;
    if (info >>> 16 !== 0xffff) stack.push(i + contents[i * 2 + 1]!, i + 1);
  }
  return count;
}
