/**
 * A small seeded PRNG (mulberry32, a 32-bit state generator by Tommy Ettinger, public domain)
 * so that a seed fixes every kernel, every noise tile and therefore every image.
 * Math.random is never used for anything that reaches the GPU.
 */
export type Random = () => number;

/** Returns a generator of uniform numbers in [0, 1) fixed by `seed`. */
export function createRandom(seed: number): Random {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
