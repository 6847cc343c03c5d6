/**
 * alchemy-ao/internals: the pieces the pipeline and the AO-only mode are built from, for tools
 * that measure them one by one (this repository's tests, study and bench) or an app that
 * assembles its own frame: render targets, the GL object record, the AO frame both modes run, and
 * the obscurance and temporal stages it is made of; and what this repository's demo, study and
 * bench read that an app has no use for (the settings' prose and groups, the pipeline's target
 * list, the guard band's pixel arithmetic, a seeded random source). Less stable than the public
 * entry: names and signatures here follow the pipeline.
 */
export { createTargets, type Targets, type TargetSpec, type Rect, type TargetFormat } from './gl/targets.js';
export { createResources, type Resources } from './gl/resources.js';
export { createAOFrame, AO_FRAME_TARGETS, type AOFrame, type AOFrameInputs, type AOFrameResult } from './ao-frame.js';
export { createObscuranceStage, OBSCURANCE_TARGETS, type ObscuranceStage, type ObscuranceInputs, type ObscuranceResult } from './obscurance.js';
export { createTemporalStage, type TemporalStage, type TemporalInputs } from './temporal/stage.js';
export { buildOwned, checkFrameSize, createLifecycle, type Lifecycle, type Disposable, type Owned } from './gl/lifecycle.js';
export { TARGETS } from './pipeline.js';
export { guardPixels, viewportRegion } from './guard-band.js';
export { paramNames, describeRange, OBSCURANCE_GROUPS, isObscuranceSetting, type ObscuranceGroup } from './params.js';
export { PARAM_DOCS } from './param-docs.js';
export { createTemporalPass, type TemporalPassInputs } from './temporal/pass.js';
export { createRandom } from './sampling/prng.js';
export { sliceLayout, SLICE_MAX_STEPS } from './techniques/slice/layout.js';
