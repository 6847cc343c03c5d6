/** Alchemy's auto-tune axes (sigma, k, beta, R; relative to r) in both sample spaces, and its rows in the study. */
import type { TechniqueTuning } from '../tuning.js';

export const ALCHEMY_TUNING: TechniqueTuning = {
  variants: [
    { name: 'alchemy', patch: { technique: 'alchemy', sampleSpace: 'screen' } },
    { name: 'alchemy, hemisphere', patch: { technique: 'alchemy', sampleSpace: 'hemisphere' } },
  ],
  axes: (quick) => [
    ['intensity', quick ? [0.125, 0.5] : [0.125, 0.25, 0.5]],
    ['contrast', quick ? [2, 4] : [2, 4, 6]],
    ['bias', [0.002]],
    ['range', [0, 2]],
  ],
  studies: () => [
    { study: 'techniques', label: 'alchemy', patch: { technique: 'alchemy', samples: 16 } },
    // The thesis' sampling (a normal-oriented hemisphere) against the paper's (a disk facing the camera, the default).
    { study: 'techniques', label: 'alchemy, hemisphere samples', patch: { technique: 'alchemy', sampleSpace: 'hemisphere', samples: 16 } },
    // The thesis' units: sigma and epsilon in scene units rather than relative to r.
    { study: 'techniques', label: 'alchemy, absolute units', patch: { technique: 'alchemy', samples: 16, relativeToRadius: false } },
  ],
};
