/**
 * Every estimator's pass, by technique: what the obscurance stage (src/obscurance.ts) creates and
 * runs. Each is also a value of its own (gtaoEstimator, ...), so that an app choosing its
 * estimators at build time (createAOOnlyWith) bundles only those: the stage imports none of them,
 * its caller hands it the list.
 */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import type { AOPassInputs, Pass } from '../passes/types.js';
import { createAlchemyPass } from './alchemy/pass.js';
import { createBitmaskPass } from './bitmask/pass.js';
import { createCrytekPass } from './crytek/pass.js';
import { createGtaoPass } from './gtao/pass.js';
import type { ScreenTechnique, Technique } from './names.js';

/** One AO estimator as the obscurance stage takes it: the technique it is and how to make its pass. */
export interface Estimator<T extends Technique = Technique> {
  readonly technique: T;
  /** Makes its pass: called once, when the obscurance stage is created. */
  readonly create: (gl: WebGL2RenderingContext, triangle: FullscreenTriangle) => Pass<AOPassInputs>;
  /**
   * Each frame is an unbiased estimate of the truth itself (the ray tracer): a still view's
   * temporal history averages its raw frames without limit (TemporalInputs.converge).
   */
  readonly unbiased?: boolean;
}

export const alchemyEstimator: Estimator<'alchemy'> = { technique: 'alchemy', create: createAlchemyPass };
export const crytekEstimator: Estimator<'crytek'> = { technique: 'crytek', create: createCrytekPass };
export const gtaoEstimator: Estimator<'gtao'> = { technique: 'gtao', create: createGtaoPass };
export const bitmaskEstimator: Estimator<'bitmask'> = { technique: 'bitmask', create: createBitmaskPass };

/**
 * Every screen-space technique's estimator: the compiler names one that lacks it. The ray tracer's
 * is not here: it reads a BVH, so it comes with the ray scene that holds one (alchemy-ao/raytraced,
 * RayScene.estimator), and an app that never builds one never bundles it.
 */
export const TECHNIQUE_PASSES: { readonly [T in ScreenTechnique]: Estimator<T> } = {
  alchemy: alchemyEstimator,
  crytek: crytekEstimator,
  gtao: gtaoEstimator,
  bitmask: bitmaskEstimator,
};

/** Every screen-space estimator, as the pipeline, createAOOnly and the three.js passes run them (any such `technique` at run time; 'raytraced' once they are given a ray scene). */
export const EVERY_ESTIMATOR: readonly Estimator[] = /* @__PURE__ */ Object.freeze(/* @__PURE__ */ Object.values(TECHNIQUE_PASSES));

/**
 * What the obscurance stage needs of a ray scene (alchemy-ao/raytraced createRayScene): the context
 * its textures live on, the estimator that traces them (its pass also estimates on screen what the
 * BVH does not hold: AOPassInputs.occluders), and whether it was disposed.
 */
export interface RayTracedScene {
  readonly gl: WebGL2RenderingContext;
  readonly estimator: Estimator<'raytraced'>;
  readonly disposed: boolean;
}

/**
 * How a pass that owns its context (the three.js passes) gets a ray scene: it calls this with its
 * context when 'raytraced' first draws, and again after a context loss, and disposes what it got.
 * alchemy-ao/raytraced's rayTracing(bvh) makes one.
 */
export type RaySceneSource = (gl: WebGL2RenderingContext) => OwnedRayScene;

/** A ray scene its holder disposes (what a RaySceneSource makes). */
export interface OwnedRayScene extends RayTracedScene {
  /** Deletes its textures. */
  dispose(): void;
}
