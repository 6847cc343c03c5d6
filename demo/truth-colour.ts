/** The colours of a traced truth (demo/truth.ts), apart so a Node script can draw them too (scripts/figures.ts). */

/**
 * Writes a traced image's colour at point i into `out` at `at` (RGBA bytes): the truth (or ours)
 * in grey, or the difference ours - truth as a diverging map (blue where ours is darker than the
 * truth, red where lighter, full colour at 0.25); transparent on background. In place: a page
 * draws a whole image of them in one frame.
 */
export function writeTruthColour(out: Uint8Array | Uint8ClampedArray, at: number, image: { truth: Float32Array; ours: Float32Array }, i: number, show: 'truth' | 'ours' | 'difference'): void {
  const t = image.truth[i]!;
  if (Number.isNaN(t)) {
    out[at] = out[at + 1] = out[at + 2] = out[at + 3] = 0;
    return;
  }
  out[at + 3] = 255;
  if (show !== 'difference') {
    out[at] = out[at + 1] = out[at + 2] = Math.round(Math.min(1, Math.max(0, show === 'truth' ? t : image.ours[i]!)) * 255);
    return;
  }
  const d = Math.max(-1, Math.min(1, (image.ours[i]! - t) / 0.25));
  const white = Math.round(255 * (1 - Math.abs(d)));
  out[at] = d > 0 ? 255 : white;
  out[at + 1] = white;
  out[at + 2] = d > 0 ? white : 255;
}
