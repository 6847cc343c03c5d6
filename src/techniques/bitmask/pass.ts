/** Visibility-bitmask pass: occupied sectors of GTAO's slices (Therrien et al. 2023; shaders/bitmask.frag.glsl). */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import { createProjectionConstants, projectionConstants } from '../../uniforms.js';
import { DEPTH_MIP_OFFSET, mipsOf, sliceLayout } from '../slice/layout.js';
import { bitmaskUniforms } from './uniforms.js';
import { createFullscreenPass } from '../../passes/fullscreen-pass.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import { NOISE_SIZE } from '../../sampling/noise.js';
import fragment from '../../../shaders/bitmask.frag.glsl?raw';

/** What every AO estimator reads (passes/types.ts). */
export type BitmaskInputs = AOPassInputs;

/** Creates the visibility-bitmask pass (raw visibility from view-space depth and normals). */
export function createBitmaskPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<BitmaskInputs> {
  const projection = createProjectionConstants();
  const fade: [number, number] = [0, 0];
  const jitter: [number, number] = [0, 0];
  return createFullscreenPass<BitmaskInputs>(gl, triangle, {
    name: 'bitmask',
    fragment,
    // The layout is GTAO's: the same slices and steps for the same N.
    defines: (_inputs, { params }) => {
      const { slices, steps } = sliceLayout(params);
      return { SLICE_COUNT: slices, STEP_COUNT: steps, NOISE_SIZE, DEPTH_MIPS: params.depthMips, DEPTH_MIP_OFFSET };
    },
    uniforms: ({ depth, normal, depthMips }, { params, camera, frameIndex = 0 }) => ({ ...bitmaskUniforms(params, fade, frameIndex, jitter), ...projectionConstants(camera.projection, projection), uDepth: depth, uNormal: normal, ...(params.depthMips ? mipsOf(depthMips) : {}) }),
  });
}
