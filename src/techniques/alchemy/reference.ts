/**
 * Alchemy AO's CPU reference (McGuire et al., HPG 2011; shaders/alchemy.frag.glsl):
 *
 *   A = max(0, 1 - (2 sigma / N) sum_i w_i g(|v_i|) max(0, v_i . n + z_P beta) / (v_i . v_i + eps))^k
 *
 * with v_i = Q_i - P and g the range weight; relative to r, sigma and epsilon are sigma r and epsilon r^2.
 */
import { viewPosition } from '../projection.js';
import { forEachKernelSample, unitOf } from '../kernel/reference.js';
import { dot, rangeWeight, sub, type PixelContext, type TechniqueReference } from '../reference.js';

function evaluate(pixel: PixelContext): number | 'ambiguous' {
  const { g, p, P, n, z } = pixel;
  const unit = unitOf(p);
  let sum = 0;
  const done = forEachKernelSample(pixel, p.sampleSpace === 'screen', ({ weight, qx, qy, zq }) => {
    const v = sub(viewPosition(g.projection, [(qx + 0.5) / g.width, (qy + 0.5) / g.height], zq), P);
    sum += (weight * rangeWeight(p, Math.hypot(...v)) * Math.max(0, dot(v, n) + z * p.bias)) / (dot(v, v) + Math.max(p.epsilon * unit * unit, 1e-12));
  });
  if (done === 'ambiguous') return done;
  return Math.max(0, 1 - ((2 * p.intensity * unit) / p.samples) * sum) ** p.contrast;
}

export const ALCHEMY_REFERENCE: TechniqueReference = {
  evaluate,
  mutations: (p) => [
    ['beta with its sign flipped', { bias: -p.bias }],
    ['sigma halved', { intensity: p.intensity / 2 }],
    ['k off by one', { contrast: p.contrast + 1 }],
    ...(p.range > 0 ? [['the range doubled', { range: p.range * 2 }] as [string, { range: number }]] : []),
  ],
};
