/**
 * The frame, as data and then as code. TARGETS declares every texture the frame writes (format
 * and what each channel holds, in which space); render() runs the passes in order:
 *
 *   G-buffer -> AO (Alchemy or Crytek) -> filter (H then V when separable) -> shade
 *
 * At half resolution the AO and filter run on a downsampled G-buffer and are upsampled before
 * shading; with AO off neither runs. The middle two are the obscurance stage
 * (src/obscurance.ts), which the AO-only mode (src/ao-only.ts) shares. The demo's overlay is
 * drawn in the DOM, over the canvas.
 *
 * The pipeline owns the targets, the shared full-screen triangle and the passes, and deletes all
 * of them in dispose(). It never touches the canvas beyond drawing into it, and never listens to
 * its events: after a context loss, the app creates a new pipeline.
 */
import { createFullscreenTriangle } from './gl/fullscreen.js';
import type { GpuTimer } from './gl/timer.js';
import { createResources } from './gl/resources.js';
import { createConstantTexture, createTargets, type TargetSpec } from './gl/targets.js';
import { createObscuranceStage, OBSCURANCE_TARGETS } from './obscurance.js';
import type { Params } from './params.js';
import { createGBufferPass } from './passes/gbuffer.js';
import { createShadingPass } from './passes/shading.js';
import type { Frame, Output } from './passes/types.js';
import type { Camera } from './scene/camera.js';
import type { GpuScene } from './scene/gpu.js';

export const TARGETS = {
  depth: { format: 'r32f', doc: 'view-space z, negative in front of the camera; 0 = background' },
  normal: { format: 'normal8', doc: 'rgb unit view-space normal facing the camera, packed (12-bit octahedral); a Blinn-Phong exponent, log scale' },
  albedo: { format: 'srgba8', doc: 'rgb albedo (Kd x diffuse map), stored sRGB, read linear; a specular intensity' },
  zbuffer: { format: 'depth24', doc: 'hardware depth for the G-buffer depth test only' },
  ...OBSCURANCE_TARGETS,
} as const satisfies Record<string, TargetSpec>;

export type TargetName = keyof typeof TARGETS;

export interface Pipeline {
  /** Resizes every target; does nothing when the size is unchanged. */
  resize(width: number, height: number): void;
  /**
   * Renders one frame of `scene` seen by `camera` into `output` (default: the canvas). With a
   * `timer`, each pass is timed on the GPU under its name.
   */
  render(scene: GpuScene, camera: Camera, params: Params, output?: Output, timer?: GpuTimer): void;
  /**
   * Reads a target back as 4 floats per pixel, rows bottom-up (GL order). It stalls the GPU:
   * for tests and tools, not for every frame.
   */
  readTarget(name: Exclude<TargetName, 'zbuffer'>): Float32Array;
  readonly width: number;
  readonly height: number;
  /** The view-space z target (R32F, 0 = background), for passes an app adds after the G-buffer. */
  readonly depthTexture: WebGLTexture;
  /** The view-space normal target (RGBA8, a packed unit normal: shaders/chunks/normal.glsl), likewise. */
  readonly normalTexture: WebGLTexture;
  /** Deletes every GL object the pipeline created. */
  dispose(): void;
}

export function createPipeline(gl: WebGL2RenderingContext, width: number, height: number): Pipeline {
  const resources = createResources(gl);
  const targets = createTargets(gl, resources, TARGETS);
  targets.resize(width, height);
  const gbufferFramebuffer = targets.framebuffer(['depth', 'normal', 'albedo'], 'zbuffer');
  const triangle = createFullscreenTriangle(gl);
  const gbuffer = createGBufferPass(gl);
  const obscurance = createObscuranceStage(gl, triangle, targets);
  const shading = createShadingPass(gl, triangle);
  const into = (framebuffer: WebGLFramebuffer | null): Output => ({ framebuffer, width: targets.width, height: targets.height });
  // With AO off no AO or filter pass runs; the shading pass (and the AO debug views) read this
  // 1 x 1 texture of obscurance 1 instead.
  const unoccluded = createConstantTexture(gl, resources, 255);
  const noObscurance = { ao: unoccluded, raw: unoccluded };

  return {
    get width() {
      return targets.width;
    },
    get height() {
      return targets.height;
    },
    get depthTexture() {
      return targets.textures.depth;
    },
    get normalTexture() {
      return targets.textures.normal;
    },
    resize(w, h) {
      targets.resize(w, h);
    },
    render(scene, camera, params, output = into(null), timer) {
      const t = targets.textures;
      const frame: Frame = { params, camera };
      try {
        timer?.begin('gbuffer');
        gbuffer.render({ scene, output: into(gbufferFramebuffer) }, frame);
        timer?.end();
        const { ao, raw } = params.aoEnabled ? obscurance.render({ depth: t.depth, normal: t.normal }, frame, timer) : noObscurance;
        timer?.begin('shading');
        shading.render({ depth: t.depth, normal: t.normal, albedo: t.albedo, ao, aoRaw: raw, output }, frame);
        timer?.end();
        timer?.endFrame();
      } catch (error) {
        // A pass that throws (a shader that will not build) must not leave a query open.
        timer?.abortFrame();
        throw error;
      }
    },
    readTarget: (name) => targets.read(name),
    dispose() {
      gbuffer.dispose();
      obscurance.dispose();
      shading.dispose();
      triangle.dispose();
      resources.dispose();
    },
  };
}
