import type { ParamSpec } from '../../params.js';

/** Alchemy AO's own settings (McGuire et al., HPG 2011): where the kernel lies, and the estimator's beta, sigma, k and epsilon. */
export const ALCHEMY_SETTINGS = {
  sampleSpace: {
    kind: 'enum',
    group: 'ao',
    techniques: ['alchemy'],
    value: 'screen',
    options: ['screen', 'hemisphere'],
    compileTime: true,
    label: 'sample space',
    // Screen: the sampling of McGuire et al.'s paper, and the cheaper of the two (no 3D rotation
    // or projection per sample; docs/performance.md). Hemisphere: the thesis' form, which the
    // study compares it with.
  },
  bias: {
    kind: 'number',
    group: 'ao',
    techniques: ['alchemy'],
    value: 0.005,
    min: 0,
    max: 0.1,
    step: 0.0005,
    symbol: 'beta',
    label: 'bias beta',
    // The thesis' value: enough to hide depth-precision self-occlusion on flat floors.
  },
  intensity: {
    kind: 'number',
    group: 'ao',
    techniques: ['alchemy'],
    value: 0.5,
    min: 0,
    max: Infinity,
    sliderMax: 2,
    step: 0.001,
    symbol: 'sigma',
    label: 'intensity sigma',
    // With r = 1 and k = 2, the built-in room's floor-wall crease reads about 0.5, as
    // cosine-weighted AO of a 90-degree crease does. (The thesis' study used 0.05 with r = 0.5, k = 6.)
  },
  contrast: {
    kind: 'number',
    group: 'ao',
    techniques: ['alchemy'],
    value: 2,
    min: 0.1,
    max: 10,
    step: 0.1,
    symbol: 'k',
    label: 'contrast k',
    // Deepens creases without greying open floor; the thesis' study used 6.
  },
  epsilon: {
    kind: 'number',
    group: 'ao',
    techniques: ['alchemy'],
    value: 1e-4,
    min: 1e-6,
    max: Infinity,
    sliderMax: 0.01,
    step: 1e-6,
    symbol: 'epsilon',
    studyOnly: true,
    label: 'epsilon',
    // McGuire et al., HPG 2011: small against v.v at the kernel's smallest distance (0.1 r)^2.
  },
} as const satisfies Record<string, ParamSpec>;
