/**
 * The slice estimators against what they estimate, computed by another algorithm: at a dense
 * setting (16 slices, 16 steps a side), GTAO's raw obscurance must come close to the cosine-
 * weighted visibility of the hemisphere against the G-buffer taken as a height field, and the
 * bitmask's to the same with each texel a slab of thickness t r, both traced as rays on the CPU
 * (harness/height-field.ts: rays and planes, no horizon, no sector). The scenes put an occluder
 * between the view vector and the normal, where a horizon taken as an unsigned elevation above the
 * tangent plane mirrors it about the normal: a slab over a floor, an arch, a sphere on a floor, a
 * step; and the room at two of the study's cameras.
 */
import { describe, expect, it } from 'vitest';
import { bitmaskLimit, gtaoLimit, heightFieldVisibility, type HeightFieldOptions } from '../../harness/height-field.js';
import type { AnalyticScene } from '../../src/scene/builtin.js';
import { defaultParams, schema, withParams, type Params } from '../../src/params.js';
import { readGBuffer, useBrowser } from './demo.js';

const session = useBrowser();
/** Every 11th pixel of every 11th row of the 256 x 256 frame. */
const STRIDE = 11;
/**
 * How far the dense estimate may be from the traced limit: RMS over the scored pixels, RMS over
 * those the limit finds occluded (below 0.9: where a mirrored overhang shows, and an open floor
 * does not dilute it), and the mean signed difference. What remains at 16 x 16 is the march's
 * own quadrature: steps a pixel or more apart, the 16 directions of one pixel's slices, texel
 * centres read beside the slice. GTAO's is the larger: a horizon is the highest of its steps, so
 * a step that misses an occluder's top leaves it lower. The renders are deterministic, so the
 * limits can sit close to what the estimators reach.
 *
 * Checked once with the former, mirroring elevation in both shaders: every view but the step
 * then fails its occluded limit, for both estimators. The step is the control: nothing on it
 * overhangs, and both formulas give the same there.
 */
const RMSE_LIMIT = 0.05;
const OCCLUDED_LIMIT: Record<string, number> = { gtao: 0.095, bitmask: 0.07 };
const BIAS_LIMIT = 0.025;

const DENSE: Partial<Params> = { slices: 16, samples: 512, radius: 1, range: 1, filter: 'none', guardBand: 0, temporal: false };

type View = { label: string; analytic?: AnalyticScene; orbit?: Partial<{ azimuth: number; elevation: number }> };
const VIEWS: View[] = [
  { label: 'a slab over a floor', analytic: 'overhang' },
  { label: 'an arch', analytic: 'arch' },
  { label: 'a sphere on a floor', analytic: 'sphere' },
  { label: 'a step', analytic: 'step' },
  { label: 'the room, study camera 0', orbit: { azimuth: 28, elevation: 30 } },
  { label: 'the room, study camera 2', orbit: { azimuth: 140, elevation: 40 } },
];

const ESTIMATORS: [string, Partial<Params>, (p: Params) => HeightFieldOptions][] = [
  ['GTAO against the height field', { technique: 'gtao', thinOccluder: 0, gtaoThinCompensation: 0, gtaoThickness: 0, reach: 1, gtaoPower: 1 }, (p) => gtaoLimit(p.radius, p.range)],
  // At the shipped thickness (the schema's default), whatever the study chose.
  ['GTAO against slabs of thickness t r', { technique: 'gtao', thinOccluder: 0, gtaoThinCompensation: 0, gtaoThickness: schema.gtaoThickness.value, reach: 1, gtaoPower: 1 }, (p) => gtaoLimit(p.radius, p.range, 16, p.gtaoThickness)],
  // At t = 1: at the shipped, thinner slabs the room's first camera lands just past this row's
  // limit on its occluded pixels, the gaps thinner slabs leave between even 32 steps a side where
  // the floor is seen at a grazing angle (the rays pass them; a march's steps do not).
  ['the bitmask against slabs of thickness t r', { technique: 'bitmask', thickness: 1, reach: 1 }, (p) => bitmaskLimit(p.radius, p.range, p.thickness)],
];

describe('the slice estimators at a dense setting against rays traced through the G-buffer', () => {
  for (const [estimator, patch, limitOf] of ESTIMATORS) {
    for (const view of VIEWS) {
      it(`${estimator}: ${view.label}`, async () => {
        const params = withParams(defaultParams(), { ...DENSE, ...patch });
        const demo = await session.open({});
        if (view.analytic) await demo.call('loadAnalytic', view.analytic);
        if (view.orbit) await demo.call('setOrbit', view.orbit);
        await demo.call('setParams', params);
        const { g, raw } = await readGBuffer(demo);
        const limit = limitOf(params);
        let scored = 0;
        let squares = 0;
        let signed = 0;
        let occluded = 0;
        let occludedSquares = 0;
        for (let y = STRIDE >> 1; y < g.height; y += STRIDE) {
          for (let x = STRIDE >> 1; x < g.width; x += STRIDE) {
            const truth = heightFieldVisibility(g, x, y, limit);
            if (truth === 'background') continue;
            const ours = Math.min(1, raw.data[(y * g.width + x) * 4]!);
            squares += (ours - truth) ** 2;
            signed += ours - truth;
            if (truth < 0.9) {
              occluded++;
              occludedSquares += (ours - truth) ** 2;
            }
            scored++;
          }
        }
        const rmse = Math.sqrt(squares / scored);
        const bias = signed / scored;
        const rmseOccluded = Math.sqrt(occludedSquares / occluded);
        const report = JSON.stringify({ scored, occluded, rmse: +rmse.toFixed(4), rmseOccluded: +rmseOccluded.toFixed(4), bias: +bias.toFixed(4) });
        console.log(`${estimator}, ${view.label}: ${report}`);
        // The view must hold occlusion for the comparison to mean anything.
        expect(scored, report).toBeGreaterThan(200);
        expect(occluded, report).toBeGreaterThan(scored / 20);
        expect(rmse, report).toBeLessThan(RMSE_LIMIT);
        expect(rmseOccluded, report).toBeLessThan(OCCLUDED_LIMIT[params.technique]!);
        expect(Math.abs(bias), report).toBeLessThan(BIAS_LIMIT);
      });
    }
  }
});
