/** GTAO pass: horizon-based cosine-weighted visibility (Jimenez et al. 2016; shaders/gtao.frag.glsl). */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import { createSlicePass } from '../slice/pass.js';
import { gtaoUniforms } from './uniforms.js';
import fragment from '../../../shaders/gtao.frag.glsl?raw';

/** What every AO estimator reads (passes/types.ts). */
export type GtaoInputs = AOPassInputs;

/** Creates the GTAO pass (raw visibility from view-space depth and normals). */
export function createGtaoPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<GtaoInputs> {
  // Its range fade, written in place each frame.
  const fade: [number, number] = [0, 0];
  return createSlicePass(gl, triangle, { name: 'gtao', fragment, uniforms: (params, frameIndex, jitter) => gtaoUniforms(params, fade, frameIndex, jitter) });
}
