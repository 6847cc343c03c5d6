/** One sentence for each of settings.ts' settings, as the panel, the README and docs/parameters.md show it (src/param-docs.ts gathers them). */
import type { KERNEL_SETTINGS } from './settings.js';

export const KERNEL_DOCS: { readonly [K in keyof typeof KERNEL_SETTINGS]: string } = {
  sampler:
    'How the N kernel points are placed: random, a uniform lattice, stratified, cosine-weighted (importance-weighted back to the uniform estimator), or Hammersley.',
  kernelStorage:
    'Where the AO pass reads its kernel: texture = the N x 1 RGBA32F texture, one fetch per sample; uniforms = a uniform array for N <= 64 (the texture above, where WebGL2 guarantees too few uniform vectors).',
  relativeToRadius:
    'Measure sigma, epsilon and the Crytek depth bias relative to r (sigma r, epsilon r^2, bias r), so one setting gives the same image of a scene at any scale. Off: absolute scene units, as in the thesis.',
  seed: 'Seed of the kernel and noise PRNG; the same seed renders the same image.',
};
