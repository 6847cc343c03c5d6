/** One sentence for each of settings.ts' settings, as the panel, the README and docs/parameters.md show it (src/param-docs.ts gathers them). */
import type { CRYTEK_SETTINGS } from './settings.js';

export const CRYTEK_DOCS: { readonly [K in keyof typeof CRYTEK_SETTINGS]: string } = {
  crytekBias: 'Crytek only: a sample counts as occluded when the surface is this far in front of it (scene units, or a multiple of r with "relative to r").',
  crytekPower: 'Crytek only: exponent applied to the unoccluded fraction.',
};
