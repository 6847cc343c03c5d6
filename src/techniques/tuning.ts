/**
 * What the study varies of each estimator (its folder's tuning.ts): the auto-tune's variants and
 * axes (harness/tuning.ts builds the candidates), and the study's sweeps of its own settings
 * (study/configurations.ts adds them). A record over Technique: a new technique does not compile
 * without its tuning.
 */
import type { Params } from '../params.js';
import { ALCHEMY_TUNING } from './alchemy/tuning.js';
import { BITMASK_TUNING } from './bitmask/tuning.js';
import { CRYTEK_TUNING } from './crytek/tuning.js';
import { GTAO_TUNING } from './gtao/tuning.js';
import { RAYTRACED_TUNING } from './raytraced/tuning.js';
import type { Technique } from './names.js';

/** One setting the auto-tune varies and the values it tries, outermost first. */
export type TuneAxis = [keyof Params, readonly number[]];

export interface TechniqueTuning {
  /** What the auto-tune tunes separately (a technique, or one of its modes, such as Alchemy's sample spaces). */
  variants: readonly { name: string; patch: Partial<Params> }[];
  /** The grid's axes for its candidates (`quick`: the test's smaller grid), relative to r where a length. */
  axes(quick: boolean): readonly TuneAxis[];
  /** The study's configurations of this technique: its row in 'techniques' and the sweeps of its own settings. */
  studies(quick: boolean): readonly { study: string; label: string; patch: Partial<Params> }[];
}

export const TECHNIQUE_TUNING: { readonly [T in Technique]: TechniqueTuning } = {
  alchemy: ALCHEMY_TUNING,
  crytek: CRYTEK_TUNING,
  gtao: GTAO_TUNING,
  bitmask: BITMASK_TUNING,
  raytraced: RAYTRACED_TUNING,
};
