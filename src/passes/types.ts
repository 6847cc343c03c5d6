/** What every pass shares: where it draws and the frame it draws for. */
import type { Rect } from '../gl/targets.js';
import type { Params } from '../params.js';
import type { Camera } from '../scene/camera.js';

/** A render destination: a framebuffer (null = the canvas) and its size in pixels. */
export interface Output {
  framebuffer: WebGLFramebuffer | null;
  width: number;
  height: number;
  /**
   * The texture at its first colour attachment, where the owner says: a pass that writes a
   * second attachment of its own (the bitmask's sector masks) makes a framebuffer of the two.
   */
  texture?: WebGLTexture;
  /**
   * The part of it to draw (default: all of it). A full-screen pass draws only there; its
   * fragments keep their window coordinates, so a shader's texture coordinate
   * (gl_FragCoord / size) is the same as when it draws the whole target.
   */
  region?: Rect;
}

/**
 * What changes every frame, as every pass draws it: the camera and where the frame stands in a
 * temporal sequence. The settings are not here: an owner pushes them to each pass when they change
 * (Pass.configure), and the pass derives its #defines and uniform values from them there, once.
 */
export interface Frame {
  camera: Camera;
  /**
   * Which frame of the temporal sequence this is (src/ao-frame.ts counts them): the AO passes
   * offset their sampling pattern by the R2 sequence at this index (src/uniforms.ts
   * temporalJitter). 0 or absent: the same pattern every frame.
   */
  frameIndex?: number;
  /**
   * While frames accumulate, where the owner knows what it draws (the pipeline) or the app says
   * (AOOnlyInputs.still): whether nothing moved since the last frame (its camera, its objects, the
   * settings, no cut). Undefined: not accumulating, or nobody can tell. A pass that keeps state of
   * its own between frames (the bitmask's masks) reads it.
   */
  still?: boolean;
}

/** What every AO estimator reads (GTAO, the bitmask, Alchemy, Crytek, the ray tracer): a view-space depth and normal, and where it draws. */
export interface AOPassInputs {
  /** View-space z (R32F), 0 = background. */
  depth: WebGLTexture;
  /** Unit view-space normal, packed (RGBA8: shaders/chunks/normal.glsl). */
  normal: WebGLTexture;
  /** The depth MIP chain the slice estimators' far steps read with `depthMips` (src/techniques/slice/depth-mips.ts). */
  depthMips?: { texture: WebGLTexture; levels: number };
  /**
   * The ray tracer only: the G-buffer's motion target, whose alpha marks the objects its BVH does
   * not hold (GBufferInputs.traced). Its occluder pass (GTAO's march) takes samples on them as the
   * only occluders, and the visibility they leave relative to none (1 where none is near) is
   * multiplied into the traced one.
   */
  occluders?: WebGLTexture;
  /** A target the pass may draw into before its output (the filter's intermediate, free until the filter runs): where the ray tracer's occluder pass draws. */
  scratch?: Output;
  output: Output;
}

/**
 * One pass: render its inputs into an output; dispose deletes everything it created. A pass that
 * reads settings has `configure`, which its owner calls before the first render and again after
 * every change of the settings, never once a frame.
 */
export interface Pass<Inputs> {
  /** Takes the settings the pass reads (a validated, complete record: validateParams) and derives from them what its draws need. */
  configure?(settings: Readonly<Params>): void;
  /** Draws into `inputs.output` for this frame's camera, with the settings it was last given. */
  render(inputs: Inputs, frame: Frame): void;
  /** Deletes every GL object the pass created. */
  dispose(): void;
}

export function bindOutput(gl: WebGL2RenderingContext, output: Output): void {
  gl.bindFramebuffer(gl.FRAMEBUFFER, output.framebuffer);
  const region = output.region;
  if (region) gl.viewport(region.x, region.y, region.width, region.height);
  else gl.viewport(0, 0, output.width, output.height);
}

/** The error a pass (or stage) that reads settings throws when it is asked to draw before it was given them. */
export function unconfigured(name: string): Error {
  return new Error(`alchemy-ao: '${name}' was asked to draw before it was given its settings (configure)`);
}
