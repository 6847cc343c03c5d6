/**
 * The AO estimators evaluated on the CPU in double precision (McGuire et al., HPG 2011; Mittring
 * 2007; Jimenez et al. 2016; Therrien et al. 2023): each technique's reference is in its folder
 * (src/techniques/<name>/reference.ts, with the formula it reads), and this is the pixel loop's
 * entry, the same for all of them. With `relativeToRadius`, sigma, epsilon and the Crytek bias are
 * multiples of r, r^2 and r.
 */
import { viewPosition, type Vec3 } from '../src/techniques/projection.js';
import { TECHNIQUE_REFERENCES } from '../src/techniques/references.js';
import type { EstimatorSettings, GBuffer, Samples } from '../src/techniques/reference.js';

export type { EstimatorSettings, GBuffer, Samples } from '../src/techniques/reference.js';

/** Obscurance at pixel (x, y), or 'ambiguous' when a sample's texel or test rests on rounding, or 'background'. */
export function evaluate(g: GBuffer, s: Samples, p: EstimatorSettings, x: number, y: number): number | 'ambiguous' | 'background' {
  const at = y * g.width + x;
  const z = g.depth[at]!;
  if (z >= 0) return 'background';
  const P = viewPosition(g.projection, [(x + 0.5) / g.width, (y + 0.5) / g.height], z);
  const n: Vec3 = [g.normal[at * 3]!, g.normal[at * 3 + 1]!, g.normal[at * 3 + 2]!];
  return TECHNIQUE_REFERENCES[p.technique].evaluate({ g, s, p, x, y, z, P, n });
}

/** The changes to `p`'s formula the estimator test must see fail. */
export const mutationsOf = (p: EstimatorSettings) => TECHNIQUE_REFERENCES[p.technique].mutations(p);
