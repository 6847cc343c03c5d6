/**
 * Whether anything the pass draws moved since the last frame, as far as three's scene graph can
 * tell: the same visible meshes in the same order, each with the same world matrix and the same
 * geometry (its position attribute's version, and an instanced mesh's matrices'), none skinned or
 * morphed. The camera is compared by the temporal stage itself. What the graph cannot show (a
 * vertex shader that moves its vertices, a displacement map that changes) wants resetHistory().
 *
 * A still view is what lets the ray tracer average its frames without limit and the bitmask
 * refine its masks (AOOnlyInputs.still); a view called still that is not would keep a stale
 * history, so anything the check cannot compare counts as moving.
 */
import type { InstancedMesh, Mesh, Object3D, SkinnedMesh } from 'three';

export function createStillness(): (scene: Object3D) => boolean {
  const objects: Object3D[] = [];
  /** 16 numbers a mesh, then its two versions, in the order the last frame met them. */
  const state: number[] = [];
  let count = 0;
  // The frame's verdict and place, kept here so that the callbacks below are made once.
  let still = true;
  let i = 0;
  const same = (at: number, value: number) => {
    if (state[at] !== value) {
      state[at] = value;
      still = false;
    }
  };
  const visit = (object: Object3D) => {
    const mesh = object as Mesh & Partial<Pick<SkinnedMesh, 'isSkinnedMesh'>> & Partial<Pick<InstancedMesh, 'instanceMatrix'>>;
    if (!mesh.isMesh) return;
    if (mesh.isSkinnedMesh || mesh.morphTargetInfluences?.some((w) => w !== 0)) still = false;
    if (objects[i] !== mesh) {
      objects[i] = mesh;
      still = false;
    }
    const at = i * 18;
    const e = mesh.matrixWorld.elements;
    for (let k = 0; k < 16; k++) same(at + k, e[k]!);
    // An interleaved attribute counts its versions on the buffer it shares.
    const position = mesh.geometry?.attributes.position as { version?: number; data?: { version: number } } | undefined;
    same(at + 16, position?.version ?? position?.data?.version ?? -1);
    same(at + 17, mesh.instanceMatrix ? mesh.instanceMatrix.version * 65536 + mesh.count : -1);
    i++;
  };
  return (scene) => {
    still = true;
    i = 0;
    scene.traverseVisible(visit);
    if (i !== count) still = false;
    count = i;
    objects.length = i;
    state.length = i * 18;
    return still;
  };
}
