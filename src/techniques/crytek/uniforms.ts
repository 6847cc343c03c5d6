/** Settings -> the Crytek shader's uniforms (shaders/crytek.frag.glsl). */
import type { Params } from '../../params.js';
import { lengthUnit, rangeFade } from '../../uniforms.js';

/** Scalar uniforms of the Crytek pass (Mittring 2007; Rouabeh 2018, §4.3.4). */
export interface CrytekUniforms {
  uRadius: number;
  uDepthBias: number;
  uPower: number;
  uInvCount: number;
  uRangeFade: [number, number];
}

/** The Crytek pass's uniforms for these settings (`fade` as for alchemyUniforms). */
export function crytekUniforms(params: Params, fade?: [number, number]): CrytekUniforms {
  return {
    uRadius: params.radius,
    uDepthBias: params.crytekBias * lengthUnit(params),
    uPower: params.crytekPower,
    uInvCount: 1 / params.samples,
    uRangeFade: rangeFade(params, fade),
  };
}
