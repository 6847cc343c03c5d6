/**
 * Image metrics of the study (SPEC section 6), over the foreground only (background pixels, NaN
 * in a reference, are masked): RMSE = sqrt(sum (ref - res)^2 / n), SSIM (ssim.js, on the AO as
 * an 8-bit grey image with background set equal in both), and the difference image |ref - res|.
 */
import ssimModule from 'ssim.js';

const ssim = ((ssimModule as unknown as { default?: typeof ssimModule }).default ?? ssimModule) as unknown as (a: ImageLike, b: ImageLike) => { mssim: number };

interface ImageLike {
  data: Uint8ClampedArray;
  width: number;
  height: number;
}

export { rmse } from '../tools/rmse.js';

function grey(values: ArrayLike<number>, mask: ArrayLike<number>, width: number, height: number): ImageLike {
  const data = new Uint8ClampedArray(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    const v = Number.isNaN(mask[i]!) ? 255 : Math.round(Math.min(1, Math.max(0, values[i]!)) * 255);
    data.set([v, v, v, 255], i * 4);
  }
  return { data, width, height };
}

/** Mean SSIM of `result` against `reference` (1 = identical). */
export function structuralSimilarity(reference: ArrayLike<number>, result: ArrayLike<number>, width: number, height: number): number {
  return ssim(grey(reference, reference, width, height), grey(result, reference, width, height)).mssim;
}

/** |reference - result| per pixel, 0 on background: the thesis' difference image. */
export function differenceImage(reference: ArrayLike<number>, result: ArrayLike<number>): Float32Array {
  return Float32Array.from({ length: reference.length }, (_, i) => (Number.isNaN(reference[i]!) ? 0 : Math.abs(reference[i]! - result[i]!)));
}
