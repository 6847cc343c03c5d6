/** Crytek's auto-tune axes (p, its depth bias, R; relative to r), and its rows in the study. */
import type { TechniqueTuning } from '../tuning.js';

export const CRYTEK_TUNING: TechniqueTuning = {
  variants: [{ name: 'crytek', patch: { technique: 'crytek' } }],
  axes: (quick) => [
    ['crytekPower', quick ? [1, 2] : [1, 2, 3]],
    ['crytekBias', quick ? [0.02] : [0.02, 0.05]],
    ['range', [0, 2]],
  ],
  studies: () => [
    { study: 'techniques', label: 'crytek', patch: { technique: 'crytek', samples: 16 } },
    // The thesis' units: the depth bias in scene units rather than relative to r.
    { study: 'techniques', label: 'crytek, absolute units', patch: { technique: 'crytek', samples: 16, relativeToRadius: false } },
  ],
};
