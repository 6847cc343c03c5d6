/**
 * Each sampling pattern's defining property (Rouabeh 2018, §4.3.3, §4.4.2.2): the lattice and stratified kernels
 * put exactly one point in each of N equal-measure strata, the cosine kernel has mean cos(theta)
 * 2/3 and weights whose mean is 1, uniform-direction kernels have mean cos(theta) 1/2, and every
 * pattern is stable for a seed. Tolerances are fitted to N: 4 standard errors.
 */
import { describe, expect, it } from 'vitest';
import { COSINE_MIN, createKernel, radialScale, radicalInverse, RADIAL_MIN, SAMPLER_NAMES, samplerIsRandom, strataGrid, stratumOf } from '../../src/sampling/kernel.js';

const points = (kernel: Float32Array) => Array.from({ length: kernel.length / 4 }, (_, i) => Array.from(kernel.subarray(i * 4, i * 4 + 4)));
const cosTheta = (p: number[]) => p[2]! / Math.hypot(p[0]!, p[1]!, p[2]!);
const meanOf = (values: number[]) => values.reduce((a, b) => a + b, 0) / values.length;

describe('every sampler', () => {
  for (const sampler of SAMPLER_NAMES) {
    it(`${sampler}: N points in the unit hemisphere at the stated radii, stable for a seed`, () => {
      for (const n of [8, 17, 64]) {
        const kernel = createKernel(sampler, n, 9);
        expect(kernel.length).toBe(n * 4);
        for (const p of points(kernel)) {
          expect(p[2]).toBeGreaterThanOrEqual(0);
          const length = Math.hypot(p[0]!, p[1]!, p[2]!);
          expect(length).toBeGreaterThanOrEqual(RADIAL_MIN - 1e-6);
          expect(length).toBeLessThanOrEqual(1 + 1e-6);
          expect(p[3]).toBeGreaterThan(0);
        }
        expect(createKernel(sampler, n, 9)).toEqual(kernel);
        if (samplerIsRandom(sampler)) expect(createKernel(sampler, n, 10)).not.toEqual(kernel);
        else expect(createKernel(sampler, n, 10)).toEqual(kernel);
      }
    });
  }
});

describe('strata', () => {
  it('cut the hemisphere into exactly N cells for any N', () => {
    for (const n of [1, 2, 7, 8, 12, 16, 17, 64, 576]) {
      const { rows, cols } = strataGrid(n);
      expect(rows * cols).toBe(n);
      expect(rows).toBeLessThanOrEqual(Math.sqrt(n));
    }
    expect(strataGrid(576)).toEqual({ rows: 24, cols: 24 });
  });

  for (const sampler of ['uniform', 'stratified'] as const) {
    it(`${sampler} puts exactly one point in each stratum`, () => {
      for (const n of [8, 16, 17, 32, 64, 576]) {
        const grid = strataGrid(n);
        const hits = new Uint32Array(n);
        for (const p of points(createKernel(sampler, n, 3))) hits[stratumOf(p, grid)]!++;
        expect(Array.from(hits).every((h) => h === 1), `${sampler} N=${n}`).toBe(true);
      }
    });
  }

  it('random does not (it is the control: some strata get two points, some none)', () => {
    const n = 64;
    const grid = strataGrid(n);
    const hits = new Uint32Array(n);
    for (const p of points(createKernel('random', n, 3))) hits[stratumOf(p, grid)]!++;
    expect(Array.from(hits).some((h) => h !== 1)).toBe(true);
  });

  it('stratified and uniform spread radii over N equal radial strata too', () => {
    for (const sampler of ['uniform', 'stratified'] as const) {
      const n = 32;
      const ts = points(createKernel(sampler, n, 4)).map((p) => {
        const length = Math.hypot(p[0]!, p[1]!, p[2]!);
        return Math.sqrt((length - RADIAL_MIN) / (1 - RADIAL_MIN));
      });
      const bins = new Set(ts.map((t) => Math.min(n - 1, Math.floor(t * n + 1e-9))));
      expect(bins.size, sampler).toBe(n);
    }
  });
});

describe('direction distributions', () => {
  const n = 4096;
  it('uniform-direction samplers have mean cos(theta) 1/2', () => {
    // cos(theta) is U(0, 1) for uniform directions: sd 1/sqrt(12).
    const tolerance = 4 / Math.sqrt(12 * n);
    for (const sampler of ['random', 'stratified', 'uniform', 'hammersley'] as const) {
      expect(Math.abs(meanOf(points(createKernel(sampler, n, 5)).map(cosTheta)) - 0.5), sampler).toBeLessThan(tolerance);
    }
  });

  it('cosine has mean cos(theta) 2/3, and weights 1 / (2 cos theta) with mean 1', () => {
    const kernel = points(createKernel('cosine', n, 5));
    // For pdf cos/pi, cos(theta) has density 2c on [0, 1]: mean 2/3, variance 1/18.
    expect(Math.abs(meanOf(kernel.map(cosTheta)) - 2 / 3)).toBeLessThan(4 * Math.sqrt(1 / 18 / n));
    for (const p of kernel) {
      expect(p[3]).toBeCloseTo(1 / (2 * cosTheta(p)), 4);
      expect(cosTheta(p)).toBeGreaterThanOrEqual(COSINE_MIN);
    }
    // E[w] = 1 keeps the estimator's expectation that of the uniform one. w has a heavy tail
    // (its variance grows like log(1/COSINE_MIN)), so the check is on the median of 16 means.
    const means = Array.from({ length: 16 }, (_, seed) => meanOf(points(createKernel('cosine', n, seed + 100)).map((p) => p[3]!))).sort((a, b) => a - b);
    expect(Math.abs((means[7]! + means[8]!) / 2 - 1)).toBeLessThan(0.05);
  });

  it('the weighted cosine estimate of a test integrand matches the uniform one', () => {
    // f = cos(theta)^2 over the hemisphere, averaged under the uniform measure: E[c^2] = 1/3.
    const f = (p: number[]) => cosTheta(p) ** 2;
    const cosine = points(createKernel('cosine', n, 7));
    expect(Math.abs(meanOf(cosine.map((p) => p[3]! * f(p))) - 1 / 3)).toBeLessThan(0.02);
  });

  it('Hammersley has lower discrepancy than random: its strata counts stay closer to even', () => {
    const m = 256;
    const grid = strataGrid(16);
    const spread = (sampler: 'random' | 'hammersley') => {
      const hits = new Array(16).fill(0) as number[];
      for (const p of points(createKernel(sampler, m, 1))) hits[stratumOf(p, grid)]!++;
      return Math.max(...hits.map((h) => Math.abs(h - m / 16)));
    };
    expect(spread('hammersley')).toBeLessThan(spread('random'));
    expect(spread('hammersley')).toBeLessThanOrEqual(2);
  });

  it('radicalInverse is the van der Corput sequence', () => {
    expect([1, 2, 3, 4].map((i) => radicalInverse(i, 2))).toEqual([0.5, 0.25, 0.75, 0.125]);
    expect(radicalInverse(1, 3)).toBeCloseTo(1 / 3, 12);
    expect(radialScale(1)).toBeCloseTo(1, 12);
  });
});
