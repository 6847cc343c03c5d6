/**
 * The half-resolution obscurance's two ends (src/obscurance.ts): the downsample that builds a
 * half-size G-buffer, and the depth-aware upsample back to full size. Equations in
 * shaders/downsample.frag.glsl and shaders/upsample.frag.glsl.
 */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import { projectionConstants, createProjectionConstants } from '../uniforms.js';
import { createFullscreenPass } from './fullscreen-pass.js';
import type { Output, Pass } from './types.js';
import downsampleFragment from '../../shaders/downsample.frag.glsl?raw';
import upsampleFragment from '../../shaders/upsample.frag.glsl?raw';

export interface DownsampleInputs {
  depth: WebGLTexture;
  normal: WebGLTexture;
  /** Half-size framebuffer with view z and normal attachments. */
  output: Output;
}

export interface UpsampleInputs {
  /** Full-size view z. */
  depth: WebGLTexture;
  /** Half-size RG32F: obscurance and view z. */
  aoHalf: WebGLTexture;
  output: Output;
}

/** Creates the pass that subsamples the G-buffer's depth and normal to half size. */
export function createDownsamplePass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<DownsampleInputs> {
  const projection = createProjectionConstants();
  return createFullscreenPass<DownsampleInputs>(gl, triangle, {
    name: 'downsample',
    fragment: downsampleFragment,
    defines: () => ({}),
    uniforms: ({ depth, normal }, { camera }) => ({ uDepth: depth, uNormal: normal, ...projectionConstants(camera.projection, projection) }),
  });
}

/** Creates the depth-aware upsample of half-size obscurance to full size. */
export function createUpsamplePass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<UpsampleInputs> {
  let tolerance = 0;
  return createFullscreenPass<UpsampleInputs>(gl, triangle, {
    name: 'upsample',
    fragment: upsampleFragment,
    configure: (settings) => {
      tolerance = settings.blurDepthTolerance;
    },
    defines: () => ({}),
    uniforms: ({ depth, aoHalf }) => ({ uDepth: depth, uAOHalf: aoHalf, uDepthTolerance: tolerance }),
  });
}
