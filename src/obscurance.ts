/**
 * The obscurance stage, shared by the full pipeline and the AO-only mode: from a view-space
 * depth and normal, the chosen AO estimator writes aoRaw, and the chosen filter turns it into
 * the obscurance the frame uses.
 *
 *   depth + normal -> AO (Alchemy or Crytek) -> aoRaw -> filter (H then V when separable) -> ao
 */
import type { FullscreenTriangle } from './gl/fullscreen.js';
import type { Targets, TargetSpec } from './gl/targets.js';
import type { GpuTimer } from './gl/timer.js';
import type { Filter } from './params.js';
import { createAlchemyPass } from './passes/alchemy.js';
import { createBilateral2dPass, createBoxBlurPass, createSeparableBlurPass } from './passes/blur.js';
import { createCrytekPass } from './passes/crytek.js';
import type { Frame, Output } from './passes/types.js';

/** The targets the stage writes; their owner (pipeline or AO-only) allocates and sizes them. */
export const OBSCURANCE_TARGETS = {
  aoRaw: { format: 'r8', doc: 'obscurance straight from the AO pass, 1 = unoccluded' },
  aoBlurH: { format: 'r8', doc: 'obscurance after the horizontal pass of a separable filter' },
  ao: { format: 'r8', doc: 'obscurance after the filter' },
} as const satisfies Record<string, TargetSpec>;

export interface ObscuranceInputs {
  /** View-space z (R32F), 0 = background. */
  depth: WebGLTexture;
  /** Unit view-space normal (RGBA16F xyz). */
  normal: WebGLTexture;
}

export interface ObscuranceStage {
  /** Renders AO and its filter; returns the texture holding the result (aoRaw when unfiltered). */
  render(inputs: ObscuranceInputs, frame: Frame, timer?: GpuTimer): WebGLTexture;
  /** Deletes the passes' programs and textures (the targets are the owner's). */
  dispose(): void;
}

/** Creates the obscurance stage over targets its caller owns (they must include OBSCURANCE_TARGETS). */
export function createObscuranceStage(
  gl: WebGL2RenderingContext,
  triangle: FullscreenTriangle,
  targets: Targets<keyof typeof OBSCURANCE_TARGETS | (string & {})>,
): ObscuranceStage {
  const t = targets.textures;
  const framebuffers = {
    aoRaw: targets.framebuffer(['aoRaw']),
    aoBlurH: targets.framebuffer(['aoBlurH']),
    ao: targets.framebuffer(['ao']),
  };
  const passes = {
    alchemy: createAlchemyPass(gl, triangle),
    crytek: createCrytekPass(gl, triangle),
    separable: createSeparableBlurPass(gl, triangle),
    bilateral2d: createBilateral2dPass(gl, triangle),
    box: createBoxBlurPass(gl, triangle),
  };
  const into = (framebuffer: WebGLFramebuffer): Output => ({ framebuffer, width: targets.width, height: targets.height });

  /** Runs the chosen filter on aoRaw and returns the texture that holds the result. */
  const filter = (name: Filter, { depth, normal }: ObscuranceInputs, frame: Frame): WebGLTexture => {
    switch (name) {
      case 'none':
        return t.aoRaw!;
      case 'bilateral':
      case 'gaussian': {
        const edgeAware = name === 'bilateral';
        passes.separable.render({ ao: t.aoRaw!, depth, normal, direction: 'horizontal', edgeAware, output: into(framebuffers.aoBlurH) }, frame);
        passes.separable.render({ ao: t.aoBlurH!, depth, normal, direction: 'vertical', edgeAware, output: into(framebuffers.ao) }, frame);
        return t.ao!;
      }
      case 'bilateral2d':
      case 'box':
        passes[name].render({ ao: t.aoRaw!, depth, output: into(framebuffers.ao) }, frame);
        return t.ao!;
    }
  };

  return {
    render(inputs, frame, timer) {
      const { params } = frame;
      timer?.begin(params.technique);
      passes[params.technique].render({ ...inputs, output: into(framebuffers.aoRaw) }, frame);
      timer?.end();
      timer?.begin(params.filter);
      const ao = filter(params.filter, inputs, frame);
      timer?.end();
      return ao;
    },
    dispose() {
      for (const pass of Object.values(passes)) pass.dispose();
    },
  };
}
