/** Temporal accumulation pass: reprojected, rejected, clamped and blended history (shaders/temporal.frag.glsl). */
import { mat3Create, mat3FromMat4, mat3Transpose, mat4Create, mat4Invert, mat4Multiply } from '../math.js';
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import type { Camera } from '../scene/camera.js';
import { projectionConstants, createProjectionConstants } from '../uniforms.js';
import { createFullscreenPass } from '../passes/fullscreen-pass.js';
import type { Output, Pass } from '../passes/types.js';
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
  /** The estimator's frames are unbiased estimates of the truth (Estimator.unbiased). */
  unbiased: boolean;
  /** A still view of such an estimator: the raw estimate averaged without limit (shaders/temporal.frag.glsl). */
  converge: boolean;
  output: Output;
}

/**
 * The most frames the history counts. The screen-space estimators' frames keep 1024. An unbiased
 * estimator's (the ray tracer's): while the view moves, no more than the exponential blend
 * remembers (1 / alpha), so that when it stops the filtered, clamped frames it holds weigh as a
 * few frames of the mean and fade as it grows; while still, 2^24 (a float counts every frame
 * exactly up to there).
 */
function frameCap(temporalBlend: number, unbiased: boolean, converge: boolean): number {
  if (!unbiased) return 1024;
  return converge ? 16777216 : Math.ceil(1 / temporalBlend);
}

/** Creates the temporal pass. */
export function createTemporalPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<TemporalPassInputs> {
  const projection = createProjectionConstants();
  const viewToWorld = mat3Create();
  const inverseView = mat4Create();
  const reproject = mat4Create();
  const previousViewZ = new Float32Array(4);
  let blend = 0;
  return createFullscreenPass<TemporalPassInputs>(gl, triangle, {
    name: 'temporal',
    fragment,
    configure: (settings) => {
      blend = settings.temporalBlend;
    },
    defines: ({ motion }) => ({ HAS_MOTION: motion !== undefined }),
    uniforms: ({ ao, raw, depth, normal, motion, history, previous, unbiased, converge }, { camera }) => {
      // The view is rigid, so its inverse rotation is its transpose.
      mat3FromMat4(viewToWorld, camera.view);
      mat3Transpose(viewToWorld, viewToWorld);
      const common = {
        uDepth: depth,
        uNormal: normal,
        uAO: ao,
        uAORaw: raw,
        uHistory: history ?? ao,
        uViewToWorld: viewToWorld,
        uBlend: blend,
        uHasHistory: history ? 1 : 0,
        uConverge: converge ? 1 : 0,
        uFrameCap: frameCap(blend, unbiased, converge),
      };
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
