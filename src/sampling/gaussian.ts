/**
 * Normalised one-sided Gaussian weight tables for separable blurs: w[0] is the centre tap,
 * w[i] the tap i pixels away on either side, and w[0] + 2 * sum(w[1..R]) = 1, so a blur of a
 * constant image returns the constant.
 */
export function gaussianWeights(radius: number, sigma: number): Float32Array {
  if (!Number.isInteger(radius) || radius < 0) throw new RangeError(`gaussianWeights: radius must be a non-negative integer, got ${radius}`);
  if (!(sigma > 0)) throw new RangeError(`gaussianWeights: sigma must be > 0, got ${sigma}`);
  const weights = new Float32Array(radius + 1);
  let total = 0;
  for (let i = 0; i <= radius; i++) {
    const w = Math.exp(-(i * i) / (2 * sigma * sigma));
    weights[i] = w;
    total += i === 0 ? w : 2 * w;
  }
  for (let i = 0; i <= radius; i++) weights[i] = weights[i]! / total;
  return weights;
}
