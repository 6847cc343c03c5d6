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

/**
 * A one-sided weight table folded into bilinear taps (Rakos, "Efficient Gaussian blur with
 * linear sampling", 2010): taps i and i + 1 (i = 1, 3, 5, ...) become one read between them at
 * offset (i w_i + (i+1) w_{i+1}) / (w_i + w_{i+1}) with weight w_i + w_{i+1}, which a bilinear
 * fetch returns exactly; an odd last tap stays where it is. R taps a side become ceil(R / 2)
 * reads. Returns (offset in texels, weight) pairs, flat; the centre weight is weights[0].
 */
export function pairedTaps(weights: Float32Array): Float32Array {
  const radius = weights.length - 1;
  const taps = new Float32Array(2 * Math.ceil(radius / 2));
  for (let i = 1, k = 0; i <= radius; i += 2, k += 2) {
    const a = weights[i]!;
    const b = i + 1 <= radius ? weights[i + 1]! : 0;
    taps[k] = b === 0 ? i : (i * a + (i + 1) * b) / (a + b);
    taps[k + 1] = a + b;
  }
  return taps;
}
