/**
 * The page `npm run bench` drives (bench/run.ts): one scene, one fixed camera, and
 * window.alchemyBench to time alchemy-ao's passes (GPU timer queries, and readPixels-synced wall
 * time per frame) and the floor pass beside them.
 */
import { boundingSphere, createFullscreenPass, createFullscreenTriangle, createGpuScene, createGpuTimer, createPipeline, defaultParams, describeContext, withParams, type Camera, type GpuScene, type Params } from 'alchemy-ao';
import { buildRoom, loadObj, orbitAround, orbitCamera, ROOM } from 'alchemy-ao/scene';
import { createResources, createTargets } from 'alchemy-ao/internals';
import { createRayScene, meshGeometry, packBvh, type RayScene } from 'alchemy-ao/raytraced';
import { canvasToPngBase64 } from '../harness/in-page/encode.js';
import { byLabel, settleTimer } from '../harness/in-page/timing.js';
import floorFragment from './floor.frag.glsl?raw';

const canvas = document.getElementById('canvas') as HTMLCanvasElement;
const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: false })!;
const timer = createGpuTimer(gl);
const pixel = new Uint8Array(4);
const sync = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
const idle = () => new Promise((resolve) => setTimeout(resolve, 0));

let state: { scene: GpuScene; camera: Camera; pipeline: ReturnType<typeof createPipeline>; rays: RayScene } | undefined;
/** The obscurance the frame shades with, for the RMSE column (from the public obscurance stage). */
/** Frames to render before reading what a configuration shows: one, or with temporal accumulation a still camera's converged history (2 / alpha frames). */
const framesToShow = (params: Params) => (params.temporal ? Math.ceil(2 / params.temporalBlend) : 1);

async function time(frames: number, warmup: number, draw: () => void): Promise<{ passes: Record<string, number[]>; wall: number[] }> {
  for (let i = 0; i < warmup; i++) draw();
  sync();
  await settleTimer(timer);
  const wall: number[] = [];
  for (let i = 0; i < frames; i++) {
    const start = performance.now();
    draw();
    sync();
    wall.push(performance.now() - start);
  }
  return { passes: byLabel(await settleTimer(timer)), wall };
}

const api = {
  info: () => {
    const { renderer, vendor } = describeContext(gl);
    return { renderer, vendor, browser: navigator.userAgent, timerQueries: timer.available };
  },
  async setup(width: number, height: number, objUrl?: string) {
    canvas.width = width;
    canvas.height = height;
    const model = objUrl ? await loadObj(objUrl) : { mesh: buildRoom(), images: new Map() };
    const orbit = objUrl ? orbitAround(model.mesh.bounds) : ROOM.orbit;
    const camera = orbitCamera(orbit, width / height, boundingSphere(model.mesh.bounds).radius);
    state?.pipeline.dispose();
    state?.scene.dispose();
    state?.rays.dispose();
    // The ray tracer's BVH, built on this thread as the demo builds it, and its upload, timed.
    const started = performance.now();
    const bvh = packBvh(meshGeometry(model.mesh));
    const built = performance.now();
    const rays = createRayScene(gl, bvh);
    sync();
    const uploaded = performance.now();
    state = { scene: createGpuScene(gl, model.mesh, model.images), camera, pipeline: createPipeline(gl, width, height), rays };
    state.pipeline.setRayScene(rays);
    const triangles = model.mesh.groups.reduce((sum, g) => sum + g.indices.length / 3, 0);
    return { triangles, bvh: { buildMs: built - started, uploadMs: uploaded - built, bytes: rays.bytes, nodes: rays.nodeCount } };
  },
  /** Times the full frame with these settings: GPU ms per pass, and wall ms per synced frame. */
  async run(patch: Partial<Params>, frames: number, warmup: number) {
    const { scene, camera, pipeline } = state!;
    const params = withParams(defaultParams(), patch);
    return time(frames, warmup, () => pipeline.render(scene, camera, params, undefined, timer));
  },
  /** Times the floor pass with `fetches` depth reads per pixel (a loop, or `unrolled`), on the frame's own depth target. */
  async floor(fetches: number, frames: number, warmup: number, unrolled = false) {
    const { scene, camera, pipeline } = state!;
    pipeline.render(scene, camera, defaultParams());
    const resources = createResources(gl);
    const targets = createTargets(gl, resources, { floor: { format: 'r8', doc: 'the floor pass output' } });
    targets.resize(pipeline.width, pipeline.height);
    const framebuffer = targets.framebuffer(['floor']);
    const triangle = createFullscreenTriangle(gl);
    const pass = createFullscreenPass<{ output: { framebuffer: WebGLFramebuffer; width: number; height: number } }>(gl, triangle, {
      name: 'bench-floor',
      fragment: floorFragment,
      defines: () => ({ FETCHES: fetches, UNROLLED: unrolled }),
      uniforms: () => ({ uDepth: pipeline.depthTexture }),
    });
    const frame = { camera };
    const result = await time(frames, warmup, () => {
      timer.begin(`floor${fetches}${unrolled ? ' unrolled' : ''}`);
      pass.render({ output: { framebuffer, width: targets.width, height: targets.height } }, frame);
      timer.end();
      timer.endFrame();
    });
    pass.dispose();
    triangle.dispose();
    resources.dispose();
    return result;
  },
  /**
   * The G-buffer at every `stride`-th pixel of each `stride`-th row (GL order, from stride / 2),
   * with the camera: what the ray-traced reference needs for the RMSE column.
   */
  gbufferSamples(stride: number) {
    const { scene, camera, pipeline } = state!;
    pipeline.render(scene, camera, defaultParams());
    const depth = pipeline.readTarget('depth');
    const normal = pipeline.readTarget('normal');
    const z: number[] = [];
    const n: number[] = [];
    const pixels: { x: number; y: number }[] = [];
    for (let y = stride >> 1; y < pipeline.height; y += stride) {
      for (let x = stride >> 1; x < pipeline.width; x += stride) {
        const i = y * pipeline.width + x;
        pixels.push({ x, y });
        z.push(depth[i * 4]!);
        n.push(normal[i * 4]!, normal[i * 4 + 1]!, normal[i * 4 + 2]!);
      }
    }
    return { pixels, z, n, view: Array.from(camera.view), projection: Array.from(camera.projection), width: pipeline.width, height: pipeline.height };
  },
  /** The obscurance the frame shades with, at the same pixels as gbufferSamples (with temporal accumulation, once its history has filled). */
  aoSamples(patch: Partial<Params>, stride: number) {
    const { scene, camera, pipeline } = state!;
    const params = withParams(defaultParams(), patch);
    for (let i = 0; i < framesToShow(params); i++) pipeline.render(scene, camera, params);
    const ao = pipeline.readObscurance();
    const out: number[] = [];
    for (let y = stride >> 1; y < pipeline.height; y += stride) for (let x = stride >> 1; x < pipeline.width; x += stride) out.push(ao[(y * pipeline.width + x) * 4]!);
    return out;
  },
  /** The current frame's obscurance as the shading pass shows it (aoBlurred view), PNG base64. */
  async aoImage(patch: Partial<Params>) {
    const { scene, camera, pipeline } = state!;
    const params = withParams(defaultParams(), { ...patch, debugView: 'aoBlurred' });
    for (let i = 0; i < framesToShow(params); i++) pipeline.render(scene, camera, params);
    return canvasToPngBase64(canvas);
  },
};

Object.assign(window, { alchemyBench: api, alchemyBenchReady: true });
