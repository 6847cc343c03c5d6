import type { ParamSpec } from '../../params.js';

/** The visibility bitmask's own setting (Therrien et al. 2023): how thick each sample occludes. */
export const BITMASK_SETTINGS = {
  thickness: {
    kind: 'number',
    group: 'ao',
    techniques: ['bitmask'],
    value: 0.75,
    min: 0,
    minExclusive: true,
    max: 16,
    step: 0.05,
    symbol: 't',
    label: 'bitmask thickness t',
    // Relative to r, as the other lengths: one setting then fits a scene at any scale. Chosen with
    // the march's reach on the study's training views (docs/study.md sweeps both): with the steps
    // reaching past r, thinner slabs than before let light behind columns without leaving rooms'
    // walls full of gaps.
  },
} as const satisfies Record<string, ParamSpec>;
