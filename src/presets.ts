/**
 * Named parameter sets: the thesis' own settings (Rouabeh 2018, §4.3-4.5), so its figures can be
 * reproduced from the panel or the URL, and `default`, which puts every AO and filter setting
 * back to the schema's defaults. A preset is a patch: what it does not name stays as it is.
 */
import { defaultParams, isObscuranceSetting, paramNames, type Params } from './params.js';
import { TUNED_PRESETS } from './tuned-presets.js';

/** Every AO, filter and temporal setting at its default. */
function obscuranceDefaults(): Partial<Params> {
  const params = defaultParams();
  return Object.fromEntries(paramNames.filter(isObscuranceSetting).map((name) => [name, params[name]])) as Partial<Params>;
}

export const PRESETS = {
  default: obscuranceDefaults(),
  // npm run study's auto-tune (src/tuned-presets.ts, generated from its output): per technique,
  // the setting whose worst scene class is closest to the ray-traced truth over the training
  // views at several radii. Their held-out scores against the defaults are in docs/study.md.
  ...TUNED_PRESETS,
  // AO and filter at half width and height, for slower GPUs (cost and error: docs/performance.md).
  'fast: half resolution': { resolution: 'half' },
  // Rouabeh 2018, §4.5, study A: r 0.5, beta 0.005, sigma 0.05, k 6; Gaussian blur strength 2, size 8.
  // The thesis' presets take range 0: its estimators had no range limit.
  'thesis: fixed study': {
    technique: 'alchemy',
    range: 0,
    sampleSpace: 'hemisphere',
    relativeToRadius: false,
    radius: 0.5,
    bias: 0.005,
    intensity: 0.05,
    contrast: 6,
    filter: 'gaussian',
    blurSigma: 2,
    blurRadius: 4,
  },
  // Mittring 2007; Rouabeh 2018, §4.3.4: the normal-oriented Crytek SSAO with radius 0.1, raised to the power 3.
  'thesis: Crytek': { technique: 'crytek', range: 0, relativeToRadius: false, radius: 0.1, crytekPower: 3 },
  // Rouabeh 2018, §2.6, §4.3.5: the separable Gaussian, strength 2, kernel size 8 (radius 4).
  'thesis: Gaussian': { filter: 'gaussian', blurSigma: 2, blurRadius: 4 },
  // Rouabeh 2018, §2.6, §4.3.5: the single-pass 2D bilateral, sigma_s 3, sigma_r 3.
  'thesis: bilateral': { filter: 'bilateral2d', blurSigma: 3, blurRangeSigma: 3 },
  // Rouabeh 2018, §2.6, §4.3.5: the 4x4 box, the size of the noise tile.
  'thesis: box': { filter: 'box' },
} as const satisfies Record<string, Partial<Params>>;

export type PresetName = keyof typeof PRESETS;
export const PRESET_NAMES = Object.keys(PRESETS) as PresetName[];
