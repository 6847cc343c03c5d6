/** GTAO's auto-tune axes (R, slices, the march's reach, its thin-occluder fraction, thickness and power, the filter's normal weight), and its sweeps in the study. */
import { SLICE_SETTINGS } from '../slice/settings.js';
import { sliceLayoutStudies, sliceReachStudies, withDefault } from '../slice/tuning.js';
import { GTAO_SETTINGS } from './settings.js';
import type { TechniqueTuning } from '../tuning.js';

export const GTAO_TUNING: TechniqueTuning = {
  variants: [{ name: 'gtao', patch: { technique: 'gtao' } }],
  axes: (quick) => [
    ['range', quick ? [1, 2] : [1, 1.5, 2]],
    ['slices', quick ? [2] : [1, 2]],
    ['thinOccluder', [0]],
    // XeGTAO's thin occluder compensation is left to its sweep below: beside the slabs the
    // auto-tune never chose it, and the grid's size is the study's time.
    ['gtaoThinCompensation', [0]],
    ['gtaoThickness', withDefault(quick ? [0] : [0, 1], GTAO_SETTINGS.gtaoThickness.value)],
    ['reach', withDefault(quick ? [] : [1, 1.25], SLICE_SETTINGS.reach.value)],
    ['gtaoPower', quick ? [1, 1.1] : [1, 1.1, 1.25, 1.5]],
    ['blurNormalPower', quick ? [0] : [0, 8]],
  ],
  studies: (quick) => [
    { study: 'techniques', label: 'gtao', patch: { technique: 'gtao', samples: 16 } },
    // What more samples buy GTAO (its cost per sample differs from the kernel estimators').
    ...[8, 16, 32].map((samples) => ({ study: 'gtao samples', label: `gtao N=${samples}`, patch: { technique: 'gtao', samples } as const })),
    // Its power (XeGTAO's final value power) at the default range and the truth's own.
    ...(quick ? [2] : [1, 2]).flatMap((range) =>
      (quick ? [1, 2] : [1, 1.25, 1.5, 2]).map((gtaoPower) => ({
        study: 'gtao power',
        label: `gtao, R = ${range}, power ${gtaoPower}`,
        patch: { technique: 'gtao', samples: 16, range, gtaoPower } as const,
      })),
    ),
    // Its slabs' thickness, from thin to a height field (0).
    ...withDefault(quick ? [0] : [0, 0.5, 0.75, 1, 2], GTAO_SETTINGS.gtaoThickness.value).map((t) => ({
      study: 'gtao thickness',
      label: `gtao, thickness ${t}`,
      patch: { technique: 'gtao', samples: 16, gtaoThickness: t } as const,
    })),
    ...sliceReachStudies('gtao', quick),
    // XeGTAO's thin occluder compensation: how much sooner a sample far in depth fades.
    ...(quick ? [0, 1] : [0, 0.25, 0.5, 1, 2, 4]).map((c) => ({
      study: 'gtao thin compensation',
      label: `gtao, thin compensation ${c}`,
      patch: { technique: 'gtao', samples: 16, gtaoThinCompensation: c } as const,
    })),
    // The depth MIP chain for the far steps, at the default N and at twice it.
    ...[16, 32].map((samples) => ({
      study: 'depth MIP chain',
      label: `gtao N=${samples}, depth MIP chain`,
      patch: { technique: 'gtao', samples, depthMips: true } as const,
    })),
    // Its N reads as few long marches or many short ones.
    ...sliceLayoutStudies('gtao', quick),
  ],
};
