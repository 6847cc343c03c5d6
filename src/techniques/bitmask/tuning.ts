/** The bitmask's auto-tune axes (R, slices, its thickness, the march's reach, the filter's normal weight), and its sweeps in the study. */
import { SLICE_SETTINGS } from '../slice/settings.js';
import { sliceLayoutStudies, sliceReachStudies, withDefault } from '../slice/tuning.js';
import { BITMASK_SETTINGS } from './settings.js';
import type { TechniqueTuning } from '../tuning.js';

export const BITMASK_TUNING: TechniqueTuning = {
  variants: [{ name: 'bitmask', patch: { technique: 'bitmask' } }],
  axes: (quick) => [
    ['range', quick ? [1, 2] : [1, 1.5, 2]],
    ['slices', quick ? [2] : [1, 2]],
    ['thickness', withDefault(quick ? [0.25] : [0.25, 0.5, 1, 2], BITMASK_SETTINGS.thickness.value)],
    ['reach', withDefault(quick ? [] : [1, 1.25], SLICE_SETTINGS.reach.value)],
    ['blurNormalPower', quick ? [0] : [0, 8]],
  ],
  studies: (quick) => [
    { study: 'techniques', label: 'bitmask', patch: { technique: 'bitmask', samples: 16 } },
    // Its thickness (in r) and what more samples buy it (at the default range).
    ...withDefault(quick ? [0.25] : [0.1, 0.25, 0.5, 1, 2, 4], BITMASK_SETTINGS.thickness.value).map((thickness) => ({
      study: 'bitmask thickness',
      label: `bitmask, thickness ${thickness}`,
      patch: { technique: 'bitmask', samples: 16, thickness } as const,
    })),
    ...[8, 16, 32].map((samples) => ({ study: 'bitmask samples', label: `bitmask N=${samples}`, patch: { technique: 'bitmask', samples } as const })),
    // The depth MIP chain for the far steps, at the default N and at twice it.
    ...[16, 32].map((samples) => ({
      study: 'depth MIP chain',
      label: `bitmask N=${samples}, depth MIP chain`,
      patch: { technique: 'bitmask', samples, depthMips: true } as const,
    })),
    ...sliceReachStudies('bitmask', quick),
    // Its N reads as few long marches or many short ones.
    ...sliceLayoutStudies('bitmask', quick),
  ],
};
