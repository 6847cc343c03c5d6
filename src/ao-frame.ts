/**
 * The AO frame: what the full pipeline and the AO-only mode both run once they hold a view-space
 * depth and normal, in one place.
 *
 *   configure(settings)   -> on a change: the settings pushed to every stage and pass that reads them
 *   begin(camera)         -> the Frame every pass reads (and, with accumulation, motion inputs)
 *   render(inputs, frame) -> obscurance stage (AO -> filter [-> resample]) [-> temporal blend]
 *
 * `begin` comes before the G-buffer because the G-buffer's motion vectors need last frame's
 * camera and matrices, which the temporal stage keeps; everything after the G-buffer is the one
 * `render` call. The caller owns the targets (they must include AO_FRAME_TARGETS) and only says
 * where the depth and normal are.
 */
import type { FullscreenTriangle } from './gl/fullscreen.js';
import type { Rect, Targets, TargetSpec } from './gl/targets.js';
import type { GpuTimer } from './gl/timer.js';
import { createObscuranceStage, OBSCURANCE_TARGETS } from './obscurance.js';
import type { Params } from './params.js';
import type { MotionInputs } from './passes/gbuffer.js';
import { unconfigured, type Frame } from './passes/types.js';
import type { Camera } from './scene/camera.js';
import type { GpuScene } from './scene/gpu.js';
import { EVERY_ESTIMATOR, type Estimator, type RayTracedScene } from './techniques/passes.js';
import { createTemporalStage, type TemporalStage } from './temporal/stage.js';

/** The targets the AO frame's owner makes for it: the obscurance stage's (the temporal stage and the bitmask keep their own). */
export const AO_FRAME_TARGETS = OBSCURANCE_TARGETS satisfies Record<string, TargetSpec>;

type AOFrameTarget = keyof typeof AO_FRAME_TARGETS;

/**
 * What an AO frame can run: the estimators it may be asked for and, when given, temporal
 * accumulation. Chosen at build time by an app that wants its bundle to hold only those
 * (createAOOnlyWith); the pipeline, createAOOnly and the three.js passes take EVERY_FEATURE, so
 * every setting can change at run time.
 */
export interface AOFeatures {
  readonly estimators: readonly Estimator[];
  /** Temporal accumulation (`temporalAccumulation`): without it the `temporal` setting is refused. */
  readonly temporal?: typeof createTemporalStage;
}

/** Temporal accumulation, as AOFeatures takes it. */
export const temporalAccumulation: typeof createTemporalStage = createTemporalStage;

/** Every estimator and temporal accumulation. */
export const EVERY_FEATURE: AOFeatures = { estimators: EVERY_ESTIMATOR, temporal: createTemporalStage };

export interface AOFrameInputs {
  /** View-space z (R32F), 0 = background. */
  depth: WebGLTexture;
  /** Unit view-space normal, packed (RGBA8: shaders/chunks/normal.glsl). */
  normal: WebGLTexture;
  /** The G-buffer's motion vectors, where it drew them (the pipeline); without them the history is reprojected through depth alone. */
  motion?: WebGLTexture;
  /** Where the obscurance is needed (default: everywhere): with a guard band, the viewport. */
  region?: Rect;
  /** The objects drawn this frame, whose model matrices the next frame's motion vectors start from. */
  objects?: readonly GpuScene[];
  /** Where the owner does not know the objects (the AO-only mode): the app's word that nothing moved (AOOnlyInputs.still). */
  still?: boolean;
  /** The ray tracer only: the motion target marking the objects its BVH does not hold (ObscuranceInputs.occluders). */
  occluders?: WebGLTexture;
}

export interface AOFrameResult {
  /** The obscurance the frame uses, full size, in r. */
  ao: WebGLTexture;
  /** The obscurance before the filter (half size at half resolution), for the aoRaw view. */
  raw: WebGLTexture;
  /** Which target `ao` is: one of the owner's, or the temporal stage's history (AOFrame.readHistory). */
  target: 'ao' | 'aoRaw' | 'history';
}

export interface AOFrame {
  /**
   * Takes the settings (validated, and refused by `problem` before they get here), before the
   * first frame and after each change, never once a frame: the obscurance stage, its passes and
   * the temporal stage derive what they draw from them now.
   */
  configure(settings: Readonly<Params>): void;
  /**
   * Starts a frame seen by `camera` with the settings last configured: decides whether temporal
   * accumulation runs (`temporal` with AO on) and whether its history restarts, and answers the
   * Frame the G-buffer and the AO passes read. Without accumulation the history is dropped.
   */
  begin(camera: Camera): Frame;
  /** What the G-buffer needs to draw motion vectors for the frame begun last, or undefined when it does not accumulate. */
  readonly motion: MotionInputs | undefined;
  /** The obscurance of `inputs` for `frame`: AO, filter, and (accumulating) the blend with the history, which it then remembers. */
  render(inputs: AOFrameInputs, frame: Frame, timer?: GpuTimer): AOFrameResult;
  /** The next frame starts a new history (a camera cut). */
  reset(): void;
  /** The scene the 'raytraced' technique traces (alchemy-ao/raytraced), or undefined to drop it. */
  setRayScene(scene: RayTracedScene | undefined): void;
  /**
   * Why `params` cannot run on this frame, or undefined: a technique it has no estimator for, or
   * `temporal` without temporal accumulation. Its owners ask before a frame draws anything.
   */
  problem(params: Params): string | undefined;
  /** The history the last accumulating frame wrote (its `target` 'history'), in `rect`: RGBA32F, r the obscurance. */
  readHistory(rect?: Rect): Float32Array;
  /** Deletes the passes' programs and the temporal stage's history (the owner's targets are the owner's). */
  dispose(): void;
}

const NO_OBJECTS: readonly GpuScene[] = [];

/**
 * Creates the AO frame over targets its caller owns, with `features` (the obscurance targets
 * always; the history targets too when it accumulates); see the module comment.
 */
export function createAOFrame(
  gl: WebGL2RenderingContext,
  triangle: FullscreenTriangle,
  targets: Targets<AOFrameTarget | (string & {})>,
  features: AOFeatures,
): AOFrame {
  const t = targets.textures as Record<AOFrameTarget, WebGLTexture>;
  const obscurance = createObscuranceStage(gl, triangle, targets, features.estimators);
  let temporal: TemporalStage | undefined;
  try {
    temporal = features.temporal?.(gl, triangle, targets);
  } catch (error) {
    obscurance.dispose();
    throw error;
  }
  const stage = temporal;
  let accumulating = false;
  let settings: Readonly<Params> | undefined;
  return {
    configure(next) {
      settings = next;
      obscurance.configure(next);
      stage?.configure(next);
    },
    problem(params) {
      if (params.technique === 'raytraced') {
        const problem = obscurance.rayProblem();
        if (problem) return problem;
      }
      if (!obscurance.techniques.has(params.technique))
        return `technique '${params.technique}' is not among this frame's estimators (${[...obscurance.techniques].join(', ')}): pass its estimator (e.g. ${params.technique}Estimator) in createAOOnlyWith's features`;
      if (params.temporal && !stage) return "'temporal' needs temporal accumulation: pass temporalAccumulation in createAOOnlyWith's features";
      return undefined;
    },
    begin(camera) {
      if (!settings) throw unconfigured('AO frame');
      accumulating = settings.temporal && settings.aoEnabled && stage !== undefined;
      if (!accumulating) stage?.reset();
      return { camera, frameIndex: accumulating ? stage!.begin(camera) : 0 };
    },
    get motion() {
      return accumulating ? stage!.motion : undefined;
    },
    render(inputs, frame, timer) {
      const params = settings!;
      // While it accumulates, whether nothing moved, where the owner says what it draws: an
      // estimator that keeps state between frames reads it (Frame.still; the bitmask's masks).
      // An owner that does not know what it draws may have the app's word for it (the camera is
      // still compared, against a frame that drew no objects).
      if (accumulating && inputs.objects) frame.still = stage!.still(frame.camera, inputs.objects);
      else if (accumulating && inputs.still !== undefined) frame.still = inputs.still && stage!.still(frame.camera, NO_OBJECTS);
      const result: AOFrameResult = obscurance.render(inputs, frame, timer);
      if (!accumulating) return result;
      timer?.begin('temporal');
      // An estimator whose frames are unbiased estimates of the truth itself (the ray tracer): in a
      // still view they are averaged without limit, unfiltered and unclamped (TemporalInputs.converge).
      const unbiased = obscurance.unbiased(params.technique);
      const converge = unbiased && frame.still === true;
      const history = stage!.render(
        { ao: result.ao, raw: result.raw, depth: inputs.depth, normal: inputs.normal, motion: inputs.motion, region: inputs.region, unbiased, converge },
        frame,
      );
      timer?.end();
      stage!.end(frame.camera, inputs.objects ?? NO_OBJECTS);
      return { ao: history, raw: result.raw, target: 'history' };
    },
    reset: () => stage?.reset(),
    setRayScene: (scene) => obscurance.setRayScene(scene),
    readHistory(rect) {
      if (!stage) throw new Error('alchemy-ao: this AO frame has no temporal accumulation');
      return stage.read(rect);
    },
    dispose() {
      obscurance.dispose();
      stage?.dispose();
    },
  };
}
