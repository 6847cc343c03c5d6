/**
 * GTAO's CPU reference (Jimenez et al. 2016; shaders/gtao.frag.glsl):
 *
 *   A = (1 / S) sum_slices |n_p| (a(h0) + a(h1)),  a(h) = (cos gamma + 2 h sin gamma - cos(2 h - gamma)) / 4,
 *   h1 = gamma + pi/2 - E1, h0 = gamma - pi/2 + E0, sin E = max over the march of g(|v|) (v . n) / (|v| |n_p|)
 *
 * each sample's elevation above P's tangent plane scaled by the range weight g, a lower sample
 * pulling the horizon back by the thin-occluder fraction.
 */
import { dot, rangeWeight, sub, type PixelContext, type TechniqueReference } from '../reference.js';
import { arc, slicesOf, withoutChain } from '../slice/reference.js';

/** GTAO at pixel (x, y) of a perspective or orthographic view. */
function evaluate(pixel: PixelContext): number | 'ambiguous' {
  const { p, P, n } = pixel;
  const { slice, sample, distances } = slicesOf(pixel);
  let visibility = 0;
  for (let i = 0; i < p.slices; i++) {
    const s = slice(i);
    const horizon = [0, 0]; // the highest sin E (times |n_p|) on the -d and the +d side
    for (const pixels of distances) {
      for (const side of [0, 1]) {
        const Q = sample(s, pixels, side === 0 ? -1 : 1);
        if (Q === 'ambiguous') return 'ambiguous';
        if (!Q) continue;
        const v = sub(Q, P);
        const dist = Math.hypot(...v);
        const e = (rangeWeight(p, dist) * Math.max(0, dot(v, n))) / Math.max(dist, 1e-12);
        horizon[side] = e > horizon[side]! ? e : horizon[side]! + (e - horizon[side]!) * p.thinOccluder;
      }
    }
    const h1 = s.gamma + Math.PI / 2 - Math.asin(Math.min(horizon[1]! / s.npLength, 1));
    const h0 = s.gamma - Math.PI / 2 + Math.asin(Math.min(horizon[0]! / s.npLength, 1));
    visibility += s.npLength * (arc(h0, s) + arc(h1, s));
  }
  return Math.max(0, visibility / p.slices);
}

export const GTAO_REFERENCE: TechniqueReference = {
  evaluate,
  mutations: (p) => [...withoutChain(p), ['one slice more', { slices: p.slices + 1 }], ['the radius halved', { radius: p.radius / 2 }], p.thinOccluder > 0 ? ['the thickness heuristic off', { thinOccluder: 0 }] : ['the range halved', { range: p.range / 2 }]],
};
