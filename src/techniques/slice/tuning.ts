/** What the study varies of the slice family as a whole (GTAO and the bitmask alike). */
import type { Params } from '../../params.js';
import { SLICE_SETTINGS } from './settings.js';

/** `values` with the shipped default among them, in order: a grid or sweep around the default that the settings own, not a copy of it. */
export const withDefault = (values: readonly number[], value: number): number[] => [...new Set([...values, value])].sort((a, b) => a - b);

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
  return withDefault(quick ? [1] : [1, 1.25, 1.5, 2], SLICE_SETTINGS.reach.value).map((reach) => ({
    study: 'march reach',
    label: `${technique}, reach ${reach} r`,
    patch: { technique, samples: 16, reach },
  }));
}
