/** GTAO pass: horizon-based cosine-weighted visibility (Jimenez et al. 2016; shaders/gtao.frag.glsl). */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import { gtaoLayout, gtaoUniforms, projectionConstants } from '../uniforms.js';
import { createFullscreenPass } from './fullscreen-pass.js';
import type { KernelPassInputs } from './kernel-pass.js';
import type { Pass } from './types.js';
import fragment from '../../shaders/gtao.frag.glsl?raw';

/** The same inputs as the kernel estimators' (depth, normal, output); GTAO reads no kernel or noise tile. */
export type GtaoInputs = KernelPassInputs;

/** Creates the GTAO pass (raw visibility from view-space depth and normals). */
export function createGtaoPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<GtaoInputs> {
  // Written in place each frame: the program keeps its own copy to compare against.
  const projection = { uToTexture: new Float32Array(8), uToView: new Float32Array(8) };
  const fade: [number, number] = [0, 0];
  const jitter: [number, number] = [0, 0];
  return createFullscreenPass<GtaoInputs>(gl, triangle, {
    name: 'gtao',
    fragment,
    // Only the layout is compiled in: N and the kernel settings rebuild nothing unless the steps change.
    defines: (_inputs, { params }) => {
      const { slices, steps } = gtaoLayout(params);
      return { SLICE_COUNT: slices, STEP_COUNT: steps };
    },
    uniforms: ({ depth, normal }, { params, camera, frameIndex = 0 }) => ({ ...gtaoUniforms(params, fade, frameIndex, jitter), ...projectionConstants(camera.projection, projection), uDepth: depth, uNormal: normal }),
  });
}
