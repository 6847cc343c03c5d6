/** Alchemy AO pass (Rouabeh 2018, §4.3.3; McGuire et al., HPG 2011; the equation is in shaders/alchemy.frag.glsl). */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import type { Defines } from '../../gl/include.js';
import type { Params } from '../../params.js';
import { ALCHEMY_SETTINGS } from './settings.js';
import { enumDefines } from '../../uniforms.js';
import { alchemyUniforms } from './uniforms.js';
import { createKernelPass } from '../kernel/pass.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import fragment from '../../../shaders/alchemy.frag.glsl?raw';

/** What every AO estimator reads (passes/types.ts). */
export type AlchemyInputs = AOPassInputs;

/** SAMPLE_SPACE's #defines for each option, built once. */
const SAMPLE_SPACE_DEFINES = Object.fromEntries(
  ALCHEMY_SETTINGS.sampleSpace.options.map((space) => [space, Object.freeze(enumDefines('SAMPLE_SPACE', ALCHEMY_SETTINGS.sampleSpace.options, space))]),
) as Record<Params['sampleSpace'], Defines>;

/** Creates the Alchemy AO pass (raw obscurance from view-space depth and normals). */
export function createAlchemyPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<AlchemyInputs> {
  const fade: [number, number] = [0, 0];
  return createKernelPass(gl, triangle, {
    name: 'alchemy-ao',
    fragment,
    uniforms: (settings) => ({ ...alchemyUniforms(settings, fade) }),
    defines: (settings) => SAMPLE_SPACE_DEFINES[settings.sampleSpace],
  });
}
