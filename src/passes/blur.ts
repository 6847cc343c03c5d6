/**
 * The AO filters (Rouabeh 2018, §2.6, §4.3.5), each a full-screen pass over the raw obscurance:
 * - separable: Gaussian (edgeAware false) or depth- and normal-aware bilateral (true), one
 *   direction per render, so the pipeline runs it twice;
 * - bilateral2d: the thesis' one-pass 2D bilateral with the range term on the AO;
 * - box: the thesis' 4x4 box, the size of the noise tile.
 * The weights and what they mean are in each shader's header.
 */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import { NOISE_SIZE } from '../sampling/noise.js';
import { bilateral2dUniforms, blurReadsNormals, separableBlurUniforms } from '../uniforms.js';
import { createFullscreenPass } from './fullscreen-pass.js';
import type { Output, Pass } from './types.js';
import separableFragment from '../../shaders/separable-blur.frag.glsl?raw';
import bilateral2dFragment from '../../shaders/bilateral2d.frag.glsl?raw';
import boxFragment from '../../shaders/box.frag.glsl?raw';

export interface SeparableBlurInputs {
  /** RG32F: obscurance and view z (the AO passes' output, or the first direction's). */
  ao: WebGLTexture;
  /** Whether `ao` is bilinear-filtered: one read per tap pair instead of two. */
  aoLinear: boolean;
  normal: WebGLTexture;
  direction: 'horizontal' | 'vertical';
  /** Bilateral (depth and normal weights) when true, plain Gaussian when false. */
  edgeAware: boolean;
  output: Output;
}

export interface FilterInputs {
  ao: WebGLTexture;
  depth: WebGLTexture;
  output: Output;
}

/**
 * Creates the separable filter: one direction per render, Gaussian or depth- (and normal-) aware
 * bilateral.
 */
export function createSeparableBlurPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<SeparableBlurInputs> {
  const step = new Float32Array(2);
  return createFullscreenPass<SeparableBlurInputs>(gl, triangle, {
    name: 'separable-blur',
    fragment: separableFragment,
    defines: ({ edgeAware, aoLinear }, { params }) => ({
      TAP_COUNT: Math.ceil(params.blurRadius / 2),
      EDGE_AWARE: edgeAware,
      NORMAL_AWARE: blurReadsNormals(params, edgeAware),
      LINEAR_TAPS: aoLinear,
    }),
    uniforms: ({ ao, normal, direction, edgeAware, output }, { params }) => {
      step[0] = direction === 'horizontal' ? 1 / output.width : 0;
      step[1] = direction === 'vertical' ? 1 / output.height : 0;
      return {
        ...separableBlurUniforms(params, edgeAware),
        uAO: ao,
        ...(blurReadsNormals(params, edgeAware) ? { uNormal: normal } : {}),
        uStep: step,
      };
    },
  });
}

/** Creates the thesis' one-pass 2D bilateral filter (range term on the AO). */
export function createBilateral2dPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<FilterInputs> {
  return createFullscreenPass<FilterInputs>(gl, triangle, {
    name: 'bilateral-2d',
    fragment: bilateral2dFragment,
    defines: (_, { params }) => ({ BLUR_RADIUS: params.blurRadius }),
    uniforms: ({ ao, depth }, { params }) => ({ ...bilateral2dUniforms(params), uAO: ao, uDepth: depth }),
  });
}

/** Creates the thesis' 4x4 box filter, the size of the noise tile. */
export function createBoxBlurPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<FilterInputs> {
  return createFullscreenPass<FilterInputs>(gl, triangle, {
    name: 'box-blur',
    fragment: boxFragment,
    defines: () => ({ NOISE_SIZE }),
    uniforms: ({ ao, depth }) => ({ uAO: ao, uDepth: depth }),
  });
}
