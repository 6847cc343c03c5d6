/**
 * What the slice estimators' passes share (GTAO, the visibility bitmask): the slice layout, the
 * depth MIP chain and (the bitmask only) whether it keeps sector masks as #defines (only those
 * are compiled in, so N and the other settings rebuild nothing unless the steps change, and a
 * view that stops or starts moving rebuilds nothing: stillness is a uniform), and the projection,
 * the G-buffer, the chain and the masks as uniforms. gtao/pass.ts and bitmask/pass.ts say which shader and which
 * uniforms of their own, the strata's jitter written into a vector the pass keeps (a technique that needs
 * more keeps its own: GTAO's range fade).
 */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import type { Params } from '../../params.js';
import { createFullscreenPass } from '../../passes/fullscreen-pass.js';
import type { AOPassInputs, Pass } from '../../passes/types.js';
import { NOISE_SIZE } from '../../sampling/noise.js';
import { createProjectionConstants, projectionConstants } from '../../uniforms.js';
import { DEPTH_MIP_OFFSET, REFINE_MAX_SLICES, sliceLayout } from './layout.js';

export interface SlicePassSpec {
  name: string;
  fragment: string;
  /** The technique's uniforms for this frame; `jitter` receives the strata's shift. */
  uniforms(params: Params, frameIndex: number, jitter: [number, number], inputs: AOPassInputs): object;
}

export function createSlicePass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle, spec: SlicePassSpec): Pass<AOPassInputs> {
  // Written in place each frame: the program keeps its own copy to compare against.
  const projection = createProjectionConstants();
  const jitter: [number, number] = [0, 0];
  return createFullscreenPass<AOPassInputs>(gl, triangle, {
    name: spec.name,
    fragment: spec.fragment,
    defines: ({ refine }, { params }) => {
      const { slices, steps } = sliceLayout(params);
      return {
        SLICE_COUNT: slices,
        STEP_COUNT: steps,
        NOISE_SIZE,
        DEPTH_MIPS: params.depthMips,
        DEPTH_MIP_OFFSET,
        REFINE: refine !== undefined,
        REFINE_SLICES: REFINE_MAX_SLICES,
      };
    },
    uniforms: (inputs, { params, camera, frameIndex = 0 }) => {
      const { depth, normal, depthMips, refine } = inputs;
      return {
        ...spec.uniforms(params, frameIndex, jitter, inputs),
        ...projectionConstants(camera.projection, projection),
        uDepth: depth,
        uNormal: normal,
        ...(params.depthMips ? mipsOf(depthMips) : {}),
        ...(refine ? { uMaskHistory: refine.history, uHasMaskHistory: refine.hasHistory ? 1 : 0, uStill: refine.still ? 1 : 0 } : {}),
      };
    },
  });
}

/** The depth MIP chain a slice pass was handed with `depthMips` on; the obscurance stage always builds one first. */
function mipsOf(depthMips: { texture: WebGLTexture; levels: number } | undefined): { uDepthMips: WebGLTexture; uDepthMipLevels: number } {
  if (!depthMips) throw new Error('alchemy-ao: depthMips is on but the slice pass was given no depth MIP chain (createDepthMipChain builds it)');
  return { uDepthMips: depthMips.texture, uDepthMipLevels: depthMips.levels };
}
