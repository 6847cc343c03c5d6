/** One sentence for each of settings.ts' settings, as the panel, the README and docs/parameters.md show it (src/param-docs.ts gathers them). */
import type { BITMASK_SETTINGS } from './settings.js';

export const BITMASK_DOCS: { readonly [K in keyof typeof BITMASK_SETTINGS]: string } = {
  thickness:
    "Bitmask only: how far behind its visible face each sample occludes, in units of r; light passes behind anything thinner. Large values approach GTAO's solid height field.",
};
