/**
 * GTAO's CPU reference (Jimenez et al. 2016; shaders/gtao.frag.glsl):
 *
 *   A = ((1 / S) sum_slices |n_p| (a(h0) + a(h1)))^power,  a(h) = (cos gamma + 2 h sin gamma - cos(2 h - gamma)) / 4,
 *   h1 = max(gamma + pi/2 - E1, 0), h0 = min(gamma - pi/2 + E0, 0), E = the highest elevation on the side,
 *
 * each sample's elevation above P's tangent plane (in [0, pi]: past pi/2 it overhangs P) as the
 * shader's measure (sin E, or 2 - sin E past the normal) scaled by the range weight g of its
 * distance with the view-z offset stretched by 1 + c (XeGTAO's thin occluder compensation), a lower
 * sample pulling the horizon back by the thin-occluder fraction.
 */
import { rangeWeight, sub, type PixelContext, type TechniqueReference } from '../reference.js';
import { arc, elevationAngle, elevationMeasure, slicesOf, withoutChain } from '../slice/reference.js';

/** GTAO at pixel (x, y) of a perspective or orthographic view. */
function evaluate(pixel: PixelContext): number | 'ambiguous' {
  const { p, P, n } = pixel;
  const { slice, sample, distances } = slicesOf(pixel);
  let visibility = 0;
  for (let i = 0; i < p.slices; i++) {
    const s = slice(i);
    const horizon = [0, 0]; // the highest elevation measure on the -d and the +d side
    for (const pixels of distances) {
      for (const side of [0, 1]) {
        const Q = sample(s, pixels, side === 0 ? -1 : 1);
        if (Q === 'ambiguous') return 'ambiguous';
        if (!Q) continue;
        const v = sub(Q, P);
        const e = rangeWeight(p, Math.hypot(v[0], v[1], v[2] * (1 + p.gtaoThinCompensation))) * elevationMeasure(v, n, s, side === 0 ? -1 : 1);
        horizon[side] = e > horizon[side]! ? e : horizon[side]! + (e - horizon[side]!) * p.thinOccluder;
      }
    }
    const h1 = Math.max(s.gamma + Math.PI / 2 - elevationAngle(horizon[1]!), 0);
    const h0 = Math.min(s.gamma - Math.PI / 2 + elevationAngle(horizon[0]!), 0);
    visibility += s.npLength * (arc(h0, s) + arc(h1, s));
  }
  // Raised to the power as the shader does (XeGTAO's final value power), unclamped.
  const estimate = Math.max(0, visibility / p.slices);
  return p.gtaoPower === 1 ? estimate : estimate ** p.gtaoPower;
}

export const GTAO_REFERENCE: TechniqueReference = {
  evaluate,
  mutations: (p) => [
    ...withoutChain(p),
    ['one slice more', { slices: p.slices + 1 }],
    ['the radius halved', { radius: p.radius / 2 }],
    p.thinOccluder > 0 ? ['the thickness heuristic off', { thinOccluder: 0 }] : ['the range halved', { range: p.range / 2 }],
    ...(p.gtaoThinCompensation > 0 && p.range > 0
      ? [['the compensation four times as large', { gtaoThinCompensation: 4 * p.gtaoThinCompensation }] as [string, Partial<typeof p>]]
      : []),
    ...(p.gtaoPower !== 1 ? [['the power 1', { gtaoPower: 1 }] as [string, Partial<typeof p>]] : []),
  ],
};
