import type { ParamSpec } from '../../params.js';
import { SLICE_TECHNIQUES } from '../names.js';

/** The settings the slice estimators (GTAO, bitmask) share: how many slices they march, how far, and whether far steps read the depth MIP chain. */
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
  reach: {
    kind: 'number',
    group: 'ao',
    techniques: SLICE_TECHNIQUES,
    value: 1.1,
    min: 0.25,
    max: 4,
    step: 0.05,
    symbol: 'm',
    label: 'march reach m',
    // How far the march reaches on screen, as a multiple of r projected at P; r itself, the range
    // and the slabs stay as they are. A horizon (or a sector) is found from a few steps at squared
    // distances, the farthest on average well inside r, where the truth's rays reach r: creases
    // and the floor around objects come out lighter than the truth. m > 1 moves the last steps
    // out towards r (XeGTAO's radius multiplier serves the same bias, but scales its falloff
    // with it). Chosen for both estimators on the study's training views: a little past r is
    // closer to the truth in every class; farther, occluders beyond r darken interiors.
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
