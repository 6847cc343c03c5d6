/**
 * The frame, as data and then as code. TARGETS declares every texture the frame writes (format
 * and what each channel holds, in which space); render() runs the passes in order:
 *
 *   G-buffer -> AO (Alchemy or Crytek) -> filter (H then V when separable) -> shade
 *
 * (the demo's overlay is drawn in the DOM, over the canvas).
 *
 * The pipeline owns the targets, the shared full-screen triangle and the passes, and deletes all
 * of them in dispose(). It never touches the canvas beyond drawing into it.
 */
import { createFullscreenTriangle } from './gl/fullscreen.js';
import type { GpuTimer } from './gl/timer.js';
import { createResources } from './gl/resources.js';
import { createTargets, type TargetSpec } from './gl/targets.js';
import type { Filter, Params } from './params.js';
import { createAlchemyPass } from './passes/alchemy.js';
import { createBilateral2dPass, createBoxBlurPass, createSeparableBlurPass } from './passes/blur.js';
import { createCrytekPass } from './passes/crytek.js';
import { createGBufferPass } from './passes/gbuffer.js';
import { createShadingPass } from './passes/shading.js';
import type { Frame, Output } from './passes/types.js';
import type { Camera } from './scene/camera.js';
import type { GpuScene } from './scene/gpu.js';

export const TARGETS = {
  depth: { format: 'r32f', doc: 'view-space z, negative in front of the camera; 0 = background' },
  normal: { format: 'rgba16f', doc: 'xyz unit view-space normal facing the camera; w Blinn-Phong exponent' },
  albedo: { format: 'srgba8', doc: 'rgb albedo (Kd x diffuse map), stored sRGB, read linear; a specular intensity' },
  zbuffer: { format: 'depth24', doc: 'hardware depth for the G-buffer depth test only' },
  aoRaw: { format: 'r8', doc: 'obscurance straight from the AO pass, 1 = unoccluded' },
  aoBlurH: { format: 'r8', doc: 'obscurance after the horizontal pass of a separable filter' },
  ao: { format: 'r8', doc: 'obscurance after the filter' },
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
   * Reads a target back as 4 floats per pixel, rows bottom-up (GL order). For tests and the
   * study; it stalls the GPU.
   */
  readTarget(name: Exclude<TargetName, 'zbuffer'>): Float32Array;
  readonly width: number;
  readonly height: number;
  dispose(): void;
}

export function createPipeline(gl: WebGL2RenderingContext, width: number, height: number): Pipeline {
  const resources = createResources(gl);
  const targets = createTargets(gl, resources, TARGETS);
  targets.resize(width, height);
  const framebuffers = {
    gbuffer: targets.framebuffer(['depth', 'normal', 'albedo'], 'zbuffer'),
    aoRaw: targets.framebuffer(['aoRaw']),
    aoBlurH: targets.framebuffer(['aoBlurH']),
    ao: targets.framebuffer(['ao']),
  };
  const readBuffer = resources.framebuffer();
  const triangle = createFullscreenTriangle(gl);
  const passes = {
    gbuffer: createGBufferPass(gl),
    alchemy: createAlchemyPass(gl, triangle),
    crytek: createCrytekPass(gl, triangle),
    separable: createSeparableBlurPass(gl, triangle),
    bilateral2d: createBilateral2dPass(gl, triangle),
    box: createBoxBlurPass(gl, triangle),
    shading: createShadingPass(gl, triangle),
  };
  const into = (framebuffer: WebGLFramebuffer | null): Output => ({ framebuffer, width: targets.width, height: targets.height });

  /** Runs the chosen filter on aoRaw and returns the texture that holds the result. */
  const filter = (name: Filter, frame: Frame): WebGLTexture => {
    const t = targets.textures;
    switch (name) {
      case 'none':
        return t.aoRaw;
      case 'bilateral':
      case 'gaussian': {
        const edgeAware = name === 'bilateral';
        passes.separable.render({ ao: t.aoRaw, depth: t.depth, normal: t.normal, direction: 'horizontal', edgeAware, output: into(framebuffers.aoBlurH) }, frame);
        passes.separable.render({ ao: t.aoBlurH, depth: t.depth, normal: t.normal, direction: 'vertical', edgeAware, output: into(framebuffers.ao) }, frame);
        return t.ao;
      }
      case 'bilateral2d':
      case 'box':
        passes[name].render({ ao: t.aoRaw, depth: t.depth, output: into(framebuffers.ao) }, frame);
        return t.ao;
    }
  };

  return {
    get width() {
      return targets.width;
    },
    get height() {
      return targets.height;
    },
    resize(w, h) {
      targets.resize(w, h);
    },
    render(scene, camera, params, output = into(null), timer) {
      const t = targets.textures;
      const frame: Frame = { params, camera };
      const timed = (label: string, step: () => void) => {
        timer?.begin(label);
        step();
        timer?.end();
      };
      timed('gbuffer', () => passes.gbuffer.render({ scene, output: into(framebuffers.gbuffer) }, frame));
      timed(params.technique, () => passes[params.technique].render({ depth: t.depth, normal: t.normal, output: into(framebuffers.aoRaw) }, frame));
      let ao = t.aoRaw;
      timed(params.filter, () => (ao = filter(params.filter, frame)));
      timed('shading', () => passes.shading.render({ depth: t.depth, normal: t.normal, albedo: t.albedo, ao, aoRaw: t.aoRaw, output }, frame));
      timer?.endFrame();
    },
    readTarget(name) {
      const spec: TargetSpec = TARGETS[name];
      const w = targets.width;
      const h = targets.height;
      gl.bindFramebuffer(gl.FRAMEBUFFER, readBuffer);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, targets.textures[name], 0);
      gl.readBuffer(gl.COLOR_ATTACHMENT0);
      let out: Float32Array;
      if (spec.format === 'r32f' || spec.format === 'rgba16f') {
        out = new Float32Array(w * h * 4);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, out);
      } else {
        const bytes = new Uint8Array(w * h * 4);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, bytes);
        out = Float32Array.from(bytes, (b) => b / 255);
      }
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, null, 0);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      return out;
    },
    dispose() {
      for (const pass of Object.values(passes)) pass.dispose();
      triangle.dispose();
      resources.dispose();
    },
  };
}
