/**
 * RMSE as SPEC section 6 defines it, over the foreground: sqrt(sum (ref - res)^2 / n) over the
 * pixels where the reference is a number (background is NaN there). Shared by the study in Node
 * (study/metrics.ts) and the demo's test API, which scores the auto-tune's candidates in the page.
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
