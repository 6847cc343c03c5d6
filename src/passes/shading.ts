/**
 * Shading pass (SPEC section 1, pass 4): Blinn-Phong with the AO on the ambient term, or one of
 * the debug views (shaders/shading.frag.glsl).
 */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import { fullscreenVertex } from '../gl/fullscreen.js';
import { createProgram } from '../gl/program.js';
import { createResources } from '../gl/resources.js';
import { debugViewDefines, shadingUniforms } from '../uniforms.js';
import { bindOutput, type Output, type Pass } from './types.js';
import fragment from '../../shaders/shading.frag.glsl?raw';

export interface ShadingInputs {
  depth: WebGLTexture;
  normal: WebGLTexture;
  albedo: WebGLTexture;
  /** The obscurance the frame uses (blurred, or raw when the filter is off). */
  ao: WebGLTexture;
  /** The obscurance before the blur, for the aoRaw view. */
  aoRaw: WebGLTexture;
  output: Output;
}

export function createShadingPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<ShadingInputs> {
  const resources = createResources(gl);
  const program = createProgram(gl, resources, { name: 'shading', vertex: fullscreenVertex, fragment, defines: debugViewDefines() });
  return {
    render({ depth, normal, albedo, ao, aoRaw, output }, { params, camera }) {
      bindOutput(gl, output);
      program.use({ ...shadingUniforms(params, camera), uDepth: depth, uNormal: normal, uAlbedo: albedo, uAO: ao, uAORaw: aoRaw });
      triangle.draw();
    },
    dispose: () => resources.dispose(),
  };
}
