/**
 * The page `npm run bench` drives (scripts/bench.ts): one scene, one fixed camera, and
 * window.alchemyBench to time alchemy-ao's passes (GPU timer queries, and readPixels-synced wall
 * time per frame) and the floor pass beside them.
 */
import {
  buildRoom,
  boundingSphere,
  createFullscreenPass,
  createFullscreenTriangle,
  createGpuScene,
  createGpuTimer,
  createAlchemyPass,
  createPipeline,
  createSeparableBlurPass,
  defaultParams,
  loadObj,
  orbitAround,
  orbitCamera,
  ROOM,
  withParams,
  type Camera,
  type GpuScene,
  type Params,
} from 'alchemy-ao';
import { createResources } from '../src/gl/resources.js';
import { createHemispherePass } from '../src/passes/hemisphere.js';
import { alchemyDefines } from '../src/passes/alchemy.js';
import { alchemyUniforms } from '../src/uniforms.js';
import { createTargets } from '../src/gl/targets.js';
import { canvasToPngBase64 } from '../tools/encode.js';
import floorFragment from './floor.frag.glsl?raw';

const canvas = document.getElementById('canvas') as HTMLCanvasElement;
const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: false })!;
const timer = createGpuTimer(gl);
const pixel = new Uint8Array(4);
const sync = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
const idle = () => new Promise((resolve) => setTimeout(resolve, 0));

let state: { scene: GpuScene; camera: Camera; pipeline: ReturnType<typeof createPipeline> } | undefined;

/** Waits until every timed frame has its answer, then returns them all. */
async function drainTimer(): Promise<ReadonlyMap<string, number>[]> {
  const frames: ReadonlyMap<string, number>[] = [];
  for (let tries = 0; timer.pending > 0 && tries < 2000; tries++) {
    timer.endFrame();
    frames.push(...timer.drain());
    await idle();
  }
  frames.push(...timer.drain());
  return frames;
}

async function time(frames: number, warmup: number, draw: () => void): Promise<{ passes: Record<string, number[]>; wall: number[] }> {
  for (let i = 0; i < warmup; i++) draw();
  sync();
  await drainTimer();
  const wall: number[] = [];
  for (let i = 0; i < frames; i++) {
    const start = performance.now();
    draw();
    sync();
    wall.push(performance.now() - start);
  }
  const passes: Record<string, number[]> = {};
  for (const frame of await drainTimer()) for (const [label, ms] of frame) (passes[label] ??= []).push(ms);
  return { passes, wall };
}

const api = {
  info: () => {
    const debug = gl.getExtension('WEBGL_debug_renderer_info');
    return {
      renderer: String(gl.getParameter(debug ? debug.UNMASKED_RENDERER_WEBGL : gl.RENDERER)),
      vendor: String(gl.getParameter(debug ? debug.UNMASKED_VENDOR_WEBGL : gl.VENDOR)),
      browser: navigator.userAgent,
      timerQueries: timer.available,
    };
  },
  async setup(width: number, height: number, objUrl?: string) {
    canvas.width = width;
    canvas.height = height;
    const model = objUrl ? await loadObj(objUrl) : { mesh: buildRoom(), images: new Map() };
    const orbit = objUrl ? orbitAround(model.mesh.bounds) : ROOM.orbit;
    const camera = orbitCamera(orbit, width / height, boundingSphere(model.mesh.bounds).radius);
    state?.pipeline.dispose();
    state?.scene.dispose();
    state = { scene: createGpuScene(gl, model.mesh, model.images), camera, pipeline: createPipeline(gl, width, height) };
    const triangles = model.mesh.groups.reduce((sum, g) => sum + g.indices.length / 3, 0);
    return { triangles };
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
    const frame = { params: defaultParams(), camera };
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
   * Speed work's A/B: pass variants timed against each other on the frame's own G-buffer, a few
   * frames of each in turn, `rounds` times over. kind 'ao': Alchemy fragment sources (same
   * defines and uniforms as shaders/alchemy.frag.glsl), timed alone. kind 'blur': separable
   * filter sources (as shaders/separable-blur.frag.glsl), timed over both directions of the
   * default bilateral on the default Alchemy output. Returns each variant's GPU ms per frame.
   */
  async variants(kind: 'ao' | 'blur', sources: string[], frames: number, warmup: number, rounds: number) {
    const { scene, camera, pipeline } = state!;
    const params = defaultParams();
    const frame = { params, camera };
    pipeline.render(scene, camera, params);
    const resources = createResources(gl);
    const targets = createTargets(gl, resources, {
      raw: { format: 'rg32f', linear: true, doc: 'the AO (variant) output' },
      blurH: { format: 'rg32f', linear: true, doc: 'the blur variant\'s horizontal pass' },
      out: { format: 'r8', doc: 'the blur variant\'s output' },
    });
    targets.resize(pipeline.width, pipeline.height);
    const into = (name: 'raw' | 'blurH' | 'out') => ({ framebuffer: targets.framebuffer([name]), width: targets.width, height: targets.height });
    const output = { raw: into('raw'), blurH: into('blurH'), out: into('out') };
    const triangle = createFullscreenTriangle(gl);
    const gbuffer = { depth: pipeline.depthTexture, normal: pipeline.normalTexture };
    const aoPass = (fragment: string, name: string) =>
      createHemispherePass(gl, triangle, { name, fragment, uniforms: (f) => ({ ...alchemyUniforms(f.params, f.camera) }), defines: (f) => alchemyDefines(f.params) });
    const disposers: (() => void)[] = [];
    const draws: (() => void)[] = [];
    if (kind === 'ao') {
      for (const [i, fragment] of sources.entries()) {
        const pass = aoPass(fragment, `variant-${i}`);
        disposers.push(() => pass.dispose());
        draws.push(() => pass.render({ ...gbuffer, output: output.raw }, frame));
      }
    } else {
      const ao = createAlchemyPass(gl, triangle);
      disposers.push(() => ao.dispose());
      ao.render({ ...gbuffer, output: output.raw }, frame);
      const common = { normal: pipeline.normalTexture, edgeAware: true };
      for (const fragment of sources) {
        const pass = createSeparableBlurPass(gl, triangle, fragment);
        disposers.push(() => pass.dispose());
        draws.push(() => {
          pass.render({ ...common, ao: targets.textures.raw, aoLinear: targets.linear.raw, direction: 'horizontal', output: output.blurH }, frame);
          pass.render({ ...common, ao: targets.textures.blurH, aoLinear: targets.linear.blurH, direction: 'vertical', output: output.out }, frame);
        });
      }
    }
    const out = draws.map(() => [] as number[]);
    for (let round = 0; round < rounds; round++) {
      for (const [i, draw] of draws.entries()) {
        const result = await time(frames, warmup, () => {
          timer.begin('variant');
          draw();
          timer.end();
          timer.endFrame();
        });
        out[i]!.push(...(result.passes.variant ?? []));
      }
    }
    for (const dispose of disposers) dispose();
    triangle.dispose();
    resources.dispose();
    return out;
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
  /** The obscurance the frame shades with, at the same pixels as gbufferSamples. */
  aoSamples(patch: Partial<Params>, stride: number) {
    const { scene, camera, pipeline } = state!;
    const params = withParams(defaultParams(), patch);
    pipeline.render(scene, camera, params);
    const ao = pipeline.readObscurance();
    const out: number[] = [];
    for (let y = stride >> 1; y < pipeline.height; y += stride) for (let x = stride >> 1; x < pipeline.width; x += stride) out.push(ao[(y * pipeline.width + x) * 4]!);
    return out;
  },
  /** The current frame's obscurance as the shading pass shows it (aoBlurred view), PNG base64. */
  async aoImage(patch: Partial<Params>) {
    const { scene, camera, pipeline } = state!;
    pipeline.render(scene, camera, withParams(defaultParams(), { ...patch, debugView: 'aoBlurred' }));
    return canvasToPngBase64(canvas);
  },
};

Object.assign(window, { alchemyBench: api, alchemyBenchReady: true });
