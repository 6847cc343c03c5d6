/**
 * The public entry's exports, listed: adding one (or taking one away) is a decision made here, in
 * review, not a side effect of the layering test sending a page to the public entry. What only
 * this repository's instruments and demo read lives in alchemy-ao/internals.
 */
import { describe, expect, it } from 'vitest';
import * as api from '../../src/index.js';
import * as internals from '../../src/internals.js';

/** The values 'alchemy-ao' exports (its types are not listed: they cost an app nothing). */
const PUBLIC = [
  // The two ways to run it, and the AO-only mode's choice of estimators.
  'createPipeline', 'createAOOnly', 'createAOOnlyWith', 'AO_ONLY_TARGETS', 'temporalAccumulation', 'EVERY_FEATURE',
  'alchemyEstimator', 'crytekEstimator', 'gtaoEstimator', 'bitmaskEstimator', 'EVERY_ESTIMATOR',
  // The settings: the schema, its checks, its lists, the presets.
  'schema', 'defaultParams', 'validateParam', 'validateParams', 'settingsProblem', 'withParams', 'techniqueReads', 'AO_SETTING_NAMES', 'PIPELINE_ONLY_NAMES', 'STUDY_ONLY_NAMES',
  'DEBUG_VIEWS', 'TECHNIQUES', 'KERNEL_TECHNIQUES', 'SLICE_TECHNIQUES', 'SCREEN_TECHNIQUES', 'SAMPLERS', 'FILTERS', 'PRESETS', 'PRESET_NAMES',
  // The passes, for a frame an app composes itself (docs/guide.md, "The pieces").
  'createGBufferPass', 'createAlchemyPass', 'createCrytekPass', 'createGtaoPass', 'createBitmaskPass', 'createSeparableBlurPass', 'createBilateral2dPass',
  'createBoxBlurPass', 'createShadingPass', 'createFullscreenPass', 'createFullscreenTriangle', 'guardBandCamera',
  // Meshes on the GPU, timing, and the errors an app may catch.
  'createGpuScene', 'meshFromArrays', 'mergeMeshes', 'boundingSphere', 'computeBounds', 'createGpuTimer',
  'describeContext', 'assertNoGlError', 'MissingExtensionError', 'ContextLostError', 'DisposedError', 'ShaderError',
];

describe("the public entry ('alchemy-ao')", () => {
  it('exports exactly the listed values', () => {
    expect(Object.keys(api).sort()).toEqual([...PUBLIC].sort());
  });

  it("keeps the instruments' needs in alchemy-ao/internals, not beside the API", () => {
    for (const name of ['PARAM_DOCS', 'paramNames', 'describeRange', 'OBSCURANCE_GROUPS', 'isObscuranceSetting', 'TARGETS', 'viewportRegion', 'guardPixels', 'createRandom', 'createTemporalPass']) {
      expect(Object.keys(internals), name).toContain(name);
      expect(Object.keys(api), name).not.toContain(name);
    }
  });
});
