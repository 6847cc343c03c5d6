/** Settings -> the GTAO shader's uniforms (shaders/gtao.frag.glsl). */
import type { Params } from '../../params.js';
import { rangeFade, temporalJitter } from '../../uniforms.js';

/** Scalar uniforms of the GTAO pass. */
export interface GtaoUniforms {
  /** m r, the march's reach (schema.reach): how far the steps go on screen. */
  uRadius: number;
  uRangeFade: [number, number];
  uThinOccluder: number;
  /** 1 + c: the view-z stretch of a sample's offset before the range weight (XeGTAO's thin occluder compensation). */
  uDepthStretch: number;
  uPower: number;
  /** t r, scene units: each sample's slab along its view ray (0: a height field). */
  uThickness: number;
  /** The frame's shift of the slice and step strata (temporalJitter). */
  uJitter: [number, number];
}

/** The GTAO pass's uniforms for these settings (its slices and steps are #defines: sliceLayout; `fade` and `jitter` receive their vectors, as for alchemyUniforms). */
export function gtaoUniforms(params: Params, fade?: [number, number], frameIndex = 0, jitter?: [number, number]): GtaoUniforms {
  return {
    uRadius: params.radius * params.reach,
    uRangeFade: rangeFade(params, fade),
    uThinOccluder: params.thinOccluder,
    uDepthStretch: 1 + params.gtaoThinCompensation,
    uPower: params.gtaoPower,
    uThickness: params.gtaoThickness * params.radius,
    uJitter: temporalJitter(frameIndex, jitter),
  };
}
