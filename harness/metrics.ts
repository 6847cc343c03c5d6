/**
 * Image metrics and colour curves shared by the study, the bench, the tests and the command-line
 * renderer's page. Pure functions over arrays, no Node or DOM, so the same code scores an image
 * in Node and in a page.
 *
 * RMSE is the thesis' (Rouabeh 2018, §4.5) sqrt(sum (ref - res)^2 / n) over the foreground: pixels where the
 * reference is NaN (background) are left out.
 */

/**
 * RMSE of `result` against `reference`. `stride` reads every stride-th value of `result` (4 for
 * channel 0 of an RGBA read-back); the reference has one value per pixel.
 */
export function rmse(reference: ArrayLike<number>, result: ArrayLike<number>, stride = 1): number {
  let sum = 0;
  let n = 0;
  for (let i = 0; i < reference.length; i++) {
    const r = reference[i]!;
    if (Number.isNaN(r)) continue;
    const d = r - result[i * stride]!;
    sum += d * d;
    n++;
  }
  return n ? Math.sqrt(sum / n) : 0;
}

/** |reference - result| per pixel, 0 on background: the thesis' difference image. */
export function differenceImage(reference: ArrayLike<number>, result: ArrayLike<number>): Float32Array {
  return Float32Array.from({ length: reference.length }, (_, i) => (Number.isNaN(reference[i]!) ? 0 : Math.abs(reference[i]! - result[i]!)));
}

/** The sRGB transfer function's inverse (IEC 61966-2-1): an encoded value in [0, 1] to linear. */
export function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

/** The sRGB transfer function (IEC 61966-2-1): linear to encoded, clamped to [0, 1]. */
export function linearToSrgb(c: number): number {
  const x = Math.min(1, Math.max(0, c));
  return x <= 0.0031308 ? x * 12.92 : 1.055 * x ** (1 / 2.4) - 0.055;
}

/** Rec. 709 luma of an RGB image (3 values per pixel; NaN stays NaN). */
export function luma(rgb: ArrayLike<number>): Float32Array {
  return Float32Array.from({ length: rgb.length / 3 }, (_, i) => 0.2126 * rgb[i * 3]! + 0.7152 * rgb[i * 3 + 1]! + 0.0722 * rgb[i * 3 + 2]!);
}

/** How an 8-bit grey image (channel 0 of RGBA) differs from its reference, in 1/255 steps. */
export interface GreyDifference {
  /** Share of pixels within `within` steps of the reference. */
  shareWithin: number;
  /** The largest difference, steps. */
  largest: number;
  /** Mean signed difference (actual - reference), steps. */
  meanShift: number;
}

/** Compares channel 0 of two RGBA byte images of the same size. */
export function greyDifference(reference: ArrayLike<number>, actual: ArrayLike<number>, within: number): GreyDifference {
  let inside = 0;
  let largest = 0;
  let sum = 0;
  const pixels = reference.length / 4;
  for (let i = 0; i < reference.length; i += 4) {
    const d = actual[i]! - reference[i]!;
    if (Math.abs(d) <= within) inside++;
    largest = Math.max(largest, Math.abs(d));
    sum += d;
  }
  return { shareWithin: inside / pixels, largest, meanShift: sum / pixels };
}

/**
 * The reference-image rule for AO views, in AO units: at most 2/255 off on 99.9% of pixels,
 * none past 8/255, and the mean within 0.5/255. A uniform shift of 2/255 or a changed 8 x 8
 * block breaks it; SwiftShader's rounding does not. Returns the reasons it fails, empty when it holds.
 */
export function aoImageProblems(reference: ArrayLike<number>, actual: ArrayLike<number>): string[] {
  const d = greyDifference(reference, actual, 2);
  const problems: string[] = [];
  if (d.shareWithin < 0.999) problems.push(`${((1 - d.shareWithin) * 100).toFixed(3)}% of pixels are more than 2/255 off (allowed 0.1%)`);
  if (d.largest > 8) problems.push(`a pixel is ${d.largest}/255 off (allowed 8/255)`);
  if (Math.abs(d.meanShift) > 0.5) problems.push(`the mean moved by ${d.meanShift.toFixed(2)}/255 (allowed 0.5/255)`);
  return problems;
}
