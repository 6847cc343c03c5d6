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
  /** What each kind of filter (index 0 Gaussian, 1 edge-aware) reads of the settings, derived when they are pushed. */
  let taps = 0;
  const readsNormals = [false, false];
  const scalars: Record<string, unknown>[] = [{}, {}];
  return createFullscreenPass<SeparableBlurInputs>(gl, triangle, {
    name: 'separable-blur',
    fragment: separableFragment,
    configure(settings) {
      taps = Math.ceil(settings.blurRadius / 2);
      for (const kind of [0, 1]) {
        readsNormals[kind] = blurReadsNormals(settings, kind === 1);
        scalars[kind] = separableBlurUniforms(settings, kind === 1);
      }
    },
    defines: ({ edgeAware, aoLinear }) => ({
      TAP_COUNT: taps,
      EDGE_AWARE: edgeAware,
      NORMAL_AWARE: readsNormals[+edgeAware]!,
      LINEAR_TAPS: aoLinear,
    }),
    uniforms: ({ ao, normal, direction, edgeAware, output }) => {
      step[0] = direction === 'horizontal' ? 1 / output.width : 0;
      step[1] = direction === 'vertical' ? 1 / output.height : 0;
      return {
        ...scalars[+edgeAware],
        uAO: ao,
        ...(readsNormals[+edgeAware] ? { uNormal: normal } : {}),
        uStep: step,
      };
    },
  });
}

/** Creates the thesis' one-pass 2D bilateral filter (range term on the AO). */
export function createBilateral2dPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<FilterInputs> {
  let radius = 0;
  let scalars: ReturnType<typeof bilateral2dUniforms> | undefined;
  return createFullscreenPass<FilterInputs>(gl, triangle, {
    name: 'bilateral-2d',
    fragment: bilateral2dFragment,
    configure(settings) {
      radius = settings.blurRadius;
      scalars = bilateral2dUniforms(settings);
    },
    defines: () => ({ BLUR_RADIUS: radius }),
    uniforms: ({ ao, depth }) => ({ ...scalars, uAO: ao, uDepth: depth }),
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
