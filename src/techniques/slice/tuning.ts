/** What the study varies of the slice family as a whole (GTAO and the bitmask alike). */
import type { Params } from '../../params.js';

/**
 * The slice estimators' layout sweep: the same technique with its N reads spent on few slices of
 * long marches or many of short ones (slices x steps a side x 2 = N), at N = 16 and 64: which of
 * the two more reads buy, and whether a frame's short march leaves a bias no number of slices
 * (and so no accumulation of turned slices) removes.
 */
export function sliceLayoutStudies(technique: 'gtao' | 'bitmask', quick: boolean): { study: string; label: string; patch: Partial<Params> }[] {
  const layouts: readonly [number, number][] = quick
    ? [
        [16, 1],
        [16, 2],
      ]
    : [
        [16, 1],
        [16, 2],
        [16, 4],
        [32, 2],
        [64, 2],
        [64, 8],
      ];
  return layouts.map(([samples, slices]) => ({
    study: 'slice layout',
    label: `${technique}, ${slices} x ${samples / (2 * slices)} steps`,
    patch: { technique, samples, slices },
  }));
}

/** How far the march reaches past r (schema.reach), at N = 16: what it buys against the few steps' lighter horizons, and what it costs where occluders lie beyond r. */
export function sliceReachStudies(technique: 'gtao' | 'bitmask', quick: boolean): { study: string; label: string; patch: Partial<Params> }[] {
  return (quick ? [1, 1.5] : [1, 1.1, 1.25, 1.5, 2]).map((reach) => ({
    study: 'march reach',
    label: `${technique}, reach ${reach} r`,
    patch: { technique, samples: 16, reach },
  }));
}
