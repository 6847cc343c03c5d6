/** One sentence for each of settings.ts' settings, as the panel, the README and docs/parameters.md show it (src/param-docs.ts gathers them). */
import type { SLICE_SETTINGS } from './settings.js';

export const SLICE_DOCS: { readonly [K in keyof typeof SLICE_SETTINGS]: string } = {
  slices:
    'GTAO and bitmask: screen-space directions per pixel; each marches N / (2 slices) steps each way (at least 1, at most 16), so N stays the number of depth reads up to 32 per slice.',
  reach:
    "GTAO and bitmask: how far the march reaches on screen, as a multiple m of r projected at the shaded point; r, the range and the slabs stay as they are. Above 1 the last of the few steps land near r, where the truth's rays end, instead of well inside it; 1 = the papers' march.",
  depthMips:
    "GTAO and bitmask: steps far from the pixel (past about 10 pixels) read a depth MIP chain, one G-buffer point per 2^k x 2^k block (the rotated grid of McGuire et al.'s Scalable Ambient Obscurance), so the far reads stay in the GPU's cache; each is still a real surface point at its own pixel (a #define).",
};
