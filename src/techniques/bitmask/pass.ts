/** Visibility-bitmask pass: occupied sectors of GTAO's slices (Therrien et al. 2023; shaders/bitmask.frag.glsl). */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import { createSlicePass } from '../slice/pass.js';
import { bitmaskUniforms } from './uniforms.js';
import fragment from '../../../shaders/bitmask.frag.glsl?raw';

/** What every AO estimator reads (passes/types.ts). */
export type BitmaskInputs = AOPassInputs;

/** Creates the visibility-bitmask pass (raw visibility from view-space depth and normals); its slices and steps are GTAO's for the same N. */
export function createBitmaskPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<BitmaskInputs> {
  return createSlicePass(gl, triangle, { name: 'bitmask', fragment, uniforms: bitmaskUniforms });
}
