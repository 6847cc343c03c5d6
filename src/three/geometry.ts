/**
 * alchemy-ao's meshes (its OBJ and PLY loaders, its built-in scenes) as three geometry: one
 * indexed BufferGeometry with a group per material, so a three app can show what alchemy-ao
 * loads, and the examples, bench and tests build their three scenes one way.
 */
import { BufferAttribute, BufferGeometry } from 'three';
import type { MeshData } from 'alchemy-ao';

/** `mesh` as a BufferGeometry: positions, normals (computed when the mesh has none), uvs when it has them, and one group per material. */
export function toBufferGeometry(mesh: Pick<MeshData, 'positions' | 'groups'> & Partial<Pick<MeshData, 'normals' | 'uvs'>>): BufferGeometry {
  const geometry = new BufferGeometry();
  const vertices = mesh.positions.length / 3;
  geometry.setAttribute('position', new BufferAttribute(mesh.positions, 3));
  if (mesh.uvs && mesh.uvs.length === vertices * 2) geometry.setAttribute('uv', new BufferAttribute(mesh.uvs, 2));
  const indices = new Uint32Array(mesh.groups.reduce((n, g) => n + g.indices.length, 0));
  let start = 0;
  for (const group of mesh.groups) {
    indices.set(group.indices, start);
    geometry.addGroup(start, group.indices.length, group.material);
    start += group.indices.length;
  }
  geometry.setIndex(new BufferAttribute(indices, 1));
  if (mesh.normals && mesh.normals.length === mesh.positions.length) geometry.setAttribute('normal', new BufferAttribute(mesh.normals, 3));
  else geometry.computeVertexNormals();
  return geometry;
}
