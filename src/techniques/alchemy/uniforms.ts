/** Settings -> the Alchemy shader's uniforms (shaders/alchemy.frag.glsl). */
import type { Params } from '../../params.js';
import { lengthUnit, rangeFade } from '../../uniforms.js';

/** Scalar uniforms of the Alchemy pass (McGuire et al., HPG 2011). */
export interface AlchemyUniforms {
  uRadius: number;
  uBias: number;
  /** 2 sigma / N: the estimator's scale folded into one constant. */
  uIntensityScale: number;
  uContrast: number;
  uEpsilon: number;
  uRangeFade: [number, number];
}

/** The Alchemy pass's uniforms for these settings; `fade` receives uRangeFade, so a pass that keeps one allocates none per frame. */
export function alchemyUniforms(params: Params, fade?: [number, number]): AlchemyUniforms {
  return {
    uRadius: params.radius,
    uBias: params.bias,
    // McGuire et al., HPG 2011's 2 sigma / N; relative to r, sigma r and epsilon r^2 (the sum scales as 1 / r).
    uIntensityScale: (2 * params.intensity * lengthUnit(params)) / params.samples,
    uContrast: params.contrast,
    // Relative to r, epsilon r^2 vanishes with r: the floor keeps v.v + epsilon > 0 at r = 0,
    // where every v is 0 (and the AO is 1, sigma r being 0 too).
    uEpsilon: Math.max(params.epsilon * lengthUnit(params) ** 2, 1e-12),
    uRangeFade: rangeFade(params, fade),
  };
}
