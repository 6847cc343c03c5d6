/**
 * The demo's first view of a loaded model (demo/framing.ts): a building is entered, an object is
 * seen from outside, and the radius starts at the model's scale.
 */
import { describe, expect, it } from 'vitest';
import { meshFromArrays, type MeshData } from '../../src/scene/mesh.js';
import { orbitEye } from '../../src/scene/camera.js';
import { frameModel, isInterior, radiusFor } from '../../demo/framing.js';
import { studyScenes } from '../../harness/scenes.js';

/**
 * A box 2 x 1 x 1 (centred at the origin, twice as long in x) of its six faces, or of the five
 * but `without`; `inward`: the faces wound and their normals turned towards the inside (a room),
 * else outwards (a solid block).
 */
function box(inward: boolean, without?: number): MeshData {
  const positions: number[] = [];
  const normals: number[] = [];
  const size = [1, 0.5, 0.5];
  for (let axis = 0; axis < 3; axis++) {
    for (const sign of [-1, 1]) {
      if (without === axis * 2 + (sign > 0 ? 1 : 0)) continue;
      const [u, v] = [(axis + 1) % 3, (axis + 2) % 3];
      const corner = (a: number, b: number) => {
        const p = [0, 0, 0];
        p[axis] = sign * size[axis]!;
        p[u] = a * size[u]!;
        p[v] = b * size[v]!;
        return p;
      };
      const quad = [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, -1), corner(1, 1), corner(-1, 1)];
      const n = [0, 0, 0];
      n[axis] = inward ? -sign : sign;
      for (const p of quad) {
        positions.push(...p);
        normals.push(...n);
      }
    }
  }
  return meshFromArrays({ positions, normals, name: 'box' });
}

const inside = (mesh: MeshData, point: ArrayLike<number>) => [0, 1, 2].every((c) => point[c]! > mesh.bounds.min[c]! && point[c]! < mesh.bounds.max[c]!);

describe('the demo frames a loaded model', () => {
  it('enters a closed room: the eye inside it, looking along its longer axis', () => {
    const room = box(true);
    expect(isInterior(room, [0, 0, 0])).toBe(true);
    const orbit = frameModel(room);
    expect(inside(room, orbitEye(orbit))).toBe(true);
    expect(inside(room, orbit.target)).toBe(true);
    // Along x, the longer side: the eye and the target differ in x only (and the eye's slight lift).
    const eye = orbitEye(orbit);
    expect(Math.abs(eye[0] - orbit.target[0])).toBeGreaterThan(10 * Math.abs(eye[2] - orbit.target[2]));
  });

  it('sees a solid block and an open box (the Cornell box\'s shape) from outside', () => {
    const block = box(false);
    expect(isInterior(block, [0, 0, 0])).toBe(false);
    expect(inside(block, orbitEye(frameModel(block)))).toBe(false);
    // Without its +z face: a sixth of the rays leave through it, too many for a room.
    const open = box(true, 5);
    expect(isInterior(open, [0, 0, 0])).toBe(false);
    expect(inside(open, orbitEye(frameModel(open)))).toBe(false);
  });

  it('starts the radius at a tenth of the bounding radius, to two digits', () => {
    // The 2 x 1 x 1 box: half its diagonal is sqrt(6) / 2 = 1.2247...
    expect(radiusFor(box(true))).toBe(0.12);
  });

  // The dragon left out: the largest file to parse, and one more object seen from outside.
  const shared = studyScenes(false).filter((s) => s.name !== 'room' && s.name !== 'dragon');
  it.skipIf(shared.length === 0)('enters the study\'s buildings (Sibenik, Sponza) and sees its objects from outside', () => {
    for (const scene of shared) {
      const mesh = scene.mesh();
      const building = scene.name === 'sibenik' || scene.name === 'sponza';
      const eye = orbitEye(frameModel(mesh));
      expect(inside(mesh, eye), scene.name).toBe(building);
    }
    // Five models parsed: seconds on a busy machine.
  }, 120_000);
});
