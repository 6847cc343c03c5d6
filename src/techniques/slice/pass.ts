/**
 * What the slice estimators' passes share (GTAO, the visibility bitmask): the slice layout and the
 * depth MIP chain as #defines, derived when the settings are pushed (only those are compiled in,
 * so N and the other settings rebuild nothing unless the steps change), the projection, the
 * G-buffer and the chain as uniforms.
 * gtao/pass.ts and bitmask/pass.ts say which shader, which #defines and uniforms of their own (the
 * bitmask's masks of a still view); each keeps the vectors it writes in place (the strata's
 * jitter, GTAO's range fade).
 */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import type { Defines } from '../../gl/include.js';
import type { Params } from '../../params.js';
import { createFullscreenPass } from '../../passes/fullscreen-pass.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import { NOISE_SIZE } from '../../sampling/noise.js';
import { createProjectionConstants, projectionConstants } from '../../uniforms.js';
import { DEPTH_MIP_OFFSET, sliceLayout } from './layout.js';

export interface SlicePassSpec<Inputs extends AOPassInputs> {
  name: string;
  fragment: string;
  /** Chunks that replace shared ones for this pass's program (FullscreenPassSpec.chunks). */
  chunks?: Readonly<Record<string, string>>;
  /** Takes the settings when they are pushed (Pass.configure), after the layout's are derived. */
  configure(settings: Readonly<Params>): void;
  /** The technique's own #defines for these inputs, beside the layout's. */
  defines?(inputs: Inputs): Defines;
  /** The technique's uniforms for this frame (the settings' values it derived, and the strata's shift for `frameIndex`). */
  uniforms(frameIndex: number, inputs: Inputs): object;
}

export function createSlicePass<Inputs extends AOPassInputs = AOPassInputs>(
  gl: WebGL2RenderingContext,
  triangle: FullscreenTriangle,
  spec: SlicePassSpec<Inputs>,
): Pass<Inputs> {
  // Written in place each frame: the program keeps its own copy to compare against.
  const projection = createProjectionConstants();
  /** The layout's #defines and whether far steps read the chain, derived when the settings are pushed. */
  let layout: Defines = {};
  let depthMips = false;
  return createFullscreenPass<Inputs>(gl, triangle, {
    name: spec.name,
    fragment: spec.fragment,
    ...(spec.chunks ? { chunks: spec.chunks } : {}),
    configure(settings) {
      const { slices, steps } = sliceLayout(settings);
      depthMips = settings.depthMips;
      layout = { SLICE_COUNT: slices, STEP_COUNT: steps, NOISE_SIZE, DEPTH_MIPS: depthMips, DEPTH_MIP_OFFSET };
      spec.configure(settings);
    },
    defines: (inputs) => (spec.defines ? { ...layout, ...spec.defines(inputs) } : layout),
    uniforms: (inputs, { camera, frameIndex = 0 }) => ({
      ...spec.uniforms(frameIndex, inputs),
      ...projectionConstants(camera.projection, projection),
      uDepth: inputs.depth,
      uNormal: inputs.normal,
      ...(depthMips ? mipsOf(inputs.depthMips) : {}),
    }),
  });
}

/** The depth MIP chain a slice pass was handed with `depthMips` on; the obscurance stage always builds one first. */
function mipsOf(depthMips: { texture: WebGLTexture; levels: number } | undefined): { uDepthMips: WebGLTexture; uDepthMipLevels: number } {
  if (!depthMips) throw new Error('alchemy-ao: depthMips is on but the slice pass was given no depth MIP chain (createDepthMipChain builds it)');
  return { uDepthMips: depthMips.texture, uDepthMipLevels: depthMips.levels };
}
