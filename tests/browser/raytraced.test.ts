/**
 * The ray-traced technique against what it estimates, computed another way: a still view's frames
 * of 4 rays, accumulated, must come within 0.02 RMSE of the study's ray tracer (harness/truth:
 * three-mesh-bvh's own raycast in Node, stratified rays, another BVH build, view space), at the
 * study's scenes. Neither the rays, nor the BVH walk, nor the space they run in are shared.
 *
 * The truth has its own noise: traced here with TRUTH_RAYS stratified rays a pixel, its mean
 * standard error is reported beside each RMSE and is a small part of the limit.
 */
import { describe, expect, it } from 'vitest';
import { groundTruthAt, pointsAt } from '../../harness/truth/reference.js';
import { boundingSphere } from '../../src/scene/mesh.js';
import { studyScenes } from '../../harness/scenes.js';
import { withoutKnownSceneNoise } from '../../harness/browser.js';
import { useBrowser } from './demo.js';

const session = useBrowser();
const SIZE = { width: 128, height: 128 };
const FRAMES = 64;
const TRUTH_RAYS = 1024;
/** Every STRIDE-th pixel of every STRIDE-th row is scored (and traced). */
const STRIDE = 3;
/**
 * The limits: RMSE over the scored pixels, and the mean signed difference. The issue asked for
 * 0.02; the technique reaches 0.003 to 0.008 here (the truth's own standard error is of that
 * order), so the limit sits at 0.012. Checked once each, every one of these fails it on the room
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
    expect(out.none).toMatch(/^RangeError: .*Pipeline\.render: technique 'raytraced' needs a ray scene: build one with packBvh and createRayScene/);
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
