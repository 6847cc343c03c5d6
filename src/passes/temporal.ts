/** Temporal accumulation pass: reprojected, rejected, clamped and blended history (shaders/temporal.frag.glsl). */
import { mat3Create, mat3FromMat4, mat3Transpose, mat4Create, mat4Invert, mat4Multiply } from '../math.js';
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import type { Camera } from '../scene/camera.js';
import { projectionConstants, createProjectionConstants } from '../uniforms.js';
import { createFullscreenPass } from './fullscreen-pass.js';
import type { Output, Pass } from './types.js';
import fragment from '../../shaders/temporal.frag.glsl?raw';

export interface TemporalPassInputs {
  /** This frame's filtered obscurance (r), full size. */
  ao: WebGLTexture;
  /** This frame's raw obscurance (r) and view z (g), at the AO's own resolution. */
  raw: WebGLTexture;
  depth: WebGLTexture;
  normal: WebGLTexture;
  /** The G-buffer's motion vectors; without them the history is reprojected through depth and `previous`. */
  motion?: WebGLTexture;
  /** Last frame's output; undefined on the first frame after a reset. */
  history?: WebGLTexture;
  /** Last frame's camera. */
  previous: Camera;
  output: Output;
}

/** Creates the temporal pass. */
export function createTemporalPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<TemporalPassInputs> {
  const projection = createProjectionConstants();
  const viewToWorld = mat3Create();
  const inverseView = mat4Create();
  const reproject = mat4Create();
  const previousViewZ = new Float32Array(4);
  return createFullscreenPass<TemporalPassInputs>(gl, triangle, {
    name: 'temporal',
    fragment,
    defines: ({ motion }) => ({ HAS_MOTION: motion !== undefined }),
    uniforms: ({ ao, raw, depth, normal, motion, history, previous }, { params, camera }) => {
      // The view is rigid, so its inverse rotation is its transpose.
      mat3FromMat4(viewToWorld, camera.view);
      mat3Transpose(viewToWorld, viewToWorld);
      const common = { uDepth: depth, uNormal: normal, uAO: ao, uAORaw: raw, uHistory: history ?? ao, uViewToWorld: viewToWorld, uBlend: params.temporalBlend, uHasHistory: history ? 1 : 0 };
      projectionConstants(camera.projection, projection);
      if (motion) return { ...common, ...projection, uMotion: motion };
      // This frame's view space -> world -> last frame's view and clip spaces.
      mat4Invert(inverseView, camera.view);
      mat4Multiply(reproject, previous.view, inverseView);
      for (let c = 0; c < 4; c++) previousViewZ[c] = reproject[c * 4 + 2]!;
      mat4Multiply(reproject, previous.projection, reproject);
      return { ...common, ...projection, uReproject: reproject, uPreviousViewZ: previousViewZ };
    },
  });
}
