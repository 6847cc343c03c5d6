/** Settings -> the ray-traced shader's scalar uniforms (shaders/raytraced.frag.glsl). */
import type { Params } from '../../params.js';

export interface RaytracedUniforms {
  uRadius: number;
  uOffset: number;
  uRays: number;
  /** The frame's index in the sequence: frame f traces the R2 points f k .. f k + k - 1. */
  uFrame: number;
}

export function raytracedUniforms(params: Params, frameIndex = 0): RaytracedUniforms {
  return { uRadius: params.radius, uOffset: params.rayOffset, uRays: params.rays, uFrame: frameIndex };
}
