/**
 * Crytek SSAO's CPU reference (Mittring 2007; shaders/crytek.frag.glsl):
 *
 *   A = clamp(1 - (1 / N) sum_i w_i [z(Q_i) >= z(S_i) + bias] smoothstep(0, 1, r / dz_i) g(dz_i), 0, 1)^p,  dz_i = |z_P - z(Q_i)|
 *
 * with the bias a multiple of r relative to r. A sample within a hair of the depth test's
 * threshold is ambiguous.
 */
import { forEachKernelSample, unitOf } from '../kernel/reference.js';
import { rangeWeight, type PixelContext, type TechniqueReference } from '../reference.js';

function evaluate(pixel: PixelContext): number | 'ambiguous' {
  const { p, z } = pixel;
  const unit = unitOf(p);
  let sum = 0;
  const done = forEachKernelSample(pixel, false, ({ S, weight, zq }) => {
    const threshold = S[2] + p.crytekBias * unit;
    if (Math.abs(zq - threshold) < 1e-4 * Math.abs(z)) return 'ambiguous';
    const r = Math.min(1, Math.max(0, p.radius / Math.max(Math.abs(z - zq), 1e-6)));
    sum += zq >= threshold ? weight * r * r * (3 - 2 * r) * rangeWeight(p, Math.abs(z - zq)) : 0;
  });
  if (done === 'ambiguous') return done;
  return Math.min(1, Math.max(0, 1 - sum / p.samples)) ** p.crytekPower;
}

export const CRYTEK_REFERENCE: TechniqueReference = {
  evaluate,
  mutations: (p) => [
    p.range > 0 ? ['the range halved', { range: p.range / 2 }] : ['the depth bias with its sign flipped', { crytekBias: -p.crytekBias }],
    ['the count halved', { samples: p.samples / 2 }],
    ['p off by one', { crytekPower: p.crytekPower + 1 }],
    ...(p.range > 0 ? [['the range doubled', { range: p.range * 2 }] as [string, { range: number }]] : []),
  ],
};
