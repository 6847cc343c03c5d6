/**
 * A three.js scene graph as the ray tracer's geometry: every visible mesh's triangles, each with
 * its world matrix, for packBvh. Types only from three: it reads the fields every Mesh has.
 */
import type { Object3D } from 'three';
import type { RayGeometry } from './bvh.js';

interface MeshLike extends Object3D {
  isMesh: true;
  isSkinnedMesh?: boolean;
  isInstancedMesh?: boolean;
  geometry: { attributes: { position?: { array: ArrayLike<number>; itemSize: number; count: number } }; index: { array: ArrayLike<number> } | null };
}

/**
 * The triangles of the meshes under `root` that `include` keeps (default: every visible mesh that is
 * not skinned and not instanced: the static scene), in world space. Call `root.updateMatrixWorld()`
 * first if it has not been rendered yet. Throws RangeError for a position attribute that is not xyz.
 */
export function objectGeometry(root: Object3D, include: (mesh: Object3D) => boolean = (mesh) => mesh.visible): RayGeometry[] {
  const parts: RayGeometry[] = [];
  root.traverseVisible((object) => {
    const mesh = object as MeshLike;
    if (mesh.isMesh !== true || mesh.isSkinnedMesh === true || mesh.isInstancedMesh === true || !include(mesh)) return;
    const position = mesh.geometry.attributes.position;
    if (!position) return;
    if (position.itemSize !== 3)
      throw new RangeError(`alchemy-ao: objectGeometry: mesh '${mesh.name || mesh.uuid}' has a position attribute of ${position.itemSize} components, not 3`);
    const indices = mesh.geometry.index?.array ?? Uint32Array.from({ length: position.count - (position.count % 3) }, (_, i) => i);
    if (indices.length < 3) return;
    parts.push({ positions: position.array, indices, matrix: mesh.matrixWorld.elements });
  });
  return parts;
}
