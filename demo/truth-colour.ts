/** The colours of a traced truth (demo/truth.ts), apart so a Node script can draw them too (scripts/figures.ts). */

/**
 * A traced image's colour at point i: the truth (or ours) in grey, or the difference ours - truth
 * as a diverging map (blue where ours is darker than the truth, red where lighter, full colour at
 * 0.25); transparent on background.
 */
export function truthColour(image: { truth: Float32Array; ours: Float32Array }, i: number, show: 'truth' | 'ours' | 'difference'): [number, number, number, number] {
  const t = image.truth[i]!;
  if (Number.isNaN(t)) return [0, 0, 0, 0];
  if (show !== 'difference') {
    const v = Math.round(Math.min(1, Math.max(0, show === 'truth' ? t : image.ours[i]!)) * 255);
    return [v, v, v, 255];
  }
  const d = Math.max(-1, Math.min(1, (image.ours[i]! - t) / 0.25));
  const white = Math.round(255 * (1 - Math.abs(d)));
  return d > 0 ? [255, white, white, 255] : [white, white, 255, 255];
}
