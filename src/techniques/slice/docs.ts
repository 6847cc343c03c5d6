/** One sentence for each of settings.ts' settings, as the panel, the README and docs/parameters.md show it (src/param-docs.ts gathers them). */
import type { SLICE_SETTINGS } from './settings.js';

export const SLICE_DOCS: { readonly [K in keyof typeof SLICE_SETTINGS]: string } = {
  slices: 'GTAO and bitmask: screen-space directions per pixel; each marches N / (2 slices) steps each way (at least 1, at most 16), so N stays the number of depth reads up to 32 per slice.',
};
