/** How the slice estimators spend their N depth reads: slices, and steps along each side of each. */
import type { Params } from '../../params.js';

/**
 * Most steps per side of a slice (GTAO, bitmask): the march is unrolled, and SwiftShader fails to build the
 * program well before 32 steps (2 x 32 inlined reads per slice); past a radius of a few dozen
 * pixels more slices buy more than longer marches anyway.
 */
export const SLICE_MAX_STEPS = 16;

/** The slice estimators' slices and steps per side for N depth reads: N / (2 slices) steps, at least 1 and at most SLICE_MAX_STEPS. */
export function sliceLayout(params: Pick<Params, 'samples' | 'slices'>): { slices: number; steps: number } {
  return { slices: params.slices, steps: Math.min(SLICE_MAX_STEPS, Math.max(1, Math.round(params.samples / (2 * params.slices)))) };
}
