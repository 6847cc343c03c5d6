/** One sentence for each of settings.ts' settings, as the panel, the README and docs/parameters.md show it (src/param-docs.ts gathers them). */
import type { ALCHEMY_SETTINGS } from './settings.js';

export const ALCHEMY_DOCS: { readonly [K in keyof typeof ALCHEMY_SETTINGS]: string } = {
  sampleSpace:
    "Alchemy only: where the kernel points lie. screen = a disk of radius r facing the camera, read at the points' projections (McGuire et al. 2011); hemisphere = the normal-oriented hemisphere of radius r, each point projected (the thesis).",
  bias: 'Depth bias; the estimator subtracts z_P * beta, so it grows with distance.',
  intensity: 'Intensity scale of the obscurance sum: a length (scene units), or a multiple of r with "relative to r".',
  contrast: 'Exponent applied to the obscurance.',
  epsilon: 'Guards the division by v.v against zero (squared scene units, or a multiple of r^2 with "relative to r").',
};
