/**
 * The flicker measure (harness/flicker.ts) on frames made by hand: a wall facing the camera whose
 * obscurance is a function of the world position reads as steady under a camera move, noise reads
 * as its own size, and points the earlier frame did not see are left out.
 */
import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { reprojectedChange, type FlickerFrame } from '../../harness/flicker.js';
import { createRandom } from '../../src/sampling/prng.js';

const W = 64;
const H = 48;
const projection = mat4.perspective(mat4.create(), Math.PI / 3, W / H, 0.1, 100);

/** The wall z = -5 seen from (eyeX, 0, 0), looking down -z; obscurance `ao(worldX, worldY)`, plus `noise`. */
function wallFrame(eyeX: number, ao: (x: number, y: number) => number, noise = 0, seed = 1): FlickerFrame {
  const view = mat4.lookAt(mat4.create(), [eyeX, 0, 0], [eyeX, 0, -5], [0, 1, 0]);
  const random = createRandom(seed);
  const depth = new Float32Array(W * H * 4);
  const normal = new Float32Array(W * H * 4);
  const values = new Float32Array(W * H * 4);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const i = y * W + x;
      const ndcX = ((x + 0.5) / W) * 2 - 1;
      const ndcY = ((y + 0.5) / H) * 2 - 1;
      // At view z = -5 the pixel centre is at view x = ndcX * 5 / m00.
      const wx = eyeX + (ndcX * 5) / projection[0]!;
      const wy = (ndcY * 5) / projection[5]!;
      depth[4 * i] = -5;
      normal[4 * i + 2] = 1;
      values[4 * i] = ao(wx, wy) + noise * (random() - 0.5) * Math.sqrt(12);
    }
  }
  return { width: W, height: H, depth, normal, ao: values, view, projection };
}

const smooth = (x: number, y: number) => 0.6 + 0.2 * Math.sin(x) * Math.cos(0.5 * y);

describe('the flicker measure', () => {
  it('reads a camera-independent obscurance as steady under a camera move', () => {
    const change = reprojectedChange(wallFrame(0, smooth), wallFrame(0.1, smooth));
    expect(change.count).toBeGreaterThan(W * H * 0.8);
    expect(Math.sqrt(change.sum / change.count)).toBeLessThan(2e-3);
  });

  it('reads noise of standard deviation s between two frames as s sqrt 2', () => {
    const change = reprojectedChange(wallFrame(0, smooth, 0.05, 1), wallFrame(0.1, smooth, 0.05, 2));
    // The earlier frame is read with four bilinear taps, which average its noise down a little.
    const rms = Math.sqrt(change.sum / change.count);
    expect(rms).toBeGreaterThan(0.05);
    expect(rms).toBeLessThan(0.05 * Math.SQRT2 * 1.05);
  });

  it('leaves out points the earlier frame did not see', () => {
    const earlier = wallFrame(0, smooth);
    // A step: the left third of the later frame is a surface 1 m nearer (another surface).
    const later = wallFrame(0.1, smooth);
    for (let y = 0; y < H; y++) for (let x = 0; x < W / 3; x++) later.depth[4 * (y * W + x)] = -4;
    const all = reprojectedChange(earlier, wallFrame(0.1, smooth)).count;
    const kept = reprojectedChange(earlier, later).count;
    expect(kept).toBeLessThan(all * 0.7);
    expect(kept).toBeGreaterThan(all * 0.55);
  });

  it('drops the points across a crease by their normals, keeps them by depth alone, and reads them per face', () => {
    // The right half of both frames turns its normal 45 degrees about y at the same depth: a
    // crease the depth test cannot see, where the obscurance also jumps.
    const crease = (frame: FlickerFrame, eyeX: number) => {
      for (let y = 0; y < H; y++) {
        for (let x = 0; x < W; x++) {
          const i = y * W + x;
          const wx = eyeX + ((((x + 0.5) / W) * 2 - 1) * 5) / projection[0]!;
          if (wx < 0.4) continue;
          frame.normal[4 * i] = Math.SQRT1_2;
          frame.normal[4 * i + 2] = Math.SQRT1_2;
          frame.ao[4 * i] = frame.ao[4 * i]! - 0.3;
        }
      }
      return frame;
    };
    const earlier = crease(wallFrame(0, smooth), 0);
    const later = crease(wallFrame(0.1, smooth), 0.1);
    const dropped = reprojectedChange(earlier, later);
    const kept = reprojectedChange(earlier, later, 'depth');
    const faces = reprojectedChange(earlier, later, 'faces');
    // By depth alone the taps straddling the crease count, and read its still jump as change.
    expect(kept.count).toBeGreaterThan(dropped.count);
    expect(kept.count - dropped.count).toBeGreaterThan(H / 2);
    expect(Math.sqrt(kept.sum / kept.count)).toBeGreaterThan(3 * Math.sqrt(dropped.sum / dropped.count));
    expect(Math.sqrt(dropped.sum / dropped.count)).toBeLessThan(2e-3);
    // Per face: the same points, each read from its own face's taps, and the still image steady.
    expect(faces.count).toBe(kept.count);
    expect(Math.sqrt(faces.sum / faces.count)).toBeLessThan(2e-3);
  });
});
