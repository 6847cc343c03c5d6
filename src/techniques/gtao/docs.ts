/** One sentence for each of settings.ts' settings, as the panel, the README and docs/parameters.md show it (src/param-docs.ts gathers them). */
import type { GTAO_SETTINGS } from './settings.js';

export const GTAO_DOCS: { readonly [K in keyof typeof GTAO_SETTINGS]: string } = {
  thinOccluder:
    "GTAO only: Jimenez et al.'s thickness heuristic (a horizon decay, not XeGTAO's thin occluder compensation), how far a horizon falls back towards a lower sample behind it; 0 treats every occluder as solid, higher values let light pass behind thin ones.",
  gtaoThinCompensation:
    "GTAO only: XeGTAO's thin occluder compensation c, a sample's view-z offset from the shaded point stretched by 1 + c before the range weight, so an occluder far in front of or behind it in depth counts less; 0 = the plain range weight.",
  gtaoThickness:
    "GTAO only: how far behind its front face each sample occludes, along its view ray, in units of r (the bitmask's slab): a column hides only the arc it covers, not everything under it; 0 = a height field, infinitely thick behind every visible surface (the paper's horizon).",
  gtaoPower:
    "GTAO only: the visibility raised to this power (XeGTAO's final value power); above 1 darkens what the horizon march, finding each horizon from a few steps, leaves too open. 1 = the paper's estimate.",
};
