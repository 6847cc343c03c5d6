/**
 * The shading pass's sRGB encoding (shaders/chunks/color.glsl) is a fit, not the exact curve:
 * its coefficients, read from the GLSL itself, must stay within 0.25 / 255 of IEC 61966-2-1.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { linearToSrgb } from '../../harness/metrics.js';

const source = readFileSync(new URL('../../shaders/chunks/color.glsl', import.meta.url), 'utf8');
const fit = /curve = ([\d.]+) \* s1 \+ ([\d.]+) \* s2 - ([\d.]+) \* s3 - ([\d.]+) \* c;/.exec(source);

const exact = linearToSrgb;

function encoded(c: number, [a, b, d, e]: number[]): number {
  if (c < 0.0031308) return c * 12.92;
  const s1 = Math.sqrt(c);
  const s2 = Math.sqrt(s1);
  const s3 = Math.sqrt(s2);
  return a! * s1 + b! * s2 - d! * s3 - e! * c;
}

function maxError(coefficients: number[]): number {
  let worst = 0;
  for (let i = 0; i <= 200_000; i++) worst = Math.max(worst, Math.abs(encoded(i / 200_000, coefficients) - exact(i / 200_000)));
  return worst;
}

describe('sRGB encoding', () => {
  it('stays within 0.25 / 255 of the exact transfer function', () => {
    expect(fit, 'the fit line in color.glsl').not.toBeNull();
    expect(maxError(fit!.slice(1).map(Number)) * 255).toBeLessThan(0.25);
  });

  it('would fail with a coefficient off by 1% (the test can fail)', () => {
    const coefficients = fit!.slice(1).map(Number);
    coefficients[0] = coefficients[0]! * 1.01;
    expect(maxError(coefficients) * 255).toBeGreaterThan(0.25);
  });
});
