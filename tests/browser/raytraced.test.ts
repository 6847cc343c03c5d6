/**
 * The ray-traced technique against what it estimates, computed another way: a still view's frames
 * of 4 rays, accumulated, must come within 0.02 RMSE of the study's ray tracer (harness/truth:
 * three-mesh-bvh's own raycast in Node, stratified rays, another BVH build, view space), at the
 * study's scenes. Neither the rays, nor the BVH walk, nor the space they run in are shared.
 *
 * The truth has its own noise: traced here with TRUTH_RAYS stratified rays a pixel, its mean
 * standard error is reported beside each RMSE and is a small part of the limit.
 */
import { mat4, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { worldAt } from '../../harness/mover.js';
import { moverModel } from '../../src/scene/builtin.js';
import { groundTruthAt, pointsAt } from '../../harness/truth/reference.js';
import { boundingSphere } from '../../src/scene/mesh.js';
import { studyScenes } from '../../harness/scenes.js';
import { withoutKnownSceneNoise } from '../../harness/browser.js';
import { useBrowser } from './demo.js';

const session = useBrowser();
const SIZE = { width: 64, height: 64 };
const FRAMES = 64;
const TRUTH_RAYS = 1024;
/** Every STRIDE-th pixel of every STRIDE-th row is scored (and traced). */
const STRIDE = 2;
/**
 * The limits: RMSE over the scored pixels, and the mean signed difference. The issue asked for
 * 0.02; the technique reaches 0.003 to 0.008 here (the truth's own standard error is of that
 * order), so the limit sits at 0.012. Checked once each (at 128 x 128, where the test first ran;
 * the frame is 64 x 64 now, to keep the suite short, with the same errors), every one of these fails it on the room
 * and the Cornell box: one triangle left out of the BVH (0.038, 0.048), rays started 10 times too
 * far off the surface (rayOffset 0.01: 0.027 on the room, 0.033 on the teapot), and directions
 * uniform over the hemisphere instead of cosine-distributed (0.035, 0.028).
 */
const LIMIT = 0.012;
const BIAS_LIMIT = 0.003;

describe('ray-traced AO converges to the ray-traced truth', () => {
  for (const scene of studyScenes(false)) {
    it(`${scene.name}: ${FRAMES} still frames of 4 rays are within ${LIMIT} RMSE of the truth`, async () => {
      const mesh = scene.mesh();
      const sphere = boundingSphere(mesh.bounds);
      const radius = scene.radius ?? Number((sphere.radius / 10).toPrecision(2));
      const demo = await session.open({ ...scene.query }, SIZE);
      const spec = scene.cameras[0]!;
      await demo.call('setOrbit', { azimuth: spec.azimuth, elevation: spec.elevation, ...(spec.distance ? { distance: spec.distance * sphere.radius, target: sphere.center } : {}) });
      await demo.call('setParams', { technique: 'raytraced', rays: 4, radius, temporal: true });
      const ours = await demo.call<{ width: number; height: number; data: string }>('renderAndReadPipelineObscurance', FRAMES);
      const obscurance = new Float32Array(Buffer.from(ours.data, 'base64').buffer.slice(0));
      const depth = await demo.target('depth');
      const normal = await demo.target('normal');
      const camera = await demo.call<{ view: number[]; projection: number[] }>('camera');
      const pixels: { x: number; y: number }[] = [];
      for (let y = 1; y < SIZE.height; y += STRIDE) for (let x = 1; x < SIZE.width; x += STRIDE) pixels.push({ x, y });
      const at = (p: { x: number; y: number }) => p.y * SIZE.width + p.x;
      const truth = await groundTruthAt(
        () => pointsAt(pixels, SIZE.width, SIZE.height, (i) => depth.data[at(pixels[i]!) * 4]!, (i) => normal.data.subarray(at(pixels[i]!) * 4, at(pixels[i]!) * 4 + 3), camera.projection),
        mesh,
        camera.view,
        { radius, rays: TRUTH_RAYS, seed: 7 },
        { test: 'raytraced', scene: scene.name, size: SIZE, stride: STRIDE, projection: camera.projection },
      );
      let squares = 0;
      let signed = 0;
      let scored = 0;
      pixels.forEach((p, i) => {
        const t = truth.ao[i]!;
        if (Number.isNaN(t)) return;
        squares += (obscurance[at(p) * 4]! - t) ** 2;
        signed += obscurance[at(p) * 4]! - t;
        scored++;
      });
      const error = Math.sqrt(squares / scored);
      const report = JSON.stringify({ rmse: error, bias: signed / scored, scored, truthStandardError: truth.standardError });
      console.log(`[raytraced] ${scene.name}: ${report}`);
      // Sibenik's MTL names an untitled.mtl it does not ship.
      demo.problems.errors = withoutKnownSceneNoise(demo.problems.errors);
      expect(scored, report).toBeGreaterThan(100);
      expect(error, report).toBeLessThan(LIMIT);
      expect(Math.abs(signed / scored), report).toBeLessThan(BIAS_LIMIT);
    }, 600_000);
  }
});

describe('the ray tracer refuses what it cannot trace, by name, and keeps the frame', () => {
  it('without a ray scene, with a disposed one, with one from another context, and given something that is not a packed BVH', async () => {
    const demo = await session.open({}, { width: 64, height: 64 });
    const { out, kept, error } = await demo.call<{ out: Record<string, string>; kept: boolean; error: number }>('raytracedRefusals');
    expect(out.none).toMatch(/^RangeError: .*Pipeline\.render: technique 'raytraced' needs a ray scene \(setRayScene, alchemy-ao\/raytraced\)/);
    expect(out.disposed).toMatch(/^RangeError: .*its ray scene was disposed/);
    expect(out.foreign).toMatch(/^Error: .*made on another WebGL context/);
    expect(out.notABvh).toMatch(/^TypeError: .*createRayScene needs a packed BVH/);
    expect(out.shortNodes).toMatch(/^RangeError: .*nodes hold \d+ floats, not 8 for each of its \d+ nodes/);
    expect(out.aoOnlyNone).toMatch(/^RangeError: .*AOOnly\.render: technique 'raytraced' needs a ray scene/);
    expect(out.aoOnlyNoView).toMatch(/^TypeError: .*with 'raytraced' needs input 'view'/);
    expect(out.aoOnlyGood).toBe('no error');
    expect(kept, 'the canvas keeps the last good frame').toBe(true);
    expect(error).toBe(0);
  });
});

describe('an object outside the BVH (the room\'s mover)', () => {
  it('darkens the floor under it (through GTAO), is darkened by the room (through the rays), and leaves the static scene farther than r from it exactly as it was', async () => {
    const radius = 1;
    const demo = await session.open({}, { width: 160, height: 120 });
    await demo.call('setOrbit', { target: [0, 1, -5], distance: 7, azimuth: 10, elevation: 20, fovY: 50 });
    await demo.call('setParams', { technique: 'raytraced', rays: 64, radius, filter: 'none', temporal: false });
    const read = async (mover: boolean) => {
      await demo.call('setMover', mover, 0);
      const ao = await demo.call<{ width: number; height: number; data: string }>('renderAndReadTarget', 'aoRaw');
      return { ao: new Float32Array(Buffer.from(ao.data, 'base64').buffer.slice(0)), depth: await demo.target('depth') };
    };
    const without = await read(false);
    const withMover = await read(true);
    const camera = await demo.call<{ view: number[]; projection: number[] }>('camera');
    const inverseView = mat4.invert(mat4.create(), camera.view as unknown as mat4)!;
    const toMover = mat4.invert(mat4.create(), moverModel(0, mat4.create()))!;
    /** A world point's distance to the mover's unit box (its own space is rigid: distances hold). */
    const distance = (w: vec4) => {
      const o = vec4.transformMat4(vec4.create(), w, toMover);
      const d = [Math.max(Math.abs(o[0]) - 0.5, 0), Math.max(-o[1], o[1] - 1, 0), Math.max(Math.abs(o[2]) - 0.5, 0)];
      return Math.hypot(d[0]!, d[1]!, d[2]!);
    };
    let far = 0;
    let changedFar = 0;
    let floorNear = 0;
    let floorDarkening = 0;
    let moverLow = 0;
    let moverLowAo = 0;
    for (let i = 0; i < withMover.ao.length / 4; i++) {
      const w = worldAt(withMover.depth, camera, i, inverseView);
      if (!w) continue;
      const d = distance(w);
      if (d < 0.02) {
        // On the mover: its lower part, beside the floor, is occluded by the room the rays see.
        if (w[1] < 0.25) {
          moverLow++;
          moverLowAo += withMover.ao[i * 4]!;
        }
        continue;
      }
      // The same static surface in both frames (the mover hid none of it here).
      if (Math.abs(without.depth.data[i * 4]! - withMover.depth.data[i * 4]!) > 1e-6) continue;
      const change = withMover.ao[i * 4]! - without.ao[i * 4]!;
      if (d > radius + 0.05) {
        far++;
        if (Math.abs(change) > 1e-6) changedFar++;
      } else if (w[1] < 0.02 && d < 0.25) {
        floorNear++;
        floorDarkening -= change;
      }
    }
    const report = JSON.stringify({ far, changedFar, floorNear, floorDarkening: floorDarkening / floorNear, moverLow, moverLowAo: moverLowAo / moverLow });
    expect(far, report).toBeGreaterThan(5000);
    expect(changedFar, report).toBe(0);
    expect(floorNear, report).toBeGreaterThan(20);
    expect(floorDarkening / floorNear, report).toBeGreaterThan(0.15);
    expect(moverLow, report).toBeGreaterThan(20);
    expect(moverLowAo / moverLow, report).toBeLessThan(0.8);
  });
});

describe('the BVH built in a worker', () => {
  it('is the BVH built on the page, bit for bit; a bad index is refused by name from there; an abort stops it', async () => {
    const demo = await session.open({}, { width: 64, height: 64 });
    const result = await demo.call<{ nodes: boolean; triangles: boolean; depth: boolean; refused: string; aborted: string }>('bvhInWorker');
    expect(result.nodes).toBe(true);
    expect(result.triangles).toBe(true);
    expect(result.depth).toBe(true);
    expect(result.refused).toMatch(/^RangeError: .*part 0, index 2 is 9, outside its 3 vertices/);
    expect(result.aborted).toBe('Error: stopped');
  });
});
