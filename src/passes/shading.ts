/**
 * Shading pass (SPEC section 1, pass 4): Blinn-Phong with the AO on the ambient term, or one of
 * the debug views (shaders/shading.frag.glsl).
 */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import { debugViewDefines, shadingUniforms } from '../uniforms.js';
import { createFullscreenPass } from './fullscreen-pass.js';
import type { Output, Pass } from './types.js';
import fragment from '../../shaders/shading.frag.glsl?raw';

export interface ShadingInputs {
  depth: WebGLTexture;
  normal: WebGLTexture;
  albedo: WebGLTexture;
  /** The obscurance the frame uses (filtered, or raw when the filter is off). */
  ao: WebGLTexture;
  /** The obscurance before the filter, for the aoRaw view. */
  aoRaw: WebGLTexture;
  output: Output;
}

const VIEW_DEFINES = debugViewDefines();

/** Creates the Blinn-Phong shading pass, which also draws the debug views. */
export function createShadingPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<ShadingInputs> {
  return createFullscreenPass<ShadingInputs>(gl, triangle, {
    name: 'shading',
    fragment,
    defines: () => VIEW_DEFINES,
    uniforms: ({ depth, normal, albedo, ao, aoRaw }, { params, camera }) => ({
      ...shadingUniforms(params, camera),
      uDepth: depth,
      uNormal: normal,
      uAlbedo: albedo,
      uAO: ao,
      uAORaw: aoRaw,
    }),
  });
}
