/** The three.js pass's word that nothing moved (src/three/stillness.ts), on scene graphs built here. */
import { BoxGeometry, InstancedMesh, Matrix4, Mesh, MeshBasicMaterial, Scene } from 'three';
import { describe, expect, it } from 'vitest';
import { createStillness } from '../../src/three/stillness.js';

describe("the three.js pass's stillness", () => {
  const frame = (scene: Scene, stillness: (scene: Scene) => boolean) => {
    scene.updateMatrixWorld();
    return stillness(scene);
  };

  it('is still only when the same meshes hold the same matrices and geometry as the last frame', () => {
    const scene = new Scene();
    const material = new MeshBasicMaterial();
    const a = new Mesh(new BoxGeometry(), material);
    const b = new Mesh(new BoxGeometry(), material);
    scene.add(a, b);
    const stillness = createStillness();
    expect(frame(scene, stillness), 'the first frame has nothing to compare with').toBe(false);
    expect(frame(scene, stillness)).toBe(true);
    a.position.x += 0.5;
    expect(frame(scene, stillness), 'a mesh moved').toBe(false);
    expect(frame(scene, stillness)).toBe(true);
    b.visible = false;
    expect(frame(scene, stillness), 'a mesh hidden').toBe(false);
    expect(frame(scene, stillness)).toBe(true);
    b.visible = true;
    expect(frame(scene, stillness), 'a mesh shown again').toBe(false);
    a.geometry.attributes.position!.needsUpdate = true;
    expect(frame(scene, stillness), 'its vertices rewritten').toBe(false);
    expect(frame(scene, stillness)).toBe(true);
    scene.remove(a);
    scene.add(a);
    expect(frame(scene, stillness), 'the same meshes in another order').toBe(false);
    a.morphTargetInfluences = [0.5];
    expect(frame(scene, stillness), 'a morphed mesh may move every frame').toBe(false);
    expect(frame(scene, stillness)).toBe(false);
    a.morphTargetInfluences = [0];
    frame(scene, stillness);
    expect(frame(scene, stillness)).toBe(true);
  });

  it("sees an instanced mesh's matrices change", () => {
    const scene = new Scene();
    const many = new InstancedMesh(new BoxGeometry(), new MeshBasicMaterial(), 4);
    scene.add(many);
    const stillness = createStillness();
    frame(scene, stillness);
    expect(frame(scene, stillness)).toBe(true);
    many.setMatrixAt(2, new Matrix4().makeTranslation(1, 0, 0));
    many.instanceMatrix.needsUpdate = true;
    expect(frame(scene, stillness)).toBe(false);
    expect(frame(scene, stillness)).toBe(true);
    many.count = 3;
    expect(frame(scene, stillness), 'fewer instances drawn').toBe(false);
  });
});
