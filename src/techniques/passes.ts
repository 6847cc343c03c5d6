/** Every estimator's pass, by technique: what the obscurance stage (src/obscurance.ts) creates and runs. */
import type { FullscreenTriangle } from '../gl/fullscreen.js';
import type { AOPassInputs, Pass } from '../passes/types.js';
import { createAlchemyPass } from './alchemy/pass.js';
import { createBitmaskPass } from './bitmask/pass.js';
import { createCrytekPass } from './crytek/pass.js';
import { createGtaoPass } from './gtao/pass.js';
import type { Technique } from './names.js';

export const TECHNIQUE_PASSES: { readonly [T in Technique]: (gl: WebGL2RenderingContext, triangle: FullscreenTriangle) => Pass<AOPassInputs> } = {
  alchemy: createAlchemyPass,
  crytek: createCrytekPass,
  gtao: createGtaoPass,
  bitmask: createBitmaskPass,
};
