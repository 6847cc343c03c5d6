/**
 * alchemy-ao: ambient occlusion for WebGL2 (GTAO, the visibility bitmask, Alchemy AO, Crytek SSAO in screen space; ray-traced
 * AO from alchemy-ao/raytraced). The public API, and nothing else:
 * the pipeline, the AO-only mode, the passes and the settings. Loading models, built-in scenes and
 * orbit cameras are 'alchemy-ao/scene'; the stages and targets the pipeline is built from, and
 * what only this repository's instruments and demo read (the settings' prose and groups, the
 * pipeline's target list, a seeded random source), are 'alchemy-ao/internals'. An app that
 * imports only this entry bundles no model loader and no worker. Its export list is held by
 * tests/unit/public-api.test.ts: adding one is a decision.
 */
export { createPipeline, type Pipeline, type TargetName, type ColourTargetName } from './pipeline.js';
export { guardBandCamera } from './guard-band.js';
export {
  schema,
  defaultParams,
  validateParam,
  validateParams,
  settingsProblem,
  withParams,
  PIPELINE_ONLY_NAMES,
  STUDY_ONLY_NAMES,
  AO_SETTING_NAMES,
  type AOSettingName,
  DEBUG_VIEWS,
  TECHNIQUES,
  KERNEL_TECHNIQUES,
  SLICE_TECHNIQUES,
  SCREEN_TECHNIQUES,
  SAMPLERS,
  FILTERS,
  type Filter,
  type Params,
  type ParamName,
  type PipelineOnlyName,
  type StudyOnlyName,
  type ParamSpec,
  type ParamGroup,
  techniqueReads,
  type NumberParam,
  type EnumParam,
  type BooleanParam,
  type DebugView,
  type Technique,
} from './params.js';
export { createGBufferPass, type GBufferInputs, type SceneInput, type MotionInputs } from './passes/gbuffer.js';
export { createAlchemyPass, type AlchemyInputs } from './techniques/alchemy/pass.js';
export { createCrytekPass, type CrytekInputs } from './techniques/crytek/pass.js';
export { createGtaoPass, type GtaoInputs, type GtaoVariant } from './techniques/gtao/pass.js';
export { createBitmaskPass, type BitmaskInputs } from './techniques/bitmask/pass.js';
export { createSeparableBlurPass, createBilateral2dPass, createBoxBlurPass, type SeparableBlurInputs, type FilterInputs } from './passes/blur.js';
export { createFullscreenPass, type FullscreenPassSpec } from './passes/fullscreen-pass.js';
export { createShadingPass, type ShadingInputs } from './passes/shading.js';
export type { Output, Frame, Pass, AOPassInputs } from './passes/types.js';
export type { Camera } from './scene/camera.js';
export type { Rect, TargetSpec, TargetFormat } from './gl/targets.js';
export { createFullscreenTriangle, type FullscreenTriangle } from './gl/fullscreen.js';
export { MissingExtensionError, assertNoGlError, describeContext } from './gl/context.js';
export { ContextLostError, DisposedError } from './gl/lifecycle.js';
export { ShaderError } from './gl/program.js';
export type { SamplerName } from './sampling/kernel.js';
export { createGpuScene, type GpuScene, type ImageMap } from './scene/gpu.js';
export {
  meshFromArrays,
  mergeMeshes,
  boundingSphere,
  computeBounds,
  type MeshArrays,
  type MeshData,
  type MaterialData,
  type MeshGroup,
  type Bounds,
} from './scene/mesh.js';
export { createAOOnly, createAOOnlyWith, AO_ONLY_TARGETS, type AOOnly, type AOOnlyInputs, type AOOnlyOptions } from './ao-only.js';
export { temporalAccumulation, EVERY_FEATURE, type AOFeatures } from './ao-frame.js';
export {
  alchemyEstimator,
  crytekEstimator,
  gtaoEstimator,
  bitmaskEstimator,
  EVERY_ESTIMATOR,
  type Estimator,
  type RayTracedScene,
  type RaySceneSource,
  type OwnedRayScene,
} from './techniques/passes.js';
export { createGpuTimer, type GpuTimer } from './gl/timer.js';
export { PRESETS, PRESET_NAMES, type PresetName } from './presets.js';
