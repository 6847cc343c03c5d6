/**
 * SSIM for the study (ssim.js), on AO or luma as an 8-bit grey image with the background set
 * equal in both images, so only the foreground is compared. Node only: the pure metrics are in
 * harness/metrics.ts.
 */
import ssimModule from 'ssim.js';

const ssim = ((ssimModule as unknown as { default?: typeof ssimModule }).default ?? ssimModule) as unknown as (a: ImageLike, b: ImageLike) => { mssim: number };

interface ImageLike {
  data: Uint8ClampedArray;
  width: number;
  height: number;
}

function grey(values: ArrayLike<number>, mask: ArrayLike<number>, width: number, height: number): ImageLike {
  const data = new Uint8ClampedArray(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    const v = Number.isNaN(mask[i]!) ? 255 : Math.round(Math.min(1, Math.max(0, values[i]!)) * 255);
    data.set([v, v, v, 255], i * 4);
  }
  return { data, width, height };
}

/** Mean SSIM of `result` against `reference` (1 = identical); NaN in the reference masks a pixel. */
export function structuralSimilarity(reference: ArrayLike<number>, result: ArrayLike<number>, width: number, height: number): number {
  return ssim(grey(reference, reference, width, height), grey(result, reference, width, height)).mssim;
}
