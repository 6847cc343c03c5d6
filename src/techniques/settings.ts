/**
 * Every estimator's settings, from its folder: the families' shared ones, then each technique's
 * own, in one record the schema (src/params.ts) spreads after the settings every estimator reads.
 */
import type { ParamSpec } from '../params.js';
import { ALCHEMY_SETTINGS } from './alchemy/settings.js';
import { BITMASK_SETTINGS } from './bitmask/settings.js';
import { CRYTEK_SETTINGS } from './crytek/settings.js';
import { GTAO_SETTINGS } from './gtao/settings.js';
import { KERNEL_SETTINGS } from './kernel/settings.js';
import type { Technique, TECHNIQUE_INFO } from './names.js';
import { RAYTRACED_SETTINGS } from './raytraced/settings.js';
import { SLICE_SETTINGS } from './slice/settings.js';

type Family = (typeof TECHNIQUE_INFO)[Technique]['family'];
const FAMILY_SETTINGS = { kernel: KERNEL_SETTINGS, slice: SLICE_SETTINGS, ray: {} } as const satisfies Record<Family, Record<string, ParamSpec>>;
const TECHNIQUE_SETTINGS = {
  alchemy: ALCHEMY_SETTINGS,
  crytek: CRYTEK_SETTINGS,
  gtao: GTAO_SETTINGS,
  bitmask: BITMASK_SETTINGS,
  raytraced: RAYTRACED_SETTINGS,
} as const satisfies Record<Technique, Record<string, ParamSpec>>;

/** The union of records as one record with all their keys. */
type Merged<U> = (U extends unknown ? (record: U) => void : never) extends (record: infer I) => void ? I : never;

/** The families' settings and then each technique's, in one record (families first, techniques in TECHNIQUES' order). */
export const ESTIMATOR_SETTINGS = Object.assign({}, ...Object.values(FAMILY_SETTINGS), ...Object.values(TECHNIQUE_SETTINGS)) as Merged<
  (typeof FAMILY_SETTINGS)[Family] | (typeof TECHNIQUE_SETTINGS)[Technique]
>;
