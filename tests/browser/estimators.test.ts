/**
 * The shaders against the formulas: the GPU's unfiltered obscurance at a few hundred pixels of
 * the room, beside the papers' Alchemy (both sample spaces), Crytek, GTAO and the visibility bitmask evaluated on the CPU in double
 * precision (harness/estimators.ts) from the same G-buffer, kernel and noise. They must agree to
 * 1/255; and a dropped factor, a flipped sign or an exponent off by one must not.
 */
import { describe, expect, it } from 'vitest';
import { evaluate, mutationsOf, type EstimatorSettings, type GBuffer } from '../../harness/estimators.js';
import { defaultParams, withParams, type Params } from '../../src/params.js';
import { createKernel } from '../../src/sampling/kernel.js';
import { createNoise, NOISE_SIZE } from '../../src/sampling/noise.js';
import { readGBuffer, useBrowser } from './demo.js';

const session = useBrowser();
/** Every 13th pixel of every 13th row: about 400 of the 256 x 256 frame. */
const STRIDE = 13;
const TOLERANCE = 1 / 255;

const CASES: [string, Partial<Params>][] = [
  // R = 0: the estimators as their papers wrote them.
  ['Alchemy, screen-space disk', { technique: 'alchemy', sampleSpace: 'screen', range: 0 }],
  ['Alchemy, hemisphere, cosine kernel (weighted terms)', { technique: 'alchemy', sampleSpace: 'hemisphere', sampler: 'cosine', range: 0 }],
  ['Alchemy, absolute units, r = 0.6', { technique: 'alchemy', relativeToRadius: false, radius: 0.6, intensity: 0.2, contrast: 3, range: 0 }],
  ['Crytek', { technique: 'crytek', sampler: 'stratified', range: 0 }],
  ['Alchemy, range R = 0.8 (halo suppression)', { technique: 'alchemy', range: 0.8 }],
  ['Crytek, range R = 1.5', { technique: 'crytek', range: 1.5 }],
  ['GTAO', { technique: 'gtao' }],
  ['GTAO, 3 slices, N = 24, thin occluders 0.5, no range limit', { technique: 'gtao', slices: 3, samples: 24, thinOccluder: 0.5, range: 0 }],
  ['GTAO, thin occluder compensation 1 on a height field (XeGTAO\'s thickness model)', { technique: 'gtao', gtaoThinCompensation: 1, gtaoThickness: 0 }],
  ['GTAO, the march reaching 1.5 r', { technique: 'gtao', reach: 1.5 }],
  ['visibility bitmask', { technique: 'bitmask' }],
  ['visibility bitmask, the march reaching 1.5 r', { technique: 'bitmask', reach: 1.5 }],
  ['visibility bitmask, 3 slices, N = 24, thickness 0.3 r, no range limit', { technique: 'bitmask', slices: 3, samples: 24, thickness: 0.3, range: 0 }],
  // Far steps from the depth MIP chain: r = 2 puts most of them past its first level's threshold.
  ['GTAO, depth MIP chain, r = 2', { technique: 'gtao', depthMips: true, radius: 2 }],
  ['visibility bitmask, depth MIP chain, r = 2', { technique: 'bitmask', depthMips: true, radius: 2 }],
];

/** Scores the GPU's raw obscurance against the evaluator with `settings` at the grid's pixels. */
function compare(g: GBuffer, gpu: Float32Array, params: Params, settings: EstimatorSettings) {
  const samples = { kernel: createKernel(params.sampler, params.samples, params.seed), noise: createNoise(params.seed), noiseSize: NOISE_SIZE };
  let scored = 0;
  let ambiguous = 0;
  let worst = 0;
  let outside = 0;
  for (let y = STRIDE >> 1; y < g.height; y += STRIDE) {
    for (let x = STRIDE >> 1; x < g.width; x += STRIDE) {
      const cpu = evaluate(g, samples, settings, x, y);
      if (cpu === 'background') continue;
      if (cpu === 'ambiguous') {
        ambiguous++;
        continue;
      }
      const d = Math.abs(cpu - gpu[(y * g.width + x) * 4]!);
      worst = Math.max(worst, d);
      if (d > TOLERANCE) outside++;
      scored++;
    }
  }
  return { scored, ambiguous, worst, outside };
}

describe("the AO shaders against the papers' estimators evaluated on the CPU", () => {
  for (const [label, patch] of CASES) {
    it(`${label}: agrees to 1/255, and the formula with a sign, a factor or an exponent wrong does not`, async () => {
      // No guard band: the CPU evaluates the estimator on the viewport's G-buffer, through the viewport's projection.
      const params = withParams(defaultParams(), { ...patch, filter: 'none', guardBand: 0 });
      const demo = await session.open({});
      await demo.call('setParams', params);
      const { g, raw } = await readGBuffer(demo);
      const settings = { ...params } as EstimatorSettings;
      const right = compare(g, raw.data, params, settings);
      expect(right.scored, JSON.stringify(right)).toBeGreaterThan(200);
      expect(right.ambiguous, JSON.stringify(right)).toBeLessThan(right.scored / 10);
      expect(right.outside, `${JSON.stringify(right)}: pixels off by more than 1/255`).toBe(0);
      // The same check with the formula changed must fail, or it would not catch a wrong shader.
      const mutations = mutationsOf(settings);
      for (const [what, change] of mutations) {
        const wrong = compare(g, raw.data, params, { ...settings, ...change });
        expect(wrong.outside, `${what}: ${JSON.stringify(wrong)}`).toBeGreaterThan(wrong.scored / 10);
      }
    });
  }
});
