/** GTAO pass: horizon-based cosine-weighted visibility (Jimenez et al. 2016; shaders/gtao.frag.glsl). */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import { gtaoLayout, gtaoUniforms } from '../uniforms.js';
import { createKernelPass, type KernelPassInputs } from './kernel-pass.js';
import type { Pass } from './types.js';
import fragment from '../../shaders/gtao.frag.glsl?raw';

export type GtaoInputs = KernelPassInputs;

/** Creates the GTAO pass (raw visibility from view-space depth and normals). */
export function createGtaoPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<GtaoInputs> {
  return createKernelPass(gl, triangle, {
    name: 'gtao',
    fragment,
    kernel: false,
    uniforms: ({ params }) => ({ ...gtaoUniforms(params) }),
    defines: ({ params }) => {
      const { slices, steps } = gtaoLayout(params);
      return { SLICE_COUNT: slices, STEP_COUNT: steps };
    },
  });
}
