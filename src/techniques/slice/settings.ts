import type { ParamSpec } from '../../params.js';
import { SLICE_TECHNIQUES } from '../names.js';

/** The setting the slice estimators (GTAO, bitmask) share: how many slices they march. */
export const SLICE_SETTINGS = {
  slices: {
    kind: 'number', group: 'ao', techniques: SLICE_TECHNIQUES, value: 2, min: 1, max: 16, step: 1, integer: true, compileTime: true,
    label: 'slices',
    // Two slices of N / 4 steps each side: the per-pixel rotation and the 4 x 4 blur make them
    // eight directions per tile, and longer marches find the broad occluders of rooms.
  },
} as const satisfies Record<string, ParamSpec>;
