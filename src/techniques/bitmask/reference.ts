/**
 * The visibility bitmask's CPU reference (Therrien et al. 2023; shaders/bitmask.frag.glsl):
 *
 *   A = (1 / S) sum_slices |n_p| sum over unmarked sectors k of (A(theta_k+1) - A(theta_k)),  A(theta) = sign(theta) a(theta),
 *   theta_k = gamma - pi/2 + k pi / 32
 *
 * where a sample marks the sectors between the angles of the ends of its slab (its front face
 * pushed back by up to t r along its view ray) cut to the ball of R r about P.
 */
import type { Vec3 } from '../projection.js';
import { dot, sub, type PixelContext, type TechniqueReference } from '../reference.js';
import { arc, awayFromEye, elevationAngle, elevationMeasure, reachMutation, slicesOf, withoutChain } from '../slice/reference.js';

/** Sectors per slice of the visibility bitmask (shaders/bitmask.frag.glsl). */
const SECTORS = 32;

/**
 * The visibility bitmask at pixel (x, y): each slice's hemisphere alpha = theta - gamma in
 * [-pi/2, pi/2] as SECTORS sectors, each sample marking those between the angles of its front
 * face and of its front face pushed back by t along its view ray, both ends rounded at the
 * pixel's offset o; the unmarked sectors' exact cosine-weighted shares summed.
 */
function evaluate(pixel: PixelContext): number | 'ambiguous' {
  const { p, P, n } = pixel;
  const { strata, slice, sample, distances, ortho } = slicesOf(pixel);
  const thickness = p.thickness * p.radius;
  let visibility = 0;
  for (let i = 0; i < p.slices; i++) {
    const s = slice(i);
    const marked = new Array<boolean>(SECTORS).fill(false);
    // Elevation above P's tangent plane within the slice, from the tangent line of the side marched, in [0, pi].
    const elevation = (X: Vec3, side: number) => elevationAngle(elevationMeasure(sub(X, P), n, s, side));
    for (const pixels of distances) {
      for (const side of [-1, 1]) {
        const Q = sample(s, pixels, side);
        if (Q === 'ambiguous') return 'ambiguous';
        if (!Q) continue;
        const ray = awayFromEye(Q, ortho);
        // The slab Q + s ray, s in [0, t r], cut to the ball |X - P| <= R r (no cut at R = 0).
        let [s0, s1] = [0, thickness];
        if (p.range > 0) {
          const v = sub(Q, P);
          const along = dot(ray, v);
          const ball = p.range * p.radius;
          const disc = along * along - (dot(v, v) - ball * ball);
          // A slab that grazes the ball's surface is cut either way in single precision.
          if (Math.abs(disc) < 1e-4 * ball * ball) return 'ambiguous';
          if (disc <= 0) continue;
          s0 = Math.max(s0, -along - Math.sqrt(disc));
          s1 = Math.min(s1, -along + Math.sqrt(disc));
          if (s0 >= s1) continue;
        }
        const at = (s: number): Vec3 => [Q[0] + s * ray[0], Q[1] + s * ray[1], Q[2] + s * ray[2]];
        const front = elevation(at(s0), side);
        const back = elevation(at(s1), side);
        // In sectors from alpha = -pi/2: side +1 at alpha = pi/2 - E, side -1 at E - pi/2.
        const sector = (E: number) => ((side > 0 ? Math.PI - E : E) * SECTORS) / Math.PI;
        const ends = [sector(front), sector(back)].sort((a, b) => a - b).map((e) => e + strata.uThird);
        // An end within a hair of a sector boundary rounds either way in single precision.
        if (ends.some((e) => Math.abs(e - Math.round(e)) < 1e-3) && ends[1]! - ends[0]! > 1e-6) return 'ambiguous';
        for (let k = Math.floor(ends[0]!); k < Math.min(SECTORS, Math.floor(ends[1]!)); k++) marked[k] = true;
      }
    }
    const A = (theta: number) => Math.sign(theta) * arc(theta, s);
    for (let k = 0; k < SECTORS; k++) {
      const theta = s.gamma - Math.PI / 2 + (k * Math.PI) / SECTORS;
      if (!marked[k]) visibility += s.npLength * (A(theta + Math.PI / SECTORS) - A(theta));
    }
  }
  return Math.max(0, visibility / p.slices);
}

export const BITMASK_REFERENCE: TechniqueReference = {
  evaluate,
  mutations: (p) => [
    ...withoutChain(p),
    ...reachMutation(p),
    ['the thickness halved', { thickness: p.thickness / 2 }],
    ['the thickness with its sign flipped (pushed towards the eye)', { thickness: -p.thickness }],
    ['one slice more', { slices: p.slices + 1 }],
    ['the radius halved', { radius: p.radius / 2 }],
    ...(p.range > 0 ? [['the ball at half its radius', { range: p.range / 2 }] as [string, Partial<typeof p>]] : []),
  ],
};
