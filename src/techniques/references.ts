/** Every estimator's CPU reference, by technique: what the estimator test (harness/estimators.ts) evaluates. */
import { ALCHEMY_REFERENCE } from './alchemy/reference.js';
import { BITMASK_REFERENCE } from './bitmask/reference.js';
import { CRYTEK_REFERENCE } from './crytek/reference.js';
import { GTAO_REFERENCE } from './gtao/reference.js';
import type { Technique } from './names.js';
import type { TechniqueReference } from './reference.js';

export const TECHNIQUE_REFERENCES: { readonly [T in Technique]: TechniqueReference } = {
  alchemy: ALCHEMY_REFERENCE,
  crytek: CRYTEK_REFERENCE,
  gtao: GTAO_REFERENCE,
  bitmask: BITMASK_REFERENCE,
};
