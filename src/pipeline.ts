/**
 * The frame, as data and then as code. TARGETS declares every texture the frame writes (format
 * and what each channel holds, in which space); render() runs the passes in order:
 *
 *   G-buffer -> AO (GTAO, the bitmask, Alchemy, Crytek or the ray tracer) -> filter (H then V when separable) [-> temporal] -> shade
 *
 * At half resolution the AO and filter run on a downsampled G-buffer and are upsampled before
 * shading; with AO off neither runs. With temporal accumulation the G-buffer also writes motion
 * vectors and the filtered obscurance is blended with the last frame's (src/temporal/).
 * Everything between the G-buffer and the shading is the AO frame (src/ao-frame.ts), which the
 * AO-only mode (src/ao-only.ts) runs too. The demo's overlay is drawn in the DOM, over the canvas.
 *
 * With a guard band (src/guard-band.ts) every target is larger than the viewport by the band on
 * each side and every pass sees a widened projection; the AO, filter and temporal passes draw
 * only the viewport and what the filter reads, and the shading pass maps the viewport back.
 *
 * The pipeline owns the targets, the shared full-screen triangle and the passes, and deletes all
 * of them in dispose(). It never touches the canvas beyond drawing into it, and never listens to
 * its events: after a context loss, the app creates a new pipeline.
 */
import { mat4Create } from './math.js';
import { createFullscreenTriangle } from './gl/fullscreen.js';
import type { GpuTimer } from './gl/timer.js';
import { buildOwned, checkFrameSize, createLifecycle } from './gl/lifecycle.js';
import { readTextureAsync } from './gl/readback.js';
import { createResources } from './gl/resources.js';
import { createConstantTexture, createTargets, type Rect, type TargetSpec } from './gl/targets.js';
import { guardBandCamera, guardPixels, viewportRegion } from './guard-band.js';
import { AO_FRAME_TARGETS, createAOFrame, EVERY_FEATURE } from './ao-frame.js';
import { createParamsCheck, type Params } from './params.js';
import { createGBufferPass, objectsOf, type SceneInput } from './passes/gbuffer.js';
import { createShadingPass } from './passes/shading.js';
import type { Output } from './passes/types.js';
import type { RayTracedScene } from './techniques/passes.js';
import type { Camera } from './scene/camera.js';
import type { GpuScene } from './scene/gpu.js';
import type { MotionInputs } from './passes/gbuffer.js';

export const TARGETS = {
  depth: { format: 'r32f', doc: 'view-space z, negative in front of the camera; 0 = background' },
  normal: { format: 'normal8', doc: 'rgb unit view-space normal facing the camera, packed (12-bit octahedral); a Blinn-Phong exponent, log scale' },
  albedo: { format: 'srgba8', doc: 'rgb albedo (Kd x diffuse map), stored sRGB, read linear; a specular intensity' },
  zbuffer: { format: 'depth24', doc: 'hardware depth for the G-buffer depth test only' },
  motion: {
    format: 'rgba16f',
    doc: "temporal only: rg this frame's texture coordinate minus last frame's for the surface drawn here, b its view z last frame",
  },
  ...AO_FRAME_TARGETS,
} as const satisfies Record<string, TargetSpec>;

export type TargetName = keyof typeof TARGETS;
/** The targets that read back as colour: not the depth buffer. */
export type ColourTargetName = Exclude<TargetName, 'zbuffer'>;

export interface Pipeline {
  /** Resizes every target to a viewport of width x height (plus the guard band); does nothing when the size is unchanged. */
  resize(width: number, height: number): void;
  /**
   * Renders one frame of `scene` (one GpuScene, or several objects each placed by its own model
   * matrix) seen by `camera` into `output` (default: the canvas). With a `timer`, each pass is
   * timed on the GPU under its name.
   */
  render(scene: SceneInput, camera: Camera, params: Params, output?: Output, timer?: GpuTimer): void;
  /** Temporal accumulation starts again at the next frame: call it on a camera cut. */
  resetHistory(): void;
  /**
   * The static scene the 'raytraced' technique traces, in world space (createRayScene from
   * alchemy-ao/raytraced), or undefined to drop it. The pipeline never disposes it; a frame with
   * 'raytraced' and no live ray scene throws before it draws anything.
   *
   * `traced`: the objects whose triangles it holds. Every other object a frame draws (a moving
   * one, one added later) is seen by the rays as a receiver only, and occludes through GTAO
   * instead, its visibility multiplied into the traced one. Omitted: every object is traced.
   */
  setRayScene(scene: RayTracedScene | undefined, traced?: readonly GpuScene[]): void;
  /** Reads the obscurance the last frame shaded with, over the viewport (r of 4 floats per pixel, rows bottom-up; 1 everywhere with AO off, and before the first frame after a resize). */
  readObscurance(): Float32Array;
  /**
   * Reads a target back over the viewport (its guard band left out) as 4 floats per pixel, rows
   * bottom-up (GL order). It stalls the GPU: for tests and tools, not for every frame.
   */
  readTarget(name: ColourTargetName): Float32Array;
  /**
   * readObscurance without the stall: the texels are those of the last frame, copied on the GPU's
   * side; the promise resolves once the copy is done, and the page keeps drawing meanwhile. It
   * rejects with ContextLostError when the context is lost first.
   */
  readObscuranceAsync(): Promise<Float32Array>;
  /** readTarget without the stall, as readObscuranceAsync. */
  readTargetAsync(name: ColourTargetName): Promise<Float32Array>;
  /** The viewport's size: the frame drawn into the output. */
  readonly width: number;
  readonly height: number;
  /**
   * Pixels the last frame's G-buffer reached past the viewport on every side (the `guardBand`
   * setting): its targets are (width + 2 guard) x (height + 2 guard), the viewport at (guard,
   * guard), drawn with `guardBandCamera`'s projection. 0 without a band.
   */
  readonly guard: number;
  /** The view-space z target (R32F, 0 = background; with its guard band), for passes an app adds after the G-buffer. */
  readonly depthTexture: WebGLTexture;
  /** The view-space normal target (RGBA8, a packed unit normal: shaders/chunks/normal.glsl), likewise. */
  readonly normalTexture: WebGLTexture;
  /** Deletes every GL object the pipeline created. */
  dispose(): void;
}

/** Throws TypeError or RangeError for a camera whose view or projection is not 16 finite numbers (a NaN camera draws nothing, silently). */
function checkCamera(camera: Camera): void {
  if (!camera || !camera.view || !camera.projection || camera.view.length !== 16 || camera.projection.length !== 16)
    throw new TypeError('alchemy-ao: Pipeline.render needs a camera { view, projection, near, far } with 16-number matrices');
  for (let i = 0; i < 16; i++) {
    if (!Number.isFinite(camera.view[i]!)) throw new RangeError(`alchemy-ao: Pipeline.render: camera.view[${i}] is ${camera.view[i]}, not a finite number`);
    if (!Number.isFinite(camera.projection[i]!))
      throw new RangeError(`alchemy-ao: Pipeline.render: camera.projection[${i}] is ${camera.projection[i]}, not a finite number`);
  }
}

/**
 * Creates the pipeline for a viewport of width x height. Throws RangeError for a size the context
 * cannot hold (before anything is made), ContextLostError on a lost context, and
 * MissingExtensionError without EXT_color_buffer_float; a create that fails deletes what it made.
 */
export function createPipeline(gl: WebGL2RenderingContext, width: number, height: number): Pipeline {
  if (!gl || typeof gl.isContextLost !== 'function') throw new TypeError('alchemy-ao: createPipeline needs a WebGL2RenderingContext');
  const resources = createResources(gl);
  checkFrameSize(gl, 'createPipeline', width, height);
  const { value: parts, dispose: disposeParts } = buildOwned((own) => {
    own(resources);
    const targets = createTargets(gl, resources, TARGETS);
    targets.resize(width, height);
    const triangle = own(createFullscreenTriangle(gl));
    return {
      targets,
      gbufferFramebuffer: targets.framebuffer(['depth', 'normal', 'albedo'], 'zbuffer'),
      gbufferMotionFramebuffer: targets.framebuffer(['depth', 'normal', 'albedo', 'motion'], 'zbuffer'),
      gbuffer: own(createGBufferPass(gl)),
      aoFrame: own(createAOFrame(gl, triangle, targets, EVERY_FEATURE)),
      shading: own(createShadingPass(gl, triangle)),
      // With AO off no AO or filter pass runs; the shading pass (and the AO debug views) read
      // this 1 x 1 texture of obscurance 1 instead.
      unoccluded: createConstantTexture(gl, resources, 255),
    };
  });
  const { targets, gbufferFramebuffer, gbufferMotionFramebuffer, gbuffer, aoFrame, shading, unoccluded } = parts;
  const life = createLifecycle(gl, 'Pipeline', targets.textures.depth);
  const checkParams = createParamsCheck();
  /** The viewport, and the band the targets reach past it on every side. */
  const viewport = { width, height };
  /** The default output, the canvas at the viewport's size, kept with the viewport's size. */
  const canvas: Output = { framebuffer: null, width, height };
  let guard = 0;
  /** The widened camera and the viewport's place in the targets, kept between frames and written in place. */
  const bandCamera: Camera = { view: mat4Create(), projection: mat4Create(), near: 0, far: 0 };
  const region: Rect = { x: 0, y: 0, width, height };
  const halfRegion: Rect = { x: 0, y: 0, width, height };
  /** Which target the last frame shaded with (undefined: none, AO off; 'history': the temporal stage's, shadedTexture). */
  let shadedWith: TargetName | 'history' | undefined;
  let shadedTexture: WebGLTexture | undefined;
  const into = (framebuffer: WebGLFramebuffer | null): Output => ({ framebuffer, width: targets.width, height: targets.height });
  /** The viewport's part of a target: half-size targets hold it at half the offset and size. */
  const viewportOf = (name: TargetName): Rect => {
    if ((TARGETS[name] as TargetSpec).scale !== 'half') return viewportRegion(region, guard, viewport.width, viewport.height);
    return viewportRegion(halfRegion, guard / 2, Math.ceil(viewport.width / 2), Math.ceil(viewport.height / 2));
  };
  const readable = (name: unknown, operation: string): TargetName => {
    // Colour targets only: not the depth buffer.
    const colour = (n: string) => n in TARGETS && n !== 'zbuffer';
    if (typeof name !== 'string' || !colour(name))
      throw new RangeError(
        `alchemy-ao: Pipeline.${operation}('${String(name)}'): no such colour target (targets: ${Object.keys(TARGETS).filter(colour).join(', ')})`,
      );
    return name as TargetName;
  };
  const noObscurance = { ao: unoccluded, raw: unoccluded };
  /** The framebuffer the asynchronous reads attach their texture to, made by the first one. */
  let asyncReads: WebGLFramebuffer | undefined;
  const readAsync = (name: TargetName | 'history', operation: string): Promise<Float32Array> => {
    // The history is full size, as 'ao' is, and RGBA32F.
    const { x, y, width: w, height: h } = viewportOf(name === 'history' ? 'ao' : name);
    asyncReads ??= resources.framebuffer();
    const [texture, format] = name === 'history' ? [shadedTexture!, 'rgba32f' as const] : [targets.textures[name], TARGETS[name].format];
    return readTextureAsync(gl, asyncReads, texture, format, w, h, x, y, `Pipeline.${operation}`);
  };
  const unoccludedViewport = () => new Float32Array(viewport.width * viewport.height * 4).fill(1);
  /** The objects the ray scene holds (setRayScene's `traced`); undefined: all of them. */
  let traced: ReadonlySet<GpuScene> | undefined;
  /**
   * Motion inputs for a frame that does not accumulate but must mark the untraced objects in the
   * motion target: last frame is this frame, so the vectors are zero and only the mark counts.
   */
  const stillMotion: MotionInputs = { camera: bandCamera, previousModel: (object) => object.model };

  return {
    get width() {
      return viewport.width;
    },
    get height() {
      return viewport.height;
    },
    get guard() {
      return guard;
    },
    get depthTexture() {
      return targets.textures.depth;
    },
    get normalTexture() {
      return targets.textures.normal;
    },
    resize(w, h) {
      life.check('resize');
      checkFrameSize(gl, 'Pipeline.resize', w, h);
      checkFrameSize(gl, 'Pipeline.resize (with its guard band)', w + 2 * guard, h + 2 * guard);
      // A new size re-specifies the targets: the last frame's obscurance is gone (as in the AO-only mode).
      if (targets.resize(w + 2 * guard, h + 2 * guard)) shadedWith = shadedTexture = undefined;
      viewport.width = canvas.width = w;
      viewport.height = canvas.height = h;
    },
    render(scene, viewCamera, params, output = canvas, timer) {
      life.check('render');
      // A change is validated, then pushed to every pass that reads settings, once.
      const changed = checkParams(params);
      if (changed) {
        aoFrame.configure(changed);
        shading.configure!(changed);
      }
      checkCamera(viewCamera);
      const objects = objectsOf(scene);
      // Before anything is drawn: an object another context made would draw nothing here.
      for (const object of objects) {
        if (object.gl !== gl)
          throw new Error(
            `alchemy-ao: Pipeline.render: GpuScene '${object.mesh?.name}' was made on another WebGL context than this pipeline's: make it with createGpuScene on the pipeline's context`,
          );
      }
      if (params.aoEnabled && params.technique === 'raytraced') {
        const problem = aoFrame.problem(params);
        if (problem) throw new RangeError(`alchemy-ao: Pipeline.render: ${problem}`);
      }
      const t = targets.textures;
      const band = guardPixels(params.guardBand, viewport.height);
      if (band !== guard) {
        checkFrameSize(gl, 'Pipeline.render (the guard band widens the targets)', viewport.width + 2 * band, viewport.height + 2 * band);
        targets.resize(viewport.width + 2 * band, viewport.height + 2 * band);
        guard = band;
      }
      // Every pass sees the widened camera; only the shading pass maps the viewport back.
      const camera = guardBandCamera(bandCamera, viewCamera, guard, viewport.width, viewport.height);
      const inside = guard > 0 ? viewportRegion(region, guard, viewport.width, viewport.height) : undefined;
      const frame = aoFrame.begin(camera);
      const accumulating = aoFrame.motion;
      // With the ray tracer and objects its BVH does not hold, the G-buffer marks them (in the
      // motion target's alpha), for GTAO to take as the only occluders it estimates.
      const marked = params.aoEnabled && params.technique === 'raytraced' && traced !== undefined && objects.some((object) => !traced!.has(object));
      let motion = accumulating;
      if (marked && !motion) {
        stillMotion.camera = camera;
        motion = stillMotion;
      }
      try {
        timer?.begin('gbuffer');
        if (motion) gbuffer.render({ scene, output: into(gbufferMotionFramebuffer), motion, ...(marked ? { traced } : {}) }, frame);
        else gbuffer.render({ scene, output: into(gbufferFramebuffer) }, frame);
        timer?.end();
        let { ao, raw } = noObscurance;
        shadedWith = undefined;
        if (params.aoEnabled) {
          const result = aoFrame.render(
            {
              depth: t.depth,
              normal: t.normal,
              motion: accumulating && t.motion,
              objects: accumulating && objects,
              region: inside,
              ...(marked ? { occluders: t.motion } : {}),
            },
            frame,
            timer,
          );
          ({ ao, raw } = result);
          shadedWith = result.target;
          shadedTexture = result.ao;
        }
        timer?.begin('shading');
        shading.render({ depth: t.depth, normal: t.normal, albedo: t.albedo, ao, aoRaw: raw, guard, output }, frame);
        timer?.end();
        timer?.endFrame();
      } catch (error) {
        // A pass that throws (a shader that will not build) must not leave a query open.
        timer?.abortFrame();
        throw error;
      }
    },
    resetHistory: () => {
      life.check('resetHistory');
      aoFrame.reset();
    },
    setRayScene: (scene, objects) => {
      life.check('setRayScene');
      if (objects !== undefined && !Array.isArray(objects)) throw new TypeError('alchemy-ao: Pipeline.setRayScene: traced must be an array of GpuScenes');
      aoFrame.setRayScene(scene);
      traced = scene && objects ? new Set(objects) : undefined;
    },
    readTarget: (name) => {
      life.check('readTarget');
      const target = readable(name, 'readTarget');
      return targets.read(target, viewportOf(target));
    },
    readObscurance() {
      life.check('readObscurance');
      if (shadedWith === 'history') return aoFrame.readHistory(viewportOf('ao'));
      if (shadedWith) return targets.read(shadedWith, viewportOf(shadedWith));
      return unoccludedViewport();
    },
    readTargetAsync(name) {
      life.check('readTargetAsync');
      return readAsync(readable(name, 'readTargetAsync'), 'readTargetAsync');
    },
    readObscuranceAsync() {
      life.check('readObscuranceAsync');
      return shadedWith ? readAsync(shadedWith, 'readObscuranceAsync') : Promise.resolve(unoccludedViewport());
    },
    dispose() {
      if (!life.end()) return;
      disposeParts();
    },
  };
}
