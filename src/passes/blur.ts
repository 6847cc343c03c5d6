/**
 * The AO filters (SPEC section 5), each a full-screen pass over the raw obscurance:
 * - separable: Gaussian (edgeAware false) or depth- and normal-aware bilateral (true), one
 *   direction per render, so the pipeline runs it twice;
 * - bilateral2d: the thesis' one-pass 2D bilateral with the range term on the AO;
 * - box: the thesis' 4x4 box, the size of the noise tile.
 * The weights and what they mean are in each shader's header.
 */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import { NOISE_SIZE } from '../sampling/noise.js';
import { bilateral2dUniforms, separableBlurUniforms } from '../uniforms.js';
import { createFullscreenPass } from './fullscreen-pass.js';
import type { Output, Pass } from './types.js';
import separableFragment from '../../shaders/separable-blur.frag.glsl?raw';
import bilateral2dFragment from '../../shaders/bilateral2d.frag.glsl?raw';
import boxFragment from '../../shaders/box.frag.glsl?raw';

export interface SeparableBlurInputs {
  ao: WebGLTexture;
  depth: WebGLTexture;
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

const DIRECTIONS = { horizontal: [1, 0], vertical: [0, 1] } as const;

/** Creates the separable filter: one direction per render, Gaussian or depth- and normal-aware bilateral. */
export function createSeparableBlurPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<SeparableBlurInputs> {
  return createFullscreenPass<SeparableBlurInputs>(gl, triangle, {
    name: 'separable-blur',
    fragment: separableFragment,
    defines: ({ edgeAware }, { params }) => ({ BLUR_RADIUS: params.blurRadius, EDGE_AWARE: edgeAware }),
    uniforms: ({ ao, depth, normal, direction, edgeAware }, { params }) => ({
      ...separableBlurUniforms(params, edgeAware),
      uAO: ao,
      uDepth: depth,
      ...(edgeAware ? { uNormal: normal } : {}),
      uDirection: DIRECTIONS[direction],
    }),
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
