/**
 * Every screen-space estimator's CPU reference, by technique: what the estimator test
 * (harness/estimators.ts) evaluates per pixel from the G-buffer. The ray tracer's reads the BVH,
 * not a G-buffer neighbourhood, and is tested on its own (raytraced/reference.ts).
 */
import { ALCHEMY_REFERENCE } from './alchemy/reference.js';
import { BITMASK_REFERENCE } from './bitmask/reference.js';
import { CRYTEK_REFERENCE } from './crytek/reference.js';
import { GTAO_REFERENCE } from './gtao/reference.js';
import type { ScreenTechnique } from './names.js';
import type { TechniqueReference } from './reference.js';

export const TECHNIQUE_REFERENCES: { readonly [T in ScreenTechnique]: TechniqueReference } = {
  alchemy: ALCHEMY_REFERENCE,
  crytek: CRYTEK_REFERENCE,
  gtao: GTAO_REFERENCE,
  bitmask: BITMASK_REFERENCE,
};
