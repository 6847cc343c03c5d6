/**
 * The 4x4 rotation-noise tile (Rouabeh 2018, §4.3.3, §4.4.2.2): random unit vectors in the tangent plane (z = 0),
 * tiled over the screen. Per pixel the AO pass builds its TBN basis from the normal and this
 * vector by Gram-Schmidt, which rotates the kernel about the normal and trades banding for a
 * 4x4-periodic noise that the blur removes.
 */
import { createRandom } from './prng.js';

/** Edge length of the noise tile in pixels; the blur radius is chosen against it. */
export const NOISE_SIZE = 4;

/**
 * @returns RG floats, 2 per texel, row-major, NOISE_SIZE x NOISE_SIZE texels, each (cos a, sin a)
 * for an angle a uniform in [0, 2 pi).
 */
export function createNoise(seed: number): Float32Array {
  // Offset the seed so the noise does not reuse the kernel's first variates.
  const random = createRandom((seed ^ 0x9e3779b9) >>> 0);
  const out = new Float32Array(NOISE_SIZE * NOISE_SIZE * 2);
  for (let i = 0; i < NOISE_SIZE * NOISE_SIZE; i++) {
    const angle = random() * 2 * Math.PI;
    out[i * 2] = Math.cos(angle);
    out[i * 2 + 1] = Math.sin(angle);
  }
  return out;
}
