import type { ParamSpec } from '../../params.js';

/** GTAO's own settings (Jimenez et al. 2016): its thickness heuristic and the power of its visibility. */
export const GTAO_SETTINGS = {
  thinOccluder: {
    kind: 'number', group: 'ao', techniques: ['gtao'], value: 0, min: 0, max: 0.95, step: 0.05,
    label: 'GTAO thin occluders',
    // Off: depth buffers show only front faces, and most of what a room or a building holds is
    // thicker than its radius.
  },
  gtaoPower: {
    kind: 'number', group: 'ao', techniques: ['gtao'], value: 1, min: 0.5, max: 4, step: 0.05,
    label: 'GTAO power',
    // 1: the estimate as the paper integrates it. A horizon is the highest of a few samples, so
    // between steps it is missed and the estimate errs open in every scene class; XeGTAO raises
    // its result to a power for the same reason (its "final value power"), tuned against its
    // ray tracer. The study tunes this one against its own.
  },
} as const satisfies Record<string, ParamSpec>;
