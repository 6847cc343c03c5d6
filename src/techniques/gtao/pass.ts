/** GTAO pass: horizon-based cosine-weighted visibility (Jimenez et al. 2016; shaders/gtao.frag.glsl). */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import { projectionConstants, createProjectionConstants } from '../../uniforms.js';
import { DEPTH_MIP_OFFSET, mipsOf, sliceLayout } from '../slice/layout.js';
import { gtaoUniforms } from './uniforms.js';
import { createFullscreenPass } from '../../passes/fullscreen-pass.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import { NOISE_SIZE } from '../../sampling/noise.js';
import fragment from '../../../shaders/gtao.frag.glsl?raw';

/** What every AO estimator reads (passes/types.ts). */
export type GtaoInputs = AOPassInputs;

/** Creates the GTAO pass (raw visibility from view-space depth and normals). */
export function createGtaoPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<GtaoInputs> {
  // Written in place each frame: the program keeps its own copy to compare against.
  const projection = createProjectionConstants();
  const fade: [number, number] = [0, 0];
  const jitter: [number, number] = [0, 0];
  return createFullscreenPass<GtaoInputs>(gl, triangle, {
    name: 'gtao',
    fragment,
    // Only the layout is compiled in: N and the kernel settings rebuild nothing unless the steps change.
    defines: (_inputs, { params }) => {
      const { slices, steps } = sliceLayout(params);
      return { SLICE_COUNT: slices, STEP_COUNT: steps, NOISE_SIZE, DEPTH_MIPS: params.depthMips, DEPTH_MIP_OFFSET };
    },
    uniforms: ({ depth, normal, depthMips }, { params, camera, frameIndex = 0 }) => ({ ...gtaoUniforms(params, fade, frameIndex, jitter), ...projectionConstants(camera.projection, projection), uDepth: depth, uNormal: normal, ...(params.depthMips ? mipsOf(depthMips) : {}) }),
  });
}
