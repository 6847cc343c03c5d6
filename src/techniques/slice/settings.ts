import type { ParamSpec } from '../../params.js';
import { SLICE_TECHNIQUES } from '../names.js';

/** The settings the slice estimators (GTAO, bitmask) share: how many slices they march, and whether far steps read the depth MIP chain. */
export const SLICE_SETTINGS = {
  slices: {
    kind: 'number',
    group: 'ao',
    techniques: SLICE_TECHNIQUES,
    value: 2,
    min: 1,
    max: 16,
    step: 1,
    integer: true,
    compileTime: true,
    label: 'slices',
    // Two slices of N / 4 steps each side: the per-pixel rotation and the 4 x 4 blur make them
    // eight directions per tile, and longer marches find the broad occluders of rooms.
  },
  depthMips: {
    kind: 'boolean',
    group: 'ao',
    techniques: SLICE_TECHNIQUES,
    value: false,
    compileTime: true,
    label: 'depth MIP chain',
    // Off until the study shows a frame no further from the truth with it: a far step then reads
    // one point of a 2^k block rather than the point it lands on.
  },
} as const satisfies Record<string, ParamSpec>;
