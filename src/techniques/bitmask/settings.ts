import type { ParamSpec } from '../../params.js';

/** The visibility bitmask's own setting (Therrien et al. 2023): how thick each sample occludes. */
export const BITMASK_SETTINGS = {
  thickness: {
    kind: 'number',
    group: 'ao',
    techniques: ['bitmask'],
    value: 1,
    min: 0,
    minExclusive: true,
    max: 16,
    step: 0.05,
    symbol: 't',
    label: 'bitmask thickness t',
    // Relative to r, as the other lengths: one setting then fits a scene at any scale. The study
    // sweeps it (docs/study.md).
  },
} as const satisfies Record<string, ParamSpec>;
