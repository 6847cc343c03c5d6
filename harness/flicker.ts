/**
 * Temporal stability, measured: the obscurance at a fixed surface point of a static scene does
 * not depend on the camera (the ray-traced truth does not), so any change of it from one frame to
 * the next is error. For two frames, each point seen in the later one is carried back into the
 * earlier one through its depth and both cameras, the earlier obscurance is read there with four
 * bilinear taps, and the change is counted only where all four taps saw the same surface (view z
 * within 1% plus twice the local depth step, world normals within 18 degrees): points visible in
 * both. The normal test also drops the points next to a crease or an edge, where a tap can land
 * on the other face: the places an accumulated history is hardest to keep; the 'depth' and
 * 'faces' counts (Creases) match the taps by depth alone, as an app's reprojection through depth
 * would, so those points count too. Pure arithmetic over read-back
 * arrays, so Node and a page run the same code.
 */
import { mat4 } from 'gl-matrix';
import { viewPosition } from '../src/techniques/projection.js';

/** One frame as read back: 4 floats per pixel, rows bottom-up (GL order). */
export interface FlickerFrame {
  width: number;
  height: number;
  /** View z in channel 0 (0 = background). */
  depth: Float32Array;
  /** The decoded unit view-space normal in channels 0-2. */
  normal: Float32Array;
  /** Obscurance in channel 0. */
  ao: Float32Array;
  view: ArrayLike<number>;
  projection: ArrayLike<number>;
}

/** The sum of squared changes and how many points it holds. */
export interface Change {
  sum: number;
  count: number;
}

function worldNormal(view: ArrayLike<number>, normal: Float32Array, i: number, out: number[]): void {
  // The view is rigid: its inverse rotation is its transpose (world = R^T n).
  const [x, y, z] = [normal[4 * i]!, normal[4 * i + 1]!, normal[4 * i + 2]!];
  for (let c = 0; c < 3; c++) out[c] = view[c * 4]! * x + view[c * 4 + 1]! * y + view[c * 4 + 2]! * z;
}

/** The smaller depth step from pixel (x, y) to its neighbours along x or y (the surface's slope, not a silhouette's jump). */
function slope(frame: FlickerFrame, x: number, y: number): number {
  const { width, height, depth } = frame;
  const z = depth[4 * (y * width + x)]!;
  const step = (dx: number, dy: number) => {
    const step = (s: number) => {
      const qx = x + s * dx;
      const qy = y + s * dy;
      if (qx < 0 || qy < 0 || qx >= width || qy >= height) return Infinity;
      const q = depth[4 * (qy * width + qx)]!;
      return q < 0 ? Math.abs(q - z) : Infinity;
    };
    return Math.min(step(1), step(-1));
  };
  const s = Math.max(step(1, 0), step(0, 1));
  return Number.isFinite(s) ? s : 0;
}

/**
 * Which points a change is counted at, and how the earlier frame is read there. 'dropped': where
 * all four taps match the point in depth and normal. 'depth': where all four match in depth
 * alone, points beside creases included, read with all four taps (an app's reprojection through
 * depth). 'faces': the same points, read with only the taps whose normal matches too, their
 * weights renormalised: a still image with a jump across a crease reads as steady, where 'depth'
 * charges the jump, blended by the sub-pixel shift, as change.
 */
export type Creases = 'dropped' | 'depth' | 'faces';

/** The change of obscurance from `earlier` to `later` at the points `later` sees that `earlier` saw too, counted each of the three ways (one pass over the frame). */
export function reprojectedChanges(earlier: FlickerFrame, later: FlickerFrame): Record<Creases, Change> {
  const { width, height } = later;
  const p = later.projection;
  const inverse = mat4.invert(mat4.create(), later.view as mat4)!;
  // later's view space -> earlier's view space, then earlier's clip space.
  const toEarlierView = mat4.multiply(mat4.create(), earlier.view as mat4, inverse);
  const toEarlierClip = mat4.multiply(mat4.create(), earlier.projection as mat4, toEarlierView);
  const nLater = [0, 0, 0];
  const nEarlier = [0, 0, 0];
  const out: Record<Creases, Change> = { dropped: { sum: 0, count: 0 }, depth: { sum: 0, count: 0 }, faces: { sum: 0, count: 0 } };
  const add = (change: Change, value: number, i: number) => {
    const d = Math.min(1, later.ao[4 * i]!) - value;
    change.sum += d * d;
    change.count++;
  };
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = y * width + x;
      const z = later.depth[4 * i]!;
      if (z >= 0) continue;
      const [px, py] = viewPosition(p, [(x + 0.5) / width, (y + 0.5) / height], z);
      const c = toEarlierClip;
      const cw = c[3]! * px + c[7]! * py + c[11]! * z + c[15]!;
      const u = (((c[0]! * px + c[4]! * py + c[8]! * z + c[12]!) / cw) * 0.5 + 0.5) * earlier.width - 0.5;
      const v = (((c[1]! * px + c[5]! * py + c[9]! * z + c[13]!) / cw) * 0.5 + 0.5) * earlier.height - 0.5;
      const zEarlier = toEarlierView[2]! * px + toEarlierView[6]! * py + toEarlierView[10]! * z + toEarlierView[14]!;
      const x0 = Math.floor(u);
      const y0 = Math.floor(v);
      if (x0 < 0 || y0 < 0 || x0 + 1 >= earlier.width || y0 + 1 >= earlier.height) continue;
      const tolerance = 0.01 * Math.abs(zEarlier) + 2 * slope(later, x, y);
      worldNormal(later.view, later.normal, i, nLater);
      // All four taps (weights sum to 1), and the ones on the point's own face.
      let all = 0;
      let own = 0;
      let ownWeight = 0;
      let sameFace = true;
      let visible = true;
      for (let k = 0; k < 4 && visible; k++) {
        const qx = x0 + (k & 1);
        const qy = y0 + (k >> 1);
        const q = qy * earlier.width + qx;
        const zq = earlier.depth[4 * q]!;
        visible = zq < 0 && Math.abs(zq - zEarlier) <= tolerance;
        const w = (k & 1 ? u - x0 : 1 - (u - x0)) * (k >> 1 ? v - y0 : 1 - (v - y0));
        const ao = Math.min(1, earlier.ao[4 * q]!);
        all += w * ao;
        worldNormal(earlier.view, earlier.normal, q, nEarlier);
        if (nLater[0]! * nEarlier[0]! + nLater[1]! * nEarlier[1]! + nLater[2]! * nEarlier[2]! > 0.95) {
          own += w * ao;
          ownWeight += w;
        } else sameFace = false;
      }
      if (!visible) continue;
      add(out.depth, all, i);
      if (ownWeight > 1e-6) add(out.faces, own / ownWeight, i);
      if (sameFace) add(out.dropped, all, i);
    }
  }
  return out;
}

/** The change counted one way (default: creases dropped). */
export const reprojectedChange = (earlier: FlickerFrame, later: FlickerFrame, creases: Creases = 'dropped'): Change => reprojectedChanges(earlier, later)[creases];
