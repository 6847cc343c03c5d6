/** Crytek SSAO pass, normal-oriented hemisphere form (SPEC section 4; shaders/crytek.frag.glsl). */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import { crytekUniforms } from '../uniforms.js';
import { createHemispherePass, type HemisphereInputs } from './hemisphere.js';
import type { Pass } from './types.js';
import fragment from '../../shaders/crytek.frag.glsl?raw';

export type CrytekInputs = HemisphereInputs;

/** Creates the Crytek SSAO pass (raw obscurance from view-space depth and normals). */
export function createCrytekPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<CrytekInputs> {
  return createHemispherePass(gl, triangle, { name: 'crytek-ssao', fragment, uniforms: ({ params, camera }) => ({ ...crytekUniforms(params, camera) }) });
}
