/** One sentence for each of settings.ts' settings, as the panel, the README and docs/parameters.md show it (src/param-docs.ts gathers them). */
import type { SLICE_SETTINGS } from './settings.js';

export const SLICE_DOCS: { readonly [K in keyof typeof SLICE_SETTINGS]: string } = {
  slices:
    'GTAO and bitmask: screen-space directions per pixel; each marches N / (2 slices) steps each way (at least 1, at most 16), so N stays the number of depth reads up to 32 per slice.',
  depthMips:
    "GTAO and bitmask: steps far from the pixel (past about 10 pixels) read a depth MIP chain, one G-buffer point per 2^k x 2^k block (the rotated grid of McGuire et al.'s Scalable Ambient Obscurance), so the far reads stay in the GPU's cache; each is still a real surface point at its own pixel (a #define).",
};
