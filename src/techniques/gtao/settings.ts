import type { ParamSpec } from '../../params.js';

/** GTAO's own settings (Jimenez et al. 2016; XeGTAO): its thickness models and the power of its visibility. */
export const GTAO_SETTINGS = {
  thinOccluder: {
    kind: 'number',
    group: 'ao',
    techniques: ['gtao'],
    value: 0,
    min: 0,
    max: 0.95,
    step: 0.05,
    label: 'GTAO horizon decay',
    // Jimenez et al.'s thickness heuristic: a sample below the horizon pulls it back by this
    // fraction. Not XeGTAO's "thin occluder compensation", which is gtaoThinCompensation below.
  },
  gtaoThinCompensation: {
    kind: 'number',
    group: 'ao',
    techniques: ['gtao'],
    value: 0,
    min: 0,
    max: 4,
    step: 0.05,
    label: 'GTAO thin occluder compensation',
    // XeGTAO's ThinOccluderCompensation: a sample's view-z offset from P is stretched by (1 + c)
    // before the range weight, so what stands far in front of or behind P in depth (a column
    // before an aisle) fades sooner than what lies beside it. Off by default: the slabs of
    // gtaoThickness answer the same problem from the geometry, and with them the study's
    // training views are closer to the truth without it (docs/study.md).
  },
  gtaoThickness: {
    kind: 'number',
    group: 'ao',
    techniques: ['gtao'],
    value: 0.65,
    min: 0,
    max: 16,
    step: 0.05,
    symbol: 't',
    label: 'GTAO thickness t',
    // Relative to r, as the bitmask's. A height field (0) turns every column before an aisle into
    // a wall and every thin shell over P into a roof; slabs of t r hide only what lies behind them.
    // Chosen with the march's reach on the study's training views: thinner slabs leave gaps
    // between the few steps of a march (rooms lighten), thicker ones fall back towards the height
    // field (interiors darken).
  },
  gtaoPower: {
    kind: 'number',
    group: 'ao',
    techniques: ['gtao'],
    value: 1.1,
    min: 0.5,
    max: 4,
    step: 0.05,
    label: 'GTAO power',
    // Slightly above the paper's 1: a horizon is the highest of a few samples, so between steps
    // it is missed and the estimate errs open; XeGTAO raises its result to a power for the same
    // reason (its "final value power"), tuned against its ray tracer. Chosen with the
    // compensation above on the study's training views.
  },
} as const satisfies Record<string, ParamSpec>;
