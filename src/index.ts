/**
 * alchemy-ao: screen-space ambient occlusion for WebGL2 (GTAO, Alchemy AO, Crytek SSAO). The public API, and nothing else.
 */
export { createPipeline, TARGETS, type Pipeline, type TargetName } from './pipeline.js';
export { guardBandCamera, guardPixels, viewportRegion } from './guard-band.js';
export {
  schema,
  defaultParams,
  validateParam,
  validateParams,
  withParams,
  paramNames,
  PIPELINE_ONLY_NAMES,
  describeRange,
  DEBUG_VIEWS,
  TECHNIQUES,
  SAMPLERS,
  FILTERS,
  type Filter,
  type Params,
  type ParamName,
  type PipelineOnlyName,
  type ParamSpec,
  type ParamGroup,
  type NumberParam,
  type EnumParam,
  type BooleanParam,
  type DebugView,
  type Technique,
} from './params.js';
export { createGBufferPass, type GBufferInputs, type SceneInput, type MotionInputs } from './passes/gbuffer.js';
export { createTemporalPass, type TemporalPassInputs } from './passes/temporal.js';
export { createTemporalStage, TEMPORAL_TARGETS, type TemporalStage, type TemporalInputs } from './temporal.js';
export { createAlchemyPass, type AlchemyInputs } from './passes/alchemy.js';
export { createCrytekPass, type CrytekInputs } from './passes/crytek.js';
export { createGtaoPass, type GtaoInputs } from './passes/gtao.js';
export { createSeparableBlurPass, createBilateral2dPass, createBoxBlurPass, type SeparableBlurInputs, type FilterInputs } from './passes/blur.js';
export { createFullscreenPass, type FullscreenPassSpec } from './passes/fullscreen-pass.js';
export { createShadingPass, type ShadingInputs } from './passes/shading.js';
export type { Output, Frame, Pass } from './passes/types.js';
export { createFullscreenTriangle, type FullscreenTriangle } from './gl/fullscreen.js';
export { createTargets, type Targets, type TargetSpec, type Rect, type TargetFormat } from './gl/targets.js';
export { createResources, type Resources } from './gl/resources.js';
export { MissingExtensionError, assertNoGlError, describeContext } from './gl/context.js';
export { ContextLostError, DisposedError } from './gl/lifecycle.js';
export { ShaderError } from './gl/program.js';
export type { SamplerName } from './sampling/kernel.js';
export { createRandom } from './sampling/prng.js';
export { orbitCamera, orbitRotate, orbitZoom, orbitEye, orbitAround, cameraPath, CAMERA_PATHS, CAMERA_PATH_FRAMES, type CameraPath, type Camera, type OrbitState } from './scene/camera.js';
export { parseObj, prepareObj, parseMtl, ModelError, type ObjInput } from './scene/obj.js';
export { loadObj, type LoadedModel, type LoadProgress } from './scene/load.js';
export { parsePly } from './scene/ply.js';
export { createGpuScene, type GpuScene, type ImageMap } from './scene/gpu.js';
export { meshFromArrays, mergeMeshes, boundingSphere, computeBounds, type MeshArrays, type MeshData, type MaterialData, type MeshGroup, type Bounds } from './scene/mesh.js';
export { createAOOnly, AO_ONLY_TARGETS, type AOOnly, type AOOnlyInputs, type AOOnlyOptions } from './ao-only.js';
export { createObscuranceStage, OBSCURANCE_TARGETS, type ObscuranceStage, type ObscuranceInputs, type ObscuranceResult } from './obscurance.js';
export { createGpuTimer, type GpuTimer } from './gl/timer.js';
export { PRESETS, PRESET_NAMES, type PresetName } from './presets.js';
export { filesFetch, pickObj, FILES_ORIGIN } from './scene/files.js';
export { buildRoom, buildPlane, buildCrease, buildMover, moverModel, MOVER_PERIOD, ROOM, ROOM_FILES, PLANE, CREASE, type BuiltinScene } from './scene/builtin.js';
export { stateToQuery, stateFromQuery, parseCamera, formatCamera } from './url-state.js';
