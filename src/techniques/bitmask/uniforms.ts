/** Settings -> the visibility-bitmask shader's uniforms (shaders/bitmask.frag.glsl). */
import type { Params } from '../../params.js';
import { rangeFade, temporalJitter } from '../../uniforms.js';

/** Scalar uniforms of the visibility-bitmask pass. */
export interface BitmaskUniforms {
  uRadius: number;
  uRangeFade: [number, number];
  /** The thickness t in scene units (the setting is relative to r). */
  uThickness: number;
  /** The frame's shift of the slice, step and sector strata (temporalJitter). */
  uJitter: [number, number];
}

/** The bitmask pass's uniforms (its slices and steps are #defines: sliceLayout; `fade` and `jitter` receive their vectors). */
export function bitmaskUniforms(params: Params, fade?: [number, number], frameIndex = 0, jitter?: [number, number]): BitmaskUniforms {
  return { uRadius: params.radius, uRangeFade: rangeFade(params, fade), uThickness: params.thickness * params.radius, uJitter: temporalJitter(frameIndex, jitter) };
}
