/**
 * GTAO's CPU reference (Jimenez et al. 2016; shaders/gtao.frag.glsl):
 *
 *   A = ((1 / S) sum_slices |n_p| (a(h0) + a(h1)))^power,  a(h) = (cos gamma + 2 h sin gamma - cos(2 h - gamma)) / 4,
 *   h1 = max(gamma + pi/2 - E1, 0), h0 = min(gamma - pi/2 + E0, 0), E = the highest elevation on the side,
 *
 * the steps out to m r on screen (m the march's reach), each sample's elevation above P's tangent
 * plane (in [0, pi]: past pi/2 it overhangs P) as the shader's measure (sin E, or 2 - sin E past the normal) scaled by the range weight g of its
 * distance with the view-z offset stretched by 1 + c (XeGTAO's thin occluder compensation). Each
 * sample is a slab of thickness t r along its view ray (0: a height field): it hides the arc
 * [M(E_back), M(E_front)] of its side, M(E) = 1 - cos E; the side keeps one arc (one that meets it
 * joins it, one that hides more replaces it; a lower sample pulls its top back by the
 * thin-occluder fraction), and E = acos(1 - (M_front - M_back)) is its horizon.
 */
import { rangeWeight, sub, type PixelContext, type TechniqueReference } from '../reference.js';
import { arc, awayFromEye, elevationMeasure, reachMutation, slicesOf, withoutChain } from '../slice/reference.js';

/** M(E) = 1 - cos E from the elevation measure m of E (shaders/gtao.frag.glsl gtao_measure). */
const occludedMeasure = (m: number) => 1 - (m <= 1 ? Math.sqrt(Math.max(1 - m * m, 0)) : -Math.sqrt(Math.max(1 - (2 - m) ** 2, 0)));

/** GTAO at pixel (x, y) of a perspective or orthographic view. */
function evaluate(pixel: PixelContext): number | 'ambiguous' {
  const { p, P, n } = pixel;
  const { slice, sample, distances, ortho } = slicesOf(pixel);
  const thickness = p.gtaoThickness * p.radius;
  let visibility = 0;
  for (let i = 0; i < p.slices; i++) {
    const s = slice(i);
    const occluded: [number, number][] = [
      [0, 0],
      [0, 0],
    ]; // the occluded arc, [back, front] in M, on the -d and the +d side
    for (const pixels of distances) {
      for (const side of [0, 1]) {
        const Q = sample(s, pixels, side === 0 ? -1 : 1);
        if (Q === 'ambiguous') return 'ambiguous';
        if (!Q) continue;
        const v = sub(Q, P);
        const g = rangeWeight(p, Math.hypot(v[0], v[1], v[2] * (1 + p.gtaoThinCompensation)));
        const front = occludedMeasure(g * elevationMeasure(v, n, s, side === 0 ? -1 : 1));
        let back = 0;
        if (thickness > 0) {
          // The slab's back, along the view ray behind Q.
          const ray = awayFromEye(Q, ortho);
          back = Math.min(
            occludedMeasure(g * elevationMeasure([v[0] + thickness * ray[0], v[1] + thickness * ray[1], v[2] + thickness * ray[2]], n, s, side === 0 ? -1 : 1)),
            front,
          );
        }
        const [lo, hi] = occluded[side]!;
        let next: [number, number] = [lo, hi];
        if (back <= hi && front >= lo) next = [Math.min(lo, back), Math.max(hi, front)];
        else if (front - back > hi - lo) next = [back, front];
        if (front < hi) next[1] = next[1] + (Math.max(front, next[0]) - next[1]) * p.thinOccluder;
        occluded[side] = next;
      }
    }
    const horizonOf = ([lo, hi]: [number, number]) => Math.acos(Math.min(Math.max(1 - (hi - lo), -1), 1));
    const h1 = Math.max(s.gamma + Math.PI / 2 - horizonOf(occluded[1]!), 0);
    const h0 = Math.min(s.gamma - Math.PI / 2 + horizonOf(occluded[0]!), 0);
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
    ...reachMutation(p),
    ['one slice more', { slices: p.slices + 1 }],
    ['the radius halved', { radius: p.radius / 2 }],
    p.thinOccluder > 0 ? ['the thickness heuristic off', { thinOccluder: 0 }] : ['the range halved', { range: p.range / 2 }],
    ...(p.gtaoThinCompensation > 0 && p.range > 0
      ? [['the compensation four times as large', { gtaoThinCompensation: 4 * p.gtaoThinCompensation }] as [string, Partial<typeof p>]]
      : []),
    ...(p.gtaoPower !== 1 ? [['the power 1', { gtaoPower: 1 }] as [string, Partial<typeof p>]] : []),
    ...(p.gtaoThickness > 0
      ? [
          ['a height field in place of the slabs', { gtaoThickness: 0 }] as [string, Partial<typeof p>],
          ['the slabs twice as thick', { gtaoThickness: 2 * p.gtaoThickness }] as [string, Partial<typeof p>],
        ]
      : []),
  ],
};
