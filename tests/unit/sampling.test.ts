import { describe, expect, it } from 'vitest';
import { createKernel, radialScale, RADIAL_MIN, uniformHemisphereDirection } from '../../src/sampling/kernel.js';
import { createNoise, NOISE_SIZE } from '../../src/sampling/noise.js';
import { createRandom } from '../../src/sampling/prng.js';
import { gaussianWeights } from '../../src/sampling/gaussian.js';

const points = (kernel: Float32Array) => Array.from({ length: kernel.length / 4 }, (_, i) => [kernel[i * 4]!, kernel[i * 4 + 1]!, kernel[i * 4 + 2]!, kernel[i * 4 + 3]!]);

describe('createRandom', () => {
  it('is fixed by its seed and uniform on [0, 1)', () => {
    const a = createRandom(7);
    const b = createRandom(7);
    const values = Array.from({ length: 20000 }, () => a());
    expect(values.slice(0, 5)).toEqual(Array.from({ length: 5 }, () => b()));
    expect(Math.min(...values)).toBeGreaterThanOrEqual(0);
    expect(Math.max(...values)).toBeLessThan(1);
    const mean = values.reduce((s, v) => s + v, 0) / values.length;
    // Standard error of the mean of U(0,1) is 1/sqrt(12 n) = 0.002; allow 4 of them.
    expect(Math.abs(mean - 0.5)).toBeLessThan(0.008);
    expect(createRandom(8)()).not.toBe(createRandom(7)());
  });
});

describe('random kernel (the original Alchemy sampler)', () => {
  for (const n of [4, 16, 64, 576]) {
    it(`has ${n} points inside the unit hemisphere, z >= 0, weight 1`, () => {
      const kernel = createKernel('random', n, 1);
      expect(kernel.length).toBe(n * 4);
      for (const [x, y, z, w] of points(kernel)) {
        expect(z).toBeGreaterThanOrEqual(0);
        const length = Math.hypot(x!, y!, z!);
        expect(length).toBeLessThanOrEqual(1 + 1e-6);
        expect(length).toBeGreaterThanOrEqual(RADIAL_MIN - 1e-6);
        expect(w).toBe(1);
      }
    });
  }

  it('is the same for the same seed and different for another', () => {
    expect(createKernel('random', 32, 5)).toEqual(createKernel('random', 32, 5));
    expect(createKernel('random', 32, 5)).not.toEqual(createKernel('random', 32, 6));
  });

  it('puts more points near the centre by the stated rule (median distance 0.325)', () => {
    expect(radialScale(0)).toBe(RADIAL_MIN);
    expect(radialScale(1)).toBeCloseTo(1, 12);
    expect(radialScale(0.5)).toBeCloseTo(RADIAL_MIN + (1 - RADIAL_MIN) / 4, 12);
    const n = 4096;
    const lengths = points(createKernel('random', n, 11)).map(([x, y, z]) => Math.hypot(x!, y!, z!)).sort((a, b) => a - b);
    const median = lengths[n / 2]!;
    // Points uniform in the ball's volume would have median 0.79; the rule gives 0.325.
    expect(Math.abs(median - 0.325)).toBeLessThan(0.03);
    const insideHalf = lengths.filter((l) => l < 0.5).length / n;
    // P(0.1 + 0.9 t^2 < 0.5) = sqrt(0.4 / 0.9) = 0.667
    expect(Math.abs(insideHalf - Math.sqrt(0.4 / 0.9))).toBeLessThan(0.03);
  });

  it('rejects a bad N and an unknown sampler', () => {
    expect(() => createKernel('random', 0, 1)).toThrow(RangeError);
    expect(() => createKernel('random', 2.5, 1)).toThrow(RangeError);
    expect(() => createKernel('nope' as 'random', 8, 1)).toThrow(/unknown sampler 'nope'/);
  });

  it('keeps the thesis box construction uniform by rejecting the corners', () => {
    const random = createRandom(2);
    for (let i = 0; i < 1000; i++) {
      const [x, y, z] = uniformHemisphereDirection(random);
      expect(Math.hypot(x, y, z)).toBeCloseTo(1, 6);
      expect(z).toBeGreaterThanOrEqual(0);
    }
  });
});

describe('rotation noise', () => {
  it('is a 4x4 tile of unit tangent-plane vectors, fixed by the seed', () => {
    const noise = createNoise(1);
    expect(noise.length).toBe(NOISE_SIZE * NOISE_SIZE * 2);
    for (let i = 0; i < NOISE_SIZE * NOISE_SIZE; i++) expect(Math.hypot(noise[i * 2]!, noise[i * 2 + 1]!)).toBeCloseTo(1, 6);
    expect(createNoise(1)).toEqual(noise);
    expect(createNoise(2)).not.toEqual(noise);
  });

  it('spreads its angles around the circle', () => {
    const noise = createNoise(1);
    const angles = Array.from({ length: 16 }, (_, i) => Math.atan2(noise[i * 2 + 1]!, noise[i * 2]!));
    // The resultant of 16 uniform angles is short; all-equal angles would give length 1.
    const rx = angles.reduce((s, a) => s + Math.cos(a), 0) / 16;
    const ry = angles.reduce((s, a) => s + Math.sin(a), 0) / 16;
    expect(Math.hypot(rx, ry)).toBeLessThan(0.6);
  });
});

describe('gaussianWeights', () => {
  for (const [radius, sigma] of [[1, 1], [4, 3], [8, 2], [8, 8]] as const) {
    it(`radius ${radius}, sigma ${sigma}: sums to 1 over both sides and falls off`, () => {
      const w = gaussianWeights(radius, sigma);
      expect(w.length).toBe(radius + 1);
      const total = w[0]! + 2 * Array.from(w.subarray(1)).reduce((s, v) => s + v, 0);
      expect(total).toBeCloseTo(1, 6);
      for (let i = 1; i <= radius; i++) expect(w[i]!).toBeLessThan(w[i - 1]!);
      expect(w[1]! / w[0]!).toBeCloseTo(Math.exp(-1 / (2 * sigma * sigma)), 5);
    });
  }
  it('rejects a negative radius and a zero sigma', () => {
    expect(() => gaussianWeights(-1, 1)).toThrow(RangeError);
    expect(() => gaussianWeights(2, 0)).toThrow(RangeError);
  });
});
