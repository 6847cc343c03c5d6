/**
 * AO-only mode: for an app that renders its own frame. It takes the app's depth texture (and
 * optionally its view-space normals) with the projection matrix, and returns an obscurance
 * texture the app multiplies into its own ambient term. Perspective and orthographic
 * projections both work; without normals they are reconstructed from depth.
 *
 *   app depth (+ normals) -> prepare (view z, normal) -> AO -> filter [-> temporal] -> ao texture
 *
 * With the `temporal` setting the app passes its view matrix too, and the history is reprojected
 * through depth and last frame's camera; an app that draws motion vectors (as the full pipeline's
 * G-buffer does) passes them instead, so a moving object's history follows it rather than being
 * left to the neighbourhood clamp.
 */
import type { mat4 } from 'gl-matrix';
import { mat4Create, mat4Determinant } from './math.js';
import { createFullscreenTriangle } from './gl/fullscreen.js';
import { checkInputTexture } from './gl/input-texture.js';
import { buildOwned, checkFrameSize, createLifecycle } from './gl/lifecycle.js';
import { createResources } from './gl/resources.js';
import { createTargets, type TargetSpec } from './gl/targets.js';
import { AO_FRAME_TARGETS, createAOFrame, EVERY_FEATURE, type AOFeatures } from './ao-frame.js';
import { copySettings, defaultParams, PIPELINE_ONLY_NAMES, sameSettings, withParams, type Params, type PipelineOnlyName } from './params.js';
import { createFullscreenPass } from './passes/fullscreen-pass.js';
import type { Output } from './passes/types.js';
import type { Estimator, RayTracedScene } from './techniques/passes.js';
import { TECHNIQUES } from './techniques/names.js';
import { projectionConstants, createProjectionConstants } from './uniforms.js';
import prepareFragment from '../shaders/prepare.frag.glsl?raw';
import clampFragment from '../shaders/clamp.frag.glsl?raw';

export const AO_ONLY_TARGETS = {
  depth: { format: 'r32f', doc: 'view-space z from the app depth buffer; 0 = background' },
  normal: { format: 'normal8', doc: "rgb unit view-space normal (packed, as the G-buffer's), from the app or reconstructed from depth" },
  ...AO_FRAME_TARGETS,
} as const satisfies Record<string, TargetSpec>;

export interface AOOnlyInputs {
  /** The app's depth texture (DEPTH_COMPONENT16/24/32F, or view z: see `depthEncoding`), the same size as the AO targets. */
  depth: WebGLTexture;
  /** Optional view-space normals; without them, normals are reconstructed from depth. */
  normal?: WebGLTexture;
  /** The projection the app rendered `depth` with (column-major, as gl-matrix and three.js store it). */
  projection: ArrayLike<number>;
  /** World -> view (column-major, rigid): needed with the `temporal` setting, to carry last frame's obscurance into this one. */
  view?: ArrayLike<number>;
  /**
   * Optional, with `temporal`: per pixel, rg = this frame's texture coordinate minus last frame's
   * for the surface drawn there, b = that surface's view z last frame (a float texture, RGBA16F or
   * RGBA32F, NEAREST, the AO's size). Without it the history is reprojected through depth.
   */
  motion?: WebGLTexture;
  /**
   * Optional, with `temporal`: the app's word that nothing it draws moved or changed since the
   * last render (the camera is compared here as well). A still view lets the ray tracer average
   * its frames without limit and the bitmask refine its masks, as the full pipeline does when it
   * sees nothing move. Left out or false: the history blends as under motion.
   */
  still?: boolean;
}

export interface AOOnlyOptions {
  width: number;
  height: number;
  /** How `normal` stores a vector: 'unit' = rgb in [0, 1] (n * 0.5 + 0.5), 'signed' = as is. */
  normalEncoding?: 'unit' | 'signed';
  /**
   * What `depth` holds: 'hardware' = a depth buffer written through `projection` (the default);
   * 'view-z' = a float texture whose r is view-space z (negative in front of the camera, 0 where
   * nothing was drawn), for depth buffers with another mapping (logarithmic, reversed).
   */
  depthEncoding?: 'hardware' | 'view-z';
}

export interface AOOnly {
  /** Renders the obscurance of `inputs` with `params` (a patch over the defaults); returns the texture whose r channel holds it (1 = unoccluded). */
  render(inputs: AOOnlyInputs, params?: Partial<Params>): WebGLTexture;
  /** Temporal accumulation starts again at the next frame: call it on a camera cut. */
  resetHistory(): void;
  /**
   * The static scene the 'raytraced' technique traces, in world space (createRayScene from
   * alchemy-ao/raytraced), or undefined to drop it; render then needs `view` to place the rays.
   * It stays the app's to dispose.
   */
  setRayScene(scene: RayTracedScene | undefined): void;
  /** Resizes the targets to the app's depth texture; does nothing when unchanged. */
  resize(width: number, height: number): void;
  /** Reads a target back (tests, the study): 4 floats per pixel, rows bottom-up. */
  readTarget(name: keyof typeof AO_ONLY_TARGETS): Float32Array;
  /** Reads back the obscurance the last render returned (in r of 4 floats per pixel, rows bottom-up), whichever target holds it; all 1 before the first. */
  readObscurance(): Float32Array;
  readonly width: number;
  readonly height: number;
  /** Deletes every GL object this created. The app's textures are the app's. */
  dispose(): void;
}

interface PrepareInputs {
  depth: WebGLTexture;
  normal?: WebGLTexture;
  projection: mat4;
  output: Output;
}

const NO_PATCH: Partial<Params> = Object.freeze({});
/** The full pipeline's own settings, as this mode runs them: off. */
const NO_PIPELINE = Object.freeze(Object.fromEntries(PIPELINE_ONLY_NAMES.map((name) => [name, 0]))) as Pick<Params, PipelineOnlyName>;

/**
 * Why 16 numbers cannot be a projection, or undefined: every entry finite and the matrix
 * invertible (a 0-height canvas gives an infinite aspect and a matrix of determinant 0).
 */
export function projectionProblem(m: ArrayLike<number>): string | undefined {
  for (let i = 0; i < 16; i++) if (typeof m[i] !== 'number' || !Number.isFinite(m[i])) return `entry ${i} is ${String(m[i])}, not a finite number`;
  const det = mat4Determinant(m as unknown as mat4);
  if (!Number.isFinite(det) || det === 0)
    return 'it is singular (determinant 0): no view position can be recovered from it (a canvas of height 0 gives such a matrix)';
  return undefined;
}

/**
 * Creates the AO-only mode for an app that renders its own frame, with every estimator and
 * temporal accumulation (any setting can change at run time); see the module comment.
 * Throws TypeError or RangeError for bad options (a size past the context's largest texture
 * included, before anything is made), ContextLostError on a lost context; a create that fails
 * deletes what it made.
 */
export function createAOOnly(gl: WebGL2RenderingContext, options: AOOnlyOptions): AOOnly {
  return createAOOnlyWith(EVERY_FEATURE, gl, options);
}

/**
 * createAOOnly with only the estimators (and, optionally, temporal accumulation) in `features`,
 * so that an app's bundle holds only those: render refuses a `technique` it was not given, or
 * `temporal` without `temporalAccumulation`, with the last frame's obscurance kept. Without
 * temporal accumulation the history targets are not allocated either.
 *
 *   createAOOnlyWith({ estimators: [gtaoEstimator] }, gl, { width, height })
 */
export function createAOOnlyWith(features: AOFeatures, gl: WebGL2RenderingContext, options: AOOnlyOptions): AOOnly {
  if (!gl || typeof gl.isContextLost !== 'function') throw new TypeError('alchemy-ao: createAOOnly needs a WebGL2RenderingContext');
  if (!features || !Array.isArray(features.estimators) || features.estimators.length === 0)
    throw new TypeError('alchemy-ao: createAOOnlyWith needs features { estimators: [...] } with at least one estimator (e.g. gtaoEstimator)');
  features.estimators.forEach((e: unknown, i) => {
    const estimator = e as Partial<Estimator> | null;
    if (
      typeof estimator !== 'object' ||
      estimator === null ||
      typeof estimator.create !== 'function' ||
      !(TECHNIQUES as readonly unknown[]).includes(estimator.technique)
    ) {
      throw new TypeError(
        `alchemy-ao: createAOOnlyWith features.estimators[${i}] is ${typeof e === 'string' ? `'${e}'` : String(e)}, not an estimator (gtaoEstimator, alchemyEstimator, ...: the values, not their names)`,
      );
    }
  });
  if (features.temporal !== undefined && typeof features.temporal !== 'function')
    throw new TypeError(`alchemy-ao: createAOOnlyWith features.temporal is ${String(features.temporal)}, not temporalAccumulation (leave it out for none)`);
  const resources = createResources(gl);
  checkFrameSize(gl, 'createAOOnly option', options?.width, options?.height);
  const encoding = options.normalEncoding ?? 'unit';
  if (encoding !== 'unit' && encoding !== 'signed')
    throw new RangeError(`alchemy-ao: createAOOnly option 'normalEncoding' = '${String(encoding)}' is not one of 'unit', 'signed'`);
  const depthEncoding = options.depthEncoding ?? 'hardware';
  if (depthEncoding !== 'hardware' && depthEncoding !== 'view-z')
    throw new RangeError(`alchemy-ao: createAOOnly option 'depthEncoding' = '${String(depthEncoding)}' is not one of 'hardware', 'view-z'`);
  const constants = createProjectionConstants();
  const { value: parts, dispose } = buildOwned((own) => {
    own(resources);
    // The history is the temporal stage's own (made when it first accumulates), not among these.
    const targets = createTargets(gl, resources, AO_ONLY_TARGETS);
    targets.resize(options.width, options.height);
    const triangle = own(createFullscreenTriangle(gl));
    return {
      targets,
      triangle,
      prepareFramebuffer: targets.framebuffer(['depth', 'normal']),
      scratch: resources.framebuffer(),
      prepare: own(
        createFullscreenPass<PrepareInputs>(gl, triangle, {
          name: 'prepare-depth',
          fragment: prepareFragment,
          defines: ({ normal }) => ({
            DEPTH_IS_VIEW_Z: depthEncoding === 'view-z',
            HAS_NORMALS: normal !== undefined,
            NORMALS_UNIT_ENCODED: encoding === 'unit',
          }),
          uniforms: ({ depth, normal, projection }) => ({
            uSourceDepth: depth,
            ...(normal ? { uSourceNormal: normal } : {}),
            uProjection: projection,
            ...projectionConstants(projection, constants),
          }),
        }),
      ),
      aoFrame: own(createAOFrame(gl, triangle, targets, features)),
      aoFramebuffer: targets.framebuffer(['ao']),
      clamp: own(
        createFullscreenPass<{ ao: WebGLTexture; output: Output }>(gl, triangle, {
          name: 'clamp',
          fragment: clampFragment,
          defines: () => ({}),
          uniforms: ({ ao }) => ({ uAO: ao }),
        }),
      ),
    };
  });
  const { targets, prepareFramebuffer, scratch, prepare, aoFrame, aoFramebuffer, clamp } = parts;
  const life = createLifecycle(gl, 'AOOnly', targets.textures.depth);
  const projection = mat4Create();
  const view = mat4Create();
  const camera = { view, projection, near: 0, far: 0 };
  const defaults = defaultParams();
  let lastPatch: Partial<Params> | undefined;
  let params = defaults;
  // The inputs checked last (textures, and the projection by value): checked again only when one
  // changes or the size does, so a steady frame costs three comparisons.
  let checkedDepth: unknown;
  let checkedNormal: unknown;
  let checkedMotion: unknown;
  // Float64: three hands over plain (double) arrays, which a Float32 copy would never equal again.
  const checkedProjection = new Float64Array(16).fill(NaN);
  /** The target the last render returned. */
  let returned: keyof typeof AO_ONLY_TARGETS | 'history' | undefined;

  return {
    get width() {
      return targets.width;
    },
    get height() {
      return targets.height;
    },
    render(inputs, patch = NO_PATCH) {
      life.check('render');
      if (!inputs || !inputs.depth) throw new TypeError('alchemy-ao: AOOnly.render needs { depth, projection }');
      if (!inputs.projection || inputs.projection.length !== 16)
        throw new TypeError("alchemy-ao: AOOnly.render input 'projection' must be 16 numbers (a column-major mat4)");
      let changed = false;
      for (let i = 0; i < 16; i++) if (inputs.projection[i] !== checkedProjection[i]) changed = true;
      if (changed) {
        const problem = projectionProblem(inputs.projection);
        if (problem) throw new RangeError(`alchemy-ao: AOOnly.render input 'projection': ${problem}`);
        for (let i = 0; i < 16; i++) checkedProjection[i] = inputs.projection[i]!;
      }
      if (inputs.depth !== checkedDepth) {
        checkInputTexture(gl, scratch, targets.textures.depth, inputs.depth, depthEncoding === 'view-z' ? 'view-z' : 'depth', 'depth');
        checkedDepth = inputs.depth;
      }
      if (inputs.normal !== undefined && inputs.normal !== checkedNormal) {
        checkInputTexture(gl, scratch, targets.textures.depth, inputs.normal, 'normal', 'normal');
        checkedNormal = inputs.normal;
      }
      if (inputs.motion !== undefined && inputs.motion !== checkedMotion) {
        checkInputTexture(gl, scratch, targets.textures.depth, inputs.motion, 'motion', 'motion');
        checkedMotion = inputs.motion;
      }
      // The defaults with this patch, validated again only when a setting changed: compared by
      // value against a copy, so a patch changed in place is seen, and a steady one costs no
      // validation per frame.
      if (lastPatch === undefined || !sameSettings(patch, lastPatch)) {
        if (typeof patch !== 'object' || patch === null)
          throw new TypeError(
            `alchemy-ao: AOOnly.render settings must be an object (a patch over the defaults), got ${patch === null ? 'null' : typeof patch}`,
          );
        // The pipeline's own settings do not apply here: their defaults are ignored, and a patch
        // that asks for one is refused.
        for (const name of PIPELINE_ONLY_NAMES) {
          if (name in patch && patch[name] !== 0)
            throw new RangeError(
              `alchemy-ao: AOOnly.render setting '${name}' = ${String(patch[name])} is the full pipeline's (it needs a G-buffer drawn past the viewport, and the AO-only mode reads your depth as it is); leave it out or at 0`,
            );
        }
        const next = { ...withParams(defaults, patch), ...NO_PIPELINE };
        const problem = aoFrame.problem(next);
        if (problem) throw new RangeError(`alchemy-ao: AOOnly.render: ${problem}`);
        params = next;
        lastPatch = copySettings(patch);
        aoFrame.configure(params);
      }
      if (params.technique === 'raytraced') {
        // The ray scene may have changed (or been disposed) since the settings were checked.
        const problem = aoFrame.problem(params);
        if (problem) throw new RangeError(`alchemy-ao: AOOnly.render: ${problem}`);
        if (!inputs.view || inputs.view.length !== 16)
          throw new TypeError("alchemy-ao: AOOnly.render with 'raytraced' needs input 'view' (world -> view, 16 numbers)");
      }
      if (inputs.still !== undefined && typeof inputs.still !== 'boolean')
        throw new TypeError(`alchemy-ao: AOOnly.render input 'still' must be true or false (or left out), got ${typeof inputs.still}`);
      if (params.temporal && (!inputs.view || inputs.view.length !== 16))
        throw new TypeError("alchemy-ao: AOOnly.render with 'temporal' needs input 'view', the world -> view matrix (16 numbers, column-major)");
      for (let i = 0; i < 16; i++) projection[i] = inputs.projection[i]!;
      if (inputs.view) for (let i = 0; i < 16; i++) view[i] = inputs.view[i]!;
      const frame = aoFrame.begin(camera);
      prepare.render(
        {
          depth: inputs.depth,
          ...(inputs.normal ? { normal: inputs.normal } : {}),
          projection,
          output: { framebuffer: prepareFramebuffer, width: targets.width, height: targets.height },
        },
        frame,
      );
      const t = targets.textures;
      const { ao, target } = aoFrame.render({ depth: t.depth, normal: t.normal, motion: inputs.motion, still: inputs.still }, frame);
      returned = target;
      // Without a filter the frame ends on a float target, whose estimate may pass 1: the texture
      // handed out holds [0, 1], as the app's ambient term expects ('ao' is unused this frame).
      if (params.filter === 'none' && target !== 'ao') {
        clamp.render({ ao, output: { framebuffer: aoFramebuffer, width: targets.width, height: targets.height } }, frame);
        returned = 'ao';
      }
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      return returned === 'ao' ? t.ao : ao;
    },
    resize(width, height) {
      life.check('resize');
      checkFrameSize(gl, 'AOOnly.resize', width, height);
      // The inputs must now be of the new size: checked again at the next frame.
      if (targets.resize(width, height)) checkedDepth = checkedNormal = checkedMotion = returned = undefined;
    },
    resetHistory: () => {
      life.check('resetHistory');
      aoFrame.reset();
    },
    setRayScene: (scene) => {
      life.check('setRayScene');
      aoFrame.setRayScene(scene);
    },
    readTarget: (name) => {
      life.check('readTarget');
      if (typeof name !== 'string' || !(name in AO_ONLY_TARGETS))
        throw new RangeError(`alchemy-ao: AOOnly.readTarget('${String(name)}'): no such target (targets: ${Object.keys(AO_ONLY_TARGETS).join(', ')})`);
      return targets.read(name);
    },
    readObscurance() {
      life.check('readObscurance');
      if (returned === 'history') return aoFrame.readHistory();
      return returned ? targets.read(returned) : new Float32Array(targets.width * targets.height * 4).fill(1);
    },
    dispose() {
      if (life.end()) dispose();
    },
  };
}
