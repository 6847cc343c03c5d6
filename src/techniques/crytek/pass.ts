/** Crytek SSAO pass, normal-oriented hemisphere form (Mittring 2007; Rouabeh 2018, §4.3.4; shaders/crytek.frag.glsl). */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import { crytekUniforms } from './uniforms.js';
import { createKernelPass } from '../kernel/pass.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import fragment from '../../../shaders/crytek.frag.glsl?raw';

/** What every AO estimator reads (passes/types.ts). */
export type CrytekInputs = AOPassInputs;

/** Creates the Crytek SSAO pass (raw obscurance from view-space depth and normals). */
export function createCrytekPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<CrytekInputs> {
  const fade: [number, number] = [0, 0];
  return createKernelPass(gl, triangle, { name: 'crytek-ssao', fragment, uniforms: (settings) => ({ ...crytekUniforms(settings, fade) }) });
}
