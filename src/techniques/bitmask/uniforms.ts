/** Settings -> the visibility-bitmask shader's uniforms (shaders/bitmask.frag.glsl). */
import type { Params } from '../../params.js';
import { temporalJitter } from '../../uniforms.js';

/** Scalar uniforms of the visibility-bitmask pass. */
export interface BitmaskUniforms {
  /** m r, the march's reach (schema.reach): how far the steps go on screen. */
  uRadius: number;
  /** The ball occluders count within, R r in scene units (0 for R = 0: no bound). */
  uBall: number;
  /** The thickness t in scene units (the setting is relative to r). */
  uThickness: number;
  /** The frame's shift of the slice, step and sector strata (temporalJitter). */
  uJitter: [number, number];
}

/** The bitmask pass's uniforms (its slices and steps are #defines: sliceLayout; `jitter` receives its vector). */
export function bitmaskUniforms(params: Params, frameIndex = 0, jitter?: [number, number]): BitmaskUniforms {
  return {
    uRadius: params.radius * params.reach,
    uBall: params.range * params.radius,
    uThickness: params.thickness * params.radius,
    uJitter: temporalJitter(frameIndex, jitter),
  };
}
