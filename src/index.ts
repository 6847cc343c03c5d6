/**
 * alchemy-ao: screen-space ambient obscurance for WebGL2. The public API, and nothing else.
 */
export { createPipeline, TARGETS, type Pipeline, type TargetName } from './pipeline.js';
export {
  schema,
  defaultParams,
  validateParam,
  withParams,
  paramNames,
  DEBUG_VIEWS,
  TECHNIQUES,
  SAMPLERS,
  FILTERS,
  type Params,
  type ParamName,
  type ParamSpec,
  type DebugView,
} from './params.js';
export { createGBufferPass, type GBufferInputs } from './passes/gbuffer.js';
export { createAlchemyPass, type AlchemyInputs } from './passes/alchemy.js';
export { createBilateralPass, type BlurInputs } from './passes/bilateral.js';
export { createShadingPass, type ShadingInputs } from './passes/shading.js';
export type { Output, Frame, Pass } from './passes/types.js';
export { createFullscreenTriangle, type FullscreenTriangle } from './gl/fullscreen.js';
export { MissingExtensionError, assertNoGlError, describeContext } from './gl/context.js';
export { ShaderError } from './gl/program.js';
export { createKernel, radialScale, RADIAL_MIN, type SamplerName } from './sampling/kernel.js';
export { createNoise, NOISE_SIZE } from './sampling/noise.js';
export { gaussianWeights } from './sampling/gaussian.js';
export { createRandom } from './sampling/prng.js';
export { alchemyUniforms, blurUniforms, shadingUniforms } from './uniforms.js';
export { orbitCamera, orbitRotate, orbitZoom, orbitEye, type Camera, type OrbitState } from './scene/camera.js';
export { parseObj, prepareObj, parseMtl, ModelError, type ObjInput } from './scene/obj.js';
export { loadObj, type LoadedModel, type LoadProgress } from './scene/load.js';
export { createGpuScene, type GpuScene, type ImageMap } from './scene/gpu.js';
export type { MeshData, MaterialData, MeshGroup, Bounds } from './scene/mesh.js';
