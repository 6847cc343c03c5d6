/**
 * The reference-image rule for AO views (harness/metrics.ts aoImageProblems) sees a wrong AO:
 * a uniform shift of 2/255, and one changed 8 x 8 block, each fail it; rounding noise does not.
 */
import { describe, expect, it } from 'vitest';
import { createRandom } from '../../src/sampling/prng.js';
import { aoImageProblems } from '../../harness/metrics.js';

const SIZE = 256;
/** A smooth grey ramp with darker corners, as an AO view looks. */
function aoLike(): Uint8Array {
  const data = new Uint8Array(SIZE * SIZE * 4);
  for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) {
    const v = Math.round(255 * (0.55 + 0.4 * Math.sin((x / SIZE) * Math.PI) * Math.sin((y / SIZE) * Math.PI)));
    data.set([v, v, v, 255], (y * SIZE + x) * 4);
  }
  return data;
}
const map = (data: Uint8Array, f: (v: number, x: number, y: number) => number) => {
  const out = new Uint8Array(data);
  for (let i = 0; i < data.length; i += 4) {
    const v = Math.min(255, Math.max(0, f(data[i]!, (i / 4) % SIZE, Math.floor(i / 4 / SIZE))));
    out.set([v, v, v], i);
  }
  return out;
};

describe('the AO reference rule', () => {
  const reference = aoLike();
  it('passes the image itself, and rounding noise of one level on a tenth of the pixels', () => {
    expect(aoImageProblems(reference, reference)).toEqual([]);
    const random = createRandom(3);
    expect(aoImageProblems(reference, map(reference, (v) => (random() < 0.1 ? v + (random() < 0.5 ? 1 : -1) : v)))).toEqual([]);
  });
  it('fails a uniform shift of 2/255', () => {
    expect(aoImageProblems(reference, map(reference, (v) => v - 2)).join('; ')).toMatch(/mean moved by -2\.00/);
  });
  it('fails one 8 x 8 block changed by a tenth of the range', () => {
    const changed = map(reference, (v, x, y) => (x >= 100 && x < 108 && y >= 40 && y < 48 ? v - 26 : v));
    expect(aoImageProblems(reference, changed).join('; ')).toMatch(/26\/255 off/);
  });
});
