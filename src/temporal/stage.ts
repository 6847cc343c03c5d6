/**
 * The temporal stage: the state temporal accumulation keeps between frames, around the pass that
 * blends it (pass.ts). It owns two history targets (each frame reads one and writes the other),
 * made when it first accumulates, at the size of the frame it is given, and deleted with it; and
 * it keeps last frame's camera, each object's last model matrix (for the G-buffer's motion
 * vectors) and the frame count that turns the AO passes' sampling pattern.
 *
 * The history restarts (no frame reads it) after a resize, a change of any setting that changes
 * the obscurance, and reset(): an app calls that on a camera cut, which the depth and normal tests
 * would otherwise catch only where the new view's surfaces differ. A change of projection (a zoom,
 * or near and far following the camera, as the demo's orbit does) keeps it: the motion vectors go
 * through last frame's projection.
 *
 *   configure(settings)    -> on a change of settings: restarts the history if the obscurance changes
 *   begin(camera)          -> this frame's index in the sequence (the AO passes' Frame.frameIndex)
 *   motion                 -> what the G-buffer needs for motion vectors
 *   render(inputs, frame)  -> the accumulated obscurance
 *   end(camera, objects)   -> remembers the camera and the objects' matrices
 */
import type { mat4 } from 'gl-matrix';
import { mat4Clone, mat4Copy, mat4Create, mat4ExactEquals } from '../math.js';
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import { createResources } from '../gl/resources.js';
import { createTargets, type Rect, type Targets, type TargetSpec } from '../gl/targets.js';
import { copySettings, paramNames, sameSettings, schema, type ParamName, type Params } from '../params.js';
import type { MotionInputs } from '../passes/gbuffer.js';
import type { Frame, Output } from '../passes/types.js';
import type { Camera } from '../scene/camera.js';
import type { GpuScene } from '../scene/gpu.js';
import { createTemporalPass } from './pass.js';

const HISTORY = {
  history0: {
    format: 'rgba32f',
    doc: 'temporal history (written on even frames): r obscurance, g frames accumulated, b view z, a packed world normal (shaders/temporal.frag.glsl)',
  },
  history1: { format: 'rgba32f', doc: 'temporal history (written on odd frames), as history0' },
} as const satisfies Record<string, TargetSpec>;

type HistoryTarget = keyof typeof HISTORY;

/** The settings whose change makes the history another estimate's: every AO and filter setting (not the accumulation's own). */
const OBSCURANCE_SETTINGS: readonly ParamName[] = paramNames.filter((name) => schema[name].group === 'ao' || schema[name].group === 'blur');

export interface TemporalInputs {
  ao: WebGLTexture;
  raw: WebGLTexture;
  depth: WebGLTexture;
  normal: WebGLTexture;
  motion?: WebGLTexture;
  /** Where the obscurance is needed (default: everywhere): with a guard band, the viewport. */
  region?: Rect;
  /** The estimator's frames are unbiased estimates of the truth (Estimator.unbiased). */
  unbiased?: boolean;
  /**
   * A still view of such an estimator: the history is the plain mean of every raw frame since the
   * view stopped, with no clamp, no filter and no cap on the frames it holds.
   */
  converge?: boolean;
}

export interface TemporalStage {
  /**
   * Takes the settings, when they change (Pass.configure): the blend's, and a change of any
   * setting that changes the obscurance restarts the history.
   */
  configure(settings: Readonly<Params>): void;
  /** Starts a frame (after configure); returns its index in the sequence (Frame.frameIndex). */
  begin(camera: Camera): number;
  /** Last frame's camera and each object's last model matrix, for the G-buffer's motion vectors. */
  readonly motion: MotionInputs;
  /** Blends this frame's obscurance into the history; returns the history texture that holds the result. */
  render(inputs: TemporalInputs, frame: Frame): WebGLTexture;
  /** The history the last frame wrote (RGBA32F: r obscurance, g frames, b view z, a normal), in `rect` of the frame (Targets.read). */
  read(rect?: Rect): Float32Array;
  /**
   * Whether nothing moved since the frame it remembers: its history holds, the camera is the same
   * (view and projection, entry by entry) and the same objects are drawn with the same model
   * matrices. Without `objects` (a caller that does not know what it draws) it cannot tell: false.
   */
  still(camera: Camera, objects: readonly GpuScene[] | undefined): boolean;
  /** Ends a frame: remembers the camera and the objects' model matrices. */
  end(camera: Camera, objects: readonly GpuScene[]): void;
  /** The next frame starts a new history (a camera cut). */
  reset(): void;
  /** Deletes the pass's program and the history targets. */
  dispose(): void;
}

function copyCamera(to: Camera, from: Camera): void {
  mat4Copy(to.view, from.view);
  mat4Copy(to.projection, from.projection);
  to.near = from.near;
  to.far = from.far;
}

/** Creates the temporal stage for frames of `frame`'s size (the AO frame's targets: it reads their width and height when a frame begins). */
export function createTemporalStage(
  gl: WebGL2RenderingContext,
  triangle: FullscreenTriangle,
  frame: { readonly width: number; readonly height: number },
): TemporalStage {
  const resources = createResources(gl);
  let history: { targets: Targets<HistoryTarget>; framebuffer: Record<HistoryTarget, WebGLFramebuffer> } | undefined;
  const pass = createTemporalPass(gl, triangle);
  const previous: Camera = { view: mat4Create(), projection: mat4Create(), near: 0, far: 0 };
  /** The objects' model matrices as the last frame drew them. */
  const models = new WeakMap<GpuScene, mat4>();
  /** The objects the last frame drew, in order. */
  const drawn: GpuScene[] = [];
  let frames = 0;
  let valid = false;
  let settings: Params | undefined;
  /** The target the last frame wrote. */
  let written: HistoryTarget = 'history0';
  /** Made on the first frame that accumulates (a pipeline with `temporal` off never holds them), then resized with the frame. */
  const historyFor = (width: number, height: number) => {
    if (!history) {
      const targets = createTargets(gl, resources, HISTORY);
      history = { targets, framebuffer: { history0: targets.framebuffer(['history0']), history1: targets.framebuffer(['history1']) } };
    }
    // A new size re-specifies the textures: what they held is gone.
    if (history.targets.resize(width, height)) valid = false;
    return history;
  };
  const motion: MotionInputs = {
    camera: previous,
    previousModel: (object) => object.previousModel ?? models.get(object) ?? object.model,
  };
  return {
    motion,
    configure(next) {
      pass.configure!(next);
      // Against a copy of the obscurance's settings as they were: the blend's own may change
      // without a restart.
      if (!settings || !sameSettings(settings, next, OBSCURANCE_SETTINGS)) {
        valid = false;
        settings = copySettings(next);
      }
    },
    begin(camera) {
      historyFor(frame.width, frame.height);
      // With no last frame, last frame's camera is this one: motion is zero where nothing moves.
      if (!valid) copyCamera(previous, camera);
      return frames;
    },
    render(inputs, at) {
      const { targets, framebuffer } = historyFor(frame.width, frame.height);
      const write: HistoryTarget = frames % 2 === 0 ? 'history0' : 'history1';
      const read: HistoryTarget = write === 'history0' ? 'history1' : 'history0';
      // With a region, the history outside it keeps what it last held: after a restart nothing
      // (frame count 0), so a pixel that moves in from the guard band starts a new history.
      const output: Output = { framebuffer: framebuffer[write], width: targets.width, height: targets.height, region: inputs.region };
      pass.render(
        {
          ...inputs,
          unbiased: inputs.unbiased === true,
          converge: inputs.converge === true,
          ...(valid ? { history: targets.textures[read] } : {}),
          previous,
          output,
        },
        at,
      );
      written = write;
      return targets.textures[write];
    },
    read(rect) {
      if (!history) throw new Error('alchemy-ao: the temporal stage has no history yet (no frame has accumulated)');
      return history.targets.read(written, rect);
    },
    still(camera, objects) {
      if (!valid || !objects || objects.length !== drawn.length) return false;
      if (!mat4ExactEquals(camera.view, previous.view) || !mat4ExactEquals(camera.projection, previous.projection)) return false;
      for (let i = 0; i < objects.length; i++) {
        const object = objects[i]!;
        const model = object.previousModel ?? models.get(object);
        if (object !== drawn[i] || !model || !mat4ExactEquals(object.model, model)) return false;
      }
      return true;
    },
    end(camera, objects) {
      copyCamera(previous, camera);
      drawn.length = 0;
      for (const object of objects) drawn.push(object);
      for (const object of objects) {
        const model = models.get(object);
        if (model) mat4Copy(model, object.model);
        else models.set(object, mat4Clone(object.model));
      }
      frames++;
      valid = true;
    },
    reset() {
      valid = false;
    },
    dispose() {
      pass.dispose();
      resources.dispose();
      history = undefined;
    },
  };
}
