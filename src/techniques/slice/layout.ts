/** How the slice estimators spend their N depth reads: slices, and steps along each side of each. */
import type { Params } from '../../params.js';
import { SLICE_TECHNIQUES, type Technique } from '../names.js';

/**
 * Most steps per side of a slice (GTAO, bitmask): a bound on what one march reads; past a radius
 * of a few dozen pixels more slices buy more than longer marches (the steps are a plain loop:
 * unrolled, SwiftShader fails to build the program well before 32).
 */
export const SLICE_MAX_STEPS = 16;

/** The slice estimators' slices and steps per side for N depth reads: N / (2 slices) steps, at least 1 and at most SLICE_MAX_STEPS. */
export function sliceLayout(params: Pick<Params, 'samples' | 'slices'>): { slices: number; steps: number } {
  return { slices: params.slices, steps: Math.min(SLICE_MAX_STEPS, Math.max(1, Math.round(params.samples / (2 * params.slices)))) };
}

/**
 * Why these settings ask a slice estimator for more reads than it makes (N past 2 x slices x
 * SLICE_MAX_STEPS), or undefined: the schema refuses such a combination (params.ts
 * settingsProblem) rather than read fewer depths than N says. A rounded N (32 over 3 slices reads
 * 30) is honoured to the step; the demo's panel shows the layout.
 */
export function sliceLayoutProblem(params: Pick<Params, 'technique' | 'samples' | 'slices'>): string | undefined {
  if (!(SLICE_TECHNIQUES as readonly Technique[]).includes(params.technique)) return undefined;
  const most = 2 * params.slices * SLICE_MAX_STEPS;
  if (params.samples <= most) return undefined;
  return `samples N = ${params.samples} is more than '${params.technique}' reads with slices = ${params.slices}: a slice estimator marches at most ${SLICE_MAX_STEPS} steps a side, so 2 x ${params.slices} x ${SLICE_MAX_STEPS} = ${most} reads; lower samples or raise slices`;
}

/** The depth MIP chain's levels beyond the G-buffer's own (src/techniques/slice/depth-mips.ts): a step 2^(k + DEPTH_MIP_OFFSET) pixels long reads level k, up to this. */
export const DEPTH_MIP_LEVELS = 4;
/** The step length, as a power of 2 pixels, from which the chain's level 1 is read (XeGTAO's DepthMIPSamplingOffset; a #define of the slice passes). */
export const DEPTH_MIP_OFFSET = 3.3;

/**
 * The chain's level sizes for a depth of width x height (index k - 1 for level k): half, rounded
 * up, then GL's floor of each half, at least 1; fewer than DEPTH_MIP_LEVELS where the frame is so
 * small that GL allows no more (a texture of largest side s has floor(log2 s) + 1 levels).
 */
export function depthMipSizes(width: number, height: number): { width: number; height: number }[] {
  const first = { width: Math.max(1, Math.ceil(width / 2)), height: Math.max(1, Math.ceil(height / 2)) };
  const count = Math.min(DEPTH_MIP_LEVELS, Math.floor(Math.log2(Math.max(first.width, first.height))) + 1);
  const sizes = [first];
  while (sizes.length < count) {
    const last = sizes[sizes.length - 1]!;
    sizes.push({ width: Math.max(1, Math.floor(last.width / 2)), height: Math.max(1, Math.floor(last.height / 2)) });
  }
  return sizes;
}

/** The chain level a step `pixels` long reads (0: the G-buffer itself), of a chain of `levels` levels. */
export const depthMipLevel = (pixels: number, levels: number): number => Math.min(levels, Math.max(0, Math.floor(Math.log2(pixels) - DEPTH_MIP_OFFSET)));
